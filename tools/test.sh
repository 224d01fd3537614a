#!/usr/bin/env bash
# The test command: set up a fresh Debian machine, build, and run every test.
#   1. Release build (GCC, the compiler of the README's first command) in build/: unit tests, regression matches,
#      tool tests (ctest).
#   2. Sanitizer build (clang, Debug) in build-asan/: AddressSanitizer + UndefinedBehaviorSanitizer over the unit
#      tests (only their binaries are built: target unit_tests), and in the same tree the libFuzzer targets: a
#      replay of the tests/fuzz/ corpora plus a short fuzz run. clang compiles this tree in about half GCC's time
#      (GCC 12 spends ~2x as long on sanitizer instrumentation at -O0), and one tree instead of two compiles the
#      libraries once.
# Both are unity builds (CMAKE_UNITY_BUILD: each target's sources compiled in batches of 8), which cuts the
# compile time of a fresh tree by more than half; so names in anonymous namespaces must be unique per target.
# The sanitizer build keeps only line tables (-g1): that is all its reports need.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc)

bash tools/setup.sh

echo "== release build and all tests"
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_UNITY_BUILD=ON -DFS_BUILD_TESTS=ON -DFS_BUILD_BENCH=ON \
  >/dev/null
cmake --build build -j "$jobs"
ctest --test-dir build --output-on-failure -j "$jobs" --timeout 600

echo "== sanitizer build (clang): asan/ubsan unit tests, fuzz targets"
fuzz=OFF
[ -f tests/fuzz/CMakeLists.txt ] && fuzz=ON
cmake -S . -B build-asan -G Ninja -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG=-g1 \
  -DCMAKE_UNITY_BUILD=ON -DFS_SANITIZE=ON -DFS_BUILD_FUZZ=$fuzz -DFS_BUILD_BENCH=OFF >/dev/null
targets=(unit_tests)
[ "$fuzz" = ON ] && targets+=(fuzz_all)
cmake --build build-asan -j "$jobs" --target "${targets[@]}"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir build-asan --output-on-failure -j "$jobs" -L unit --timeout 600
if [ "$fuzz" = ON ]; then
  echo "== fuzz targets: corpus replay + short fuzz"
  bash tools/fuzz.sh build-asan 20
fi
echo "== all tests passed"
