#!/usr/bin/env bash
# tools/match.sh: one full match on the bundled server (fs_server, synch mode), two teams of fs_player.
#   tools/match.sh [--left KIND] [--right KIND] [--half-time SECONDS] [--seed N] [--out DIR] [--port P] [--view]
#                  [--left-option ARG]... [--right-option ARG]...
# KIND is a formation source of fs_player (tools/start.sh --formation): learned, learned-base, static, sbsp.
# --left-option/--right-option pass one more argument to that team's fs_player (repeat, e.g.
# --left-option --mark-weights --left-option FILE).
# Prints one result line `TEAM_L G_L - G_R TEAM_R`; keeps DIR/match.rcg (rcssmonitor / soccerwindow2 replay it),
# DIR/match.csv (trace), DIR/match.png (everyone's paths) and, with --view, DIR/match.html (replay in a browser).
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
bin=${FS_BIN:-$root/build/bin}

left=learned; right=sbsp; half_time=300; seed=1; out=out/match; port=6000; view=0; extra=(); opt_l=(); opt_r=()
while [ $# -gt 0 ]; do
  case "$1" in
    --left) left=$2; shift 2 ;;
    --right) right=$2; shift 2 ;;
    --half-time) half_time=$2; shift 2 ;;
    --seed) seed=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --port) port=$2; shift 2 ;;
    --view) view=1; shift ;;
    --server-option) extra+=("$2"); shift 2 ;;
    --left-option) opt_l+=("$2"); shift 2 ;;
    --right-option) opt_r+=("$2"); shift 2 ;;
    -h|--help) sed -n '2,9p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "match.sh: unknown option $1 (see --help)" >&2; exit 2 ;;
  esac
done
for b in fs_server fs_player; do
  [ -x "$bin/$b" ] || { echo "match.sh: $bin/$b not built (run tools/demo.sh or cmake --build build)" >&2; exit 1; }
done
mkdir -p "$out"
name_l="FS_$(echo "$left" | tr a-z A-Z)"; name_r="FS_$(echo "$right" | tr a-z A-Z)"
[ "$name_l" = "$name_r" ] && name_r="${name_r}2"

pids=()
cleanup() { for p in "${pids[@]}"; do kill -- -"$p" 2>/dev/null || kill "$p" 2>/dev/null || true; done; }
trap cleanup EXIT INT TERM

setsid "$bin/fs_server" server::port="$port" server::coach_port=$((port + 1)) server::olcoach_port=$((port + 2)) \
  server::synch_mode=true server::auto_mode=true server::half_time="$half_time" server::nr_normal_halfs=2 server::random_seed="$seed" \
  server::game_logging=true server::game_log_dir="$out" server::game_log_fixed=true \
  server::game_log_fixed_name=match server::text_logging=false "${extra[@]}" >"$out/server.log" 2>&1 &
server_pid=$!
pids+=("$server_pid")
sleep 0.3

setsid bash tools/start.sh -h 127.0.0.1 -p "$port" -t "$name_l" --formation "$left" \
  --log-dir "$out/left" --trace-dir "$out/left" -- --seed "$seed" "${opt_l[@]}" >"$out/left.log" 2>&1 &
left_pid=$!
pids+=("$left_pid")
sleep 0.5
setsid bash tools/start.sh -h 127.0.0.1 -p "$port" -t "$name_r" --formation "$right" \
  --log-dir "$out/right" --trace-dir "$out/right" -- --seed $((seed + 100)) "${opt_r[@]}" >"$out/right.log" 2>&1 &
right_pid=$!
pids+=("$right_pid")

status=0
wait "$server_pid" || status=$?
if [ "$status" -ne 0 ]; then
  echo "match.sh: fs_server exited with $status; see $out/server.log" >&2
  tail -5 "$out/server.log" >&2
  exit 1
fi
result=$(grep -E '^[^ ]+ [0-9]+ - [0-9]+ [^ ]+$' "$out/server.log" | tail -1 || true)
[ -n "$result" ] || { echo "match.sh: no result line in $out/server.log" >&2; exit 1; }
# The players leave 1 s after time_over: give each team 5 s to end, so its logs are complete and a player
# that failed (exit code != 0) fails the match.
team_status() {  # PID -> sets st to the team's exit status, or "running" (no subshell: wait needs our child)
  local i
  for i in $(seq 50); do kill -0 "$1" 2>/dev/null || break; sleep 0.1; done
  st=running
  if ! kill -0 "$1" 2>/dev/null; then st=0; wait "$1" || st=$?; fi
}
team_status "$left_pid"; left_status=$st
team_status "$right_pid"; right_status=$st
echo "$result"
if [ "$left_status" != 0 ] || [ "$right_status" != 0 ]; then
  echo "match.sh: teams did not end cleanly (left: $left_status, right: $right_status); see $out/left.log, $out/right.log" >&2
  exit 1
fi

if [ -x "$bin/fs_view" ]; then
  "$bin/fs_view" traces "$out/match.rcg" -o "$out/match.png" >/dev/null
  overlays=()
  for f in "$out"/left/*.trace.csv "$out"/right/*.trace.csv; do [ -f "$f" ] && overlays+=(--overlay "$f"); done
  if [ "$view" -eq 1 ]; then
    "$bin/fs_view" html "$out/match.rcg" "${overlays[@]}" -o "$out/match.html" >/dev/null
    echo "replay: $out/match.html"
  fi
fi
echo "log: $out/match.rcg  trace: $out/match.csv  picture: $out/match.png"
