#!/usr/bin/env bash
# Interop: a short match of our team on the official rcssserver (`rcssserver` on PATH or FS_RCSSSERVER=PATH),
# against the team whose start script FS_OPPONENT names (helios-base's takes -h HOST -p PORT -t TEAM), else
# against our static formation. Skips (exit 77) when no rcssserver is installed. Checks: 22 players on the
# field, no (error ...) or (warning ...) reply to any of our players, every one of our players connected once
# and ended cleanly, at most 2 cycles missed (synch mode: every (done) arrived, but for a loaded machine's hiccup), our coach connected without an error and gave the types, a result line. Mode: synch (default) or FS_INTEROP_MODE=realtime.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
server=${FS_RCSSSERVER:-$(command -v rcssserver || true)}
if [ -z "$server" ] || [ ! -x "$server" ]; then
  echo "SKIP: no official rcssserver (put rcssserver on PATH or set FS_RCSSSERVER=PATH)"
  exit 77
fi
right=static
if [ -n "${FS_OPPONENT:-}" ]; then
  [ -f "$FS_OPPONENT" ] || { echo "FAIL: FS_OPPONENT=$FS_OPPONENT is not a file"; exit 1; }
  right="team:$FS_OPPONENT"
else
  echo "note: FS_OPPONENT not set: playing against our static formation (set FS_OPPONENT=PATH/start.sh for helios-base)"
fi
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
port=${FS_INTEROP_PORT:-6400}
if ! result=$(FS_BIN="${FS_BIN_DIR:-$root/build/bin}" bash "$root/tools/match.sh" --server-bin "$server" \
      --left learned --right "$right" --half-time "${FS_INTEROP_HALF_TIME:-10}" --port "$port" \
      --mode "${FS_INTEROP_MODE:-synch}" --out "$out" 2>"$out/stderr"); then
  echo "FAIL: match.sh failed"; cat "$out/stderr"; tail -20 "$out/server.log"; exit 1
fi
echo "$result"
line=$(echo "$result" | head -1)
[[ "$line" =~ ^[^\ ]+\ [0-9]+\ -\ [0-9]+\ [^\ ]+$ ]] || { echo "FAIL: no result line: $line"; exit 1; }
python3 - "$out/stats.json" <<'PY' || exit 1
import json, sys
s = json.load(open(sys.argv[1]))
n = (s["left"]["players"], s["right"]["players"])
print(f"players on the field: {n[0]} + {n[1]}")
if n != (11, 11):
    print("FAIL: expected 11 + 11 players"); sys.exit(1)
PY
fail=0
logs=("$out"/left/FS_LEARNED_[0-9]*.log)
[ ${#logs[@]} -eq 11 ] || { echo "FAIL: expected 11 player logs, got ${#logs[@]}"; fail=1; }
for f in "${logs[@]}"; do
  c=$(grep -c "connected as" "$f" || true)
  [ "$c" -eq 1 ] || { echo "FAIL: $(basename "$f"): connected $c times"; fail=1; }
  if grep -E "server (error|warning)|reconnect" "$f"; then echo "FAIL: $(basename "$f") got the lines above"; fail=1; fi
done
# In synch mode the server waits up to 1.25 s for every client's (done): a datagram it cannot take whole (e.g. a
# say it does not parse) loses the (done) and shows up here.
# A lost datagram repeats every time the player sends it (many misses a match); one or two misses are what a
# machine loaded far beyond its cores produces (a client not scheduled for 1.25 s), so they are only reported.
missed=$(grep -c "missed a cycle" "$out/server.log" || true)
if [ "$missed" -gt 2 ]; then echo "FAIL: the server reported $missed missed cycles"; fail=1
elif [ "$missed" -gt 0 ]; then echo "note: the server reported $missed missed cycle(s) (machine load $(cut -d' ' -f1 /proc/loadavg))"; fi
coach="$out/left/FS_LEARNED_coach.log"
if [ -f "$coach" ]; then
  grep -q "connected" "$coach" || { echo "FAIL: the coach did not connect"; fail=1; }
  if grep "server error" "$coach"; then echo "FAIL: the coach got the error above"; fail=1; fi
  grep "types confirmed" "$coach" || { echo "FAIL: the coach did not report its player types"; fail=1; }
fi
[ "$fail" -eq 0 ] && echo "PASS: 22 players, no error or warning reply, one connect each, $missed missed cycles, coach connected, result line"
exit "$fail"
