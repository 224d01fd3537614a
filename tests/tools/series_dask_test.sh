#!/usr/bin/env bash
# tools/series.py on a real Dask cluster on loopback: a `dask scheduler` and two `dask worker` processes started
# here, a 4-match series of short matches on fs_server through --scheduler. Checks: every match reported, each
# match line names its worker and both workers played, and the per-match figures and the tables equal those of
# the same seeds played serially (fs_server is deterministic by seed).
# Skips (77) without Dask distributed (Debian: python3-distributed) or without the binaries.
set -euo pipefail
# shellcheck source=dask_python.sh
source "$(dirname "$0")/dask_python.sh"
command -v dask >/dev/null || { echo "SKIP: no dask command (python3-distributed)"; exit 77; }
for b in fs_server fs_player fs_stats fs_coach; do [ -x "$bin/$b" ] || { echo "SKIP: $bin/$b not built"; exit 77; }; done
export FS_BIN=$bin
tmp=$(mktemp -d)
pids=()
cleanup() { for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done; wait 2>/dev/null || true; rm -rf "$tmp"; }
trap cleanup EXIT
dask scheduler --host 127.0.0.1 --port 0 --no-dashboard --scheduler-file "$tmp/scheduler.json" >"$tmp/scheduler.log" 2>&1 &
pids+=($!)
for i in $(seq 100); do [ -s "$tmp/scheduler.json" ] && break; sleep 0.1; done
address=$("$py" -c "import json,sys; print(json.load(open(sys.argv[1]))['address'])" "$tmp/scheduler.json")
for w in w1 w2; do
  # From another directory, so that the tasks cannot lean on the driver's working directory or tools/.
  (cd "$tmp" && exec dask worker "$address" --name "$w" --nthreads 1 --nworkers 1 --host 127.0.0.1 --no-dashboard) \
    >"$tmp/$w.log" 2>&1 &
  pids+=($!)
done
"$py" - "$address" <<'PY'
import sys, distributed
c = distributed.Client(sys.argv[1])
c.wait_for_workers(2, timeout=60)
c.close()
PY
common=(--left learned --right static -n 4 --half-time 20)
if ! "$py" "$root/tools/series.py" "${common[@]}" --scheduler "$address" --out "$tmp/dask" >"$tmp/dask.txt" 2>&1; then
  echo "FAIL: the Dask series failed"; cat "$tmp/dask.txt"; tail -20 "$tmp/w1.log" "$tmp/w2.log"; exit 1
fi
cat "$tmp/dask.txt"
grep -q "4/4 match" "$tmp/dask.txt" || { echo "FAIL: not all 4 matches reported"; exit 1; }
for s in 1 2 3 4; do
  grep -Eq "match +$s: .*  worker w[12]$" "$tmp/dask.txt" || { echo "FAIL: match $s does not name its worker"; exit 1; }
done
played=$(grep "^played on:" "$tmp/dask.txt")
[[ "$played" == *"w1: "* && "$played" == *"w2: "* ]] || { echo "FAIL: both workers should have played: $played"; exit 1; }
ls -d "$tmp"/dask/learned-vs-static-{1,2,3,4} >/dev/null || { echo "FAIL: match directories missing"; exit 1; }
"$py" "$root/tools/series.py" "${common[@]}" --port 6480 --out "$tmp/serial" >"$tmp/serial.txt" 2>&1 ||
  { echo "FAIL: the serial series failed"; cat "$tmp/serial.txt"; exit 1; }
# What must agree: each match's line without progress bar and worker, in seed order, and the tables.
figures() {
  sed -n 's/^  \[[#.]*\] [0-9]*\/4 match *\([0-9]*\): \(.*\)$/\1: \2/p' "$1" | sed 's/  worker w[12]$//' | sort -n
  sed -n '/^learned vs static:/,$p' "$1" | grep -v '^played on:'
}
figures "$tmp/serial.txt" >"$tmp/serial.fig"
figures "$tmp/dask.txt" >"$tmp/dask.fig"
grep -q "4 matches; per match" "$tmp/serial.fig" || { echo "FAIL: no table in the serial run"; cat "$tmp/serial.txt"; exit 1; }
[ "$(grep -c '^[1-4]: ' "$tmp/serial.fig")" = 4 ] || { echo "FAIL: the serial run lacks match lines"; exit 1; }
if ! diff "$tmp/serial.fig" "$tmp/dask.fig"; then
  echo "FAIL: the Dask series differs from the serial one for the same seeds (above: < serial, > Dask)"; exit 1
fi
echo "PASS: 4 matches on 2 Dask workers ($played), the same figures and table as the serial run"
