#!/usr/bin/env bash
# The test command: set up a fresh Debian machine, build, and run every test.
#   1. Release build in build/: unit tests, regression matches, tool tests (ctest).
#   2. Debug build with AddressSanitizer + UndefinedBehaviorSanitizer in build-asan/: the unit tests (only their
#      binaries are built: target unit_tests).
#   3. clang libFuzzer build in build-fuzz/: a replay of tests/fuzz/ corpora plus a short fuzz run.
# All three are unity builds (CMAKE_UNITY_BUILD: each target's sources compiled in batches of 8), which cuts the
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

echo "== asan/ubsan build and unit tests"
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG=-g1 -DCMAKE_UNITY_BUILD=ON \
  -DFS_SANITIZE=ON -DFS_BUILD_BENCH=OFF >/dev/null
cmake --build build-asan -j "$jobs" --target unit_tests
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir build-asan --output-on-failure -j "$jobs" -L unit --timeout 600

if [ -d tests/fuzz ] && [ -f tests/fuzz/CMakeLists.txt ]; then
  echo "== fuzz targets: corpus replay + short fuzz"
  CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_UNITY_BUILD=ON -DFS_BUILD_FUZZ=ON \
    -DFS_BUILD_TESTS=OFF -DFS_BUILD_BENCH=OFF >/dev/null
  cmake --build build-fuzz -j "$jobs" --target fuzz_all
  bash tools/fuzz.sh build-fuzz 20
fi
echo "== all tests passed"
