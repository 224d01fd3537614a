#!/usr/bin/env bash
# tools/series.py on a real Dask cluster on loopback: a scheduler and two worker processes started here, a
# 4-match series of short matches on fs_server through --scheduler. Checks: every match reported, both workers
# played, the table printed; and the same series played serially gives a table of the same shape (4 matches).
# Skips (77) without Dask distributed (Debian: python3-distributed) or without fs_server / fs_player.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
bin=${FS_BIN_DIR:-$root/build/bin}
py=""
for p in /usr/bin/python3 python3; do
  if command -v "$p" >/dev/null && "$p" -c "import distributed" 2>/dev/null; then py=$(command -v "$p"); break; fi
done
[ -n "$py" ] || { echo "SKIP: no Python with Dask distributed (apt-get install python3-distributed)"; exit 77; }
command -v dask >/dev/null || { echo "SKIP: no dask command"; exit 77; }
for b in fs_server fs_player fs_stats; do [ -x "$bin/$b" ] || { echo "SKIP: $bin/$b not built"; exit 77; }; done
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
  dask worker "$address" --name "$w" --nthreads 1 --nworkers 1 --host 127.0.0.1 --no-dashboard \
    >"$tmp/$w.log" 2>&1 &
  pids+=($!)
done
"$py" - "$address" <<'PY'
import sys, time, distributed
c = distributed.Client(sys.argv[1])
c.wait_for_workers(2, timeout=60)
c.close()
PY
# Half times of 30 s (300 cycles): long enough that a late-starting player still finds the game running.
common=(--left learned --right static -n 4 --half-time 30)
if ! "$py" "$root/tools/series.py" "${common[@]}" --scheduler "$address" --out "$tmp/dask" >"$tmp/dask.txt" 2>&1; then
  echo "FAIL: the Dask series failed"; cat "$tmp/dask.txt"; tail -20 "$tmp/w1.log" "$tmp/w2.log"; exit 1
fi
cat "$tmp/dask.txt"
grep -q "4/4 match" "$tmp/dask.txt" || { echo "FAIL: not all 4 matches reported"; exit 1; }
played=$(grep "^played on:" "$tmp/dask.txt")
[[ "$played" == *"w1: "* && "$played" == *"w2: "* ]] || { echo "FAIL: both workers should have played: $played"; exit 1; }
ls -d "$tmp"/dask/learned-vs-static-{1,2,3,4} >/dev/null || { echo "FAIL: match directories missing"; exit 1; }
"$py" "$root/tools/series.py" "${common[@]}" --port 6480 --out "$tmp/serial" >"$tmp/serial.txt" 2>&1 ||
  { echo "FAIL: the serial series failed"; cat "$tmp/serial.txt"; exit 1; }
for f in dask serial; do
  grep -q "4 matches; per match" "$tmp/$f.txt" || { echo "FAIL: $f table lacks its 4 matches"; exit 1; }
done
echo "PASS: 4 matches on 2 Dask workers ($played); the serial run printed the same table shape"
