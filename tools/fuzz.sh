#!/usr/bin/env bash
# tools/fuzz.sh BUILD_DIR SECONDS: for each fuzz target fuzz_NAME in BUILD_DIR/bin, replay tests/fuzz/NAME/
# and then fuzz for SECONDS seconds from a scratch copy of that corpus (the committed corpus is not changed).
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build-asan}
secs=${2:-20}
found=0
for bin in "$build"/bin/fuzz_*; do
  [ -x "$bin" ] || continue
  found=1
  name=$(basename "$bin"); name=${name#fuzz_}
  corpus=tests/fuzz/$name
  scratch=$(mktemp -d)
  [ -d "$corpus" ] && cp -r "$corpus"/. "$scratch"/
  echo "fuzz $name: replay $(ls "$scratch" | wc -l) inputs, then ${secs}s"
  "$bin" -runs=0 "$scratch" 2>&1 | tail -1
  "$bin" -max_total_time="$secs" -max_len=9000 -timeout=5 "$scratch" 2>&1 | tail -2
  rm -rf "$scratch"
done
[ "$found" -eq 1 ] || echo "fuzz: no targets in $build/bin"
