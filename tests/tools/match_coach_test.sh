#!/usr/bin/env bash
# tools/match.sh --left-coach off: a short match on fs_server where only the right team starts its online coach.
# Checks: a result line, the right coach's log and no left one, and a clear error for a bad value. Skips (77)
# without the binaries.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
bin=${FS_BIN_DIR:-$root/build/bin}
for b in fs_server fs_player fs_stats fs_coach; do [ -x "$bin/$b" ] || { echo "SKIP: $bin/$b not built"; exit 77; }; done
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
if ! result=$(FS_BIN=$bin bash "$root/tools/match.sh" --left static --right static --half-time 3 --port 6530 \
    --left-coach off --out "$tmp/m" 2>"$tmp/stderr"); then
  echo "FAIL: match.sh failed"; cat "$tmp/stderr"; exit 1
fi
echo "$result"
echo "$result" | grep -Eq '^FS_STATIC [0-9]+ - [0-9]+ FS_STATIC2$' || { echo "FAIL: no result line"; exit 1; }
ls "$tmp/m/right"/*coach* >/dev/null 2>&1 || { echo "FAIL: the right team's coach did not start"; ls "$tmp/m/right"; exit 1; }
if ls "$tmp/m/left"/*coach* >/dev/null 2>&1; then echo "FAIL: the left team started its coach"; exit 1; fi
if bash "$root/tools/match.sh" --left-coach maybe >/dev/null 2>"$tmp/bad"; then echo "FAIL: --left-coach maybe accepted"; exit 1; fi
grep -q "must be on or off" "$tmp/bad" || { echo "FAIL: no clear error for a bad --left-coach"; cat "$tmp/bad"; exit 1; }
echo "PASS"
