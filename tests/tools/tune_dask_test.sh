#!/usr/bin/env bash
# tools/tune.py on a local Dask cluster of two worker processes against fs_tune in one process, same seed: the
# same weight file, iterations and training objectives, and both workers evaluated particles. Bad input is
# refused with a clear message. Skips (77) without Dask distributed (Debian: python3-distributed) or fs_tune.
set -euo pipefail
# shellcheck source=dask_python.sh
source "$(dirname "$0")/dask_python.sh"
[ -x "$bin/fs_tune" ] || { echo "SKIP: $bin/fs_tune not built"; exit 77; }
export FS_BIN=$bin
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

# Engine attacks: each particle takes long enough (~0.5 s) that both workers get some.
args=(--scenarios 3 --particles 6 --iterations 1 --test-scenarios 1 --threads 1 --seed 4)
"$bin/fs_tune" "${args[@]}" --out "$tmp/one.json" >"$tmp/one.txt" 2>&1 || { cat "$tmp/one.txt"; fail "fs_tune failed"; }
"$py" "$root/tools/tune.py" --workers 2 "${args[@]}" --out "$tmp/dask.json" >"$tmp/dask.txt" 2>&1 ||
  { cat "$tmp/dask.txt"; fail "tools/tune.py --workers 2 failed"; }
cat "$tmp/dask.txt"
cmp "$tmp/one.json" "$tmp/dask.json" || fail "the weight files differ"
same() { grep -E '^  iteration|^training objective' "$1"; }
diff <(same "$tmp/one.txt") <(same "$tmp/dask.txt") || fail "iterations or objectives differ (< one process, > Dask)"
[ "$(same "$tmp/one.txt" | grep -c iteration)" = 2 ] || fail "expected iterations 0 and 1"
for g in 0 1; do
  grep -q "^tune.py: generation $g: 6 particles on " "$tmp/dask.txt" || fail "generation $g not reported"
done
workers=$(sed -n 's/^tune.py: generation [0-9]*: 6 particles on //p' "$tmp/dask.txt" | tr ',' '\n' |
  sed 's/^ *//; s/:.*//' | sort -u | tr '\n' ' ')
[ "$workers" = "0 1 " ] || fail "both workers should have evaluated particles, got: $workers"

# Bad input: a clear message and a non-zero exit.
expect_error() {  # MESSAGE COMMAND...
  local want=$1
  shift
  if "$@" >"$tmp/err.txt" 2>&1; then fail "accepted: $*"; fi
  grep -qF -- "$want" "$tmp/err.txt" || { cat "$tmp/err.txt"; fail "no '$want' for: $*"; }
}
expect_error "expected an address like tcp://HOST:8786" "$py" "$root/tools/tune.py" --scheduler localhost:8786
expect_error "--workers and --scheduler exclude each other" "$py" "$root/tools/tune.py" --workers 2 --scheduler tcp://h:1
expect_error "--batch-fds is tune.py's to set" "$py" "$root/tools/tune.py" --workers 2 --batch-fds 3,4
expect_error "expected 5 comma-separated numbers" "$bin/fs_tune" --evaluate 1,2,3
expect_error "file descriptor 97 is not open" "$bin/fs_tune" --batch-fds 97,98
echo "PASS: tools/tune.py on 2 Dask workers gave fs_tune's one-process result; bad input refused"
