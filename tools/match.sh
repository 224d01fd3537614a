#!/usr/bin/env bash
# tools/match.sh: one full match on an rcssserver-compatible server (default: the bundled fs_server).
#   tools/match.sh [--left KIND] [--right KIND] [--server-bin PATH] [--mode synch|realtime] [--half-time SECONDS]
#                  [--seed N] [--out DIR] [--port P] [--view] [--left-name NAME] [--right-name NAME]
#                  [--left-option ARG]... [--right-option ARG]... [--server-option server::NAME=VALUE]...
#                  [--left-coach on|off] [--right-coach on|off]
# KIND: a formation of our team (tools/start.sh --formation: learned, learned-base, static, sbsp), or
#   team:PATH, any team's start script that takes helios-base's `-h HOST -p PORT -t TEAM` options.
# --server-bin: e.g. the official rcssserver (`--server-bin rcssserver`, or FS_RCSSSERVER=PATH). Same options
#   for both: server::port, coach ports P+1 / P+2, two halves, no extra time, no penalties, game log DIR/match.rcg.
# --mode realtime: the server's own 100 ms cycles instead of synch mode (and its text log DIR/match.rcl).
# --left-option/--right-option pass one more argument to our team's fs_player (repeat, e.g.
#   --left-option --mark-weights --left-option FILE).
# --left-coach/--right-coach off: our team plays without its online coach (server's default player types).
# Prints one result line `TEAM_L G_L - G_R TEAM_R` (from the game log); keeps DIR/match.rcg (rcssmonitor and
# soccerwindow2 replay it), DIR/stats.json (fs_stats: passes, shots, possession, offences), DIR/match.png and,
# on fs_server, DIR/match.csv (trace); with --view, DIR/match.html (replay in a browser).
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
bin=${FS_BIN:-$root/build/bin}
[ -d "$bin" ] && bin=$(cd "$bin" && pwd)
# Our team plays the player and coach of the same binaries (tools/start.sh reads FS_PLAYER).
export FS_PLAYER=${FS_PLAYER:-$bin/fs_player}

left=learned; right=sbsp; half_time=300; seed=1; out=out/match; port=6000; view=0; mode=synch
server_bin=""; name_l=""; name_r=""; extra=(); opt_l=(); opt_r=(); coach_l=on; coach_r=on
while [ $# -gt 0 ]; do
  case "$1" in
    --left) left=$2; shift 2 ;;
    --right) right=$2; shift 2 ;;
    --server-bin) server_bin=$2; shift 2 ;;
    --mode) mode=$2; shift 2 ;;
    --half-time) half_time=$2; shift 2 ;;
    --seed) seed=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --port) port=$2; shift 2 ;;
    --view) view=1; shift ;;
    --left-name) name_l=$2; shift 2 ;;
    --right-name) name_r=$2; shift 2 ;;
    --server-option) extra+=("$2"); shift 2 ;;
    --left-option) opt_l+=("$2"); shift 2 ;;
    --right-option) opt_r+=("$2"); shift 2 ;;
    --left-coach) coach_l=$2; shift 2 ;;
    --right-coach) coach_r=$2; shift 2 ;;
    -h|--help) sed -n '2,17p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "match.sh: unknown option $1 (see --help)" >&2; exit 2 ;;
  esac
done
for c in "$coach_l" "$coach_r"; do
  [[ "$c" == on || "$c" == off ]] || { echo "match.sh: --left-coach/--right-coach must be on or off, got '$c'" >&2; exit 2; }
done
case "$mode" in
  synch) synch=true ;;
  realtime) synch=false ;;
  *) echo "match.sh: --mode must be synch or realtime, got '$mode'" >&2; exit 2 ;;
esac
for b in fs_player fs_stats; do
  [ -x "$bin/$b" ] || { echo "match.sh: $bin/$b not built (run tools/demo.sh or cmake --build build)" >&2; exit 1; }
done
if [ -z "$server_bin" ]; then
  server_bin="$bin/fs_server"
elif [[ "$server_bin" != */* ]]; then
  server_bin=$(command -v "$server_bin" || true)
fi
[ -n "$server_bin" ] && [ -x "$server_bin" ] || { echo "match.sh: server binary not found: ${server_bin:-(none)}" >&2; exit 1; }

# A team's name: ours FS_<KIND>; another team's from its folder (the first that is not bin/build/src/...).
team_name() {
  local kind=$1 d
  if [[ "$kind" == team:* ]]; then
    d=$(cd "$(dirname "${kind#team:}")" && pwd)
    while [[ "$(basename "$d")" =~ ^(bin|build|src|scripts|tools)$ ]] && [ "$d" != / ]; do d=$(dirname "$d"); done
    basename "$d" | tr -c 'A-Za-z0-9_\n-' _ | cut -c1-15
  else
    echo "FS_$(echo "$kind" | tr a-z- A-Z_)" | cut -c1-15
  fi
}
[ -n "$name_l" ] || name_l=$(team_name "$left")
[ -n "$name_r" ] || name_r=$(team_name "$right")
[ "$name_l" = "$name_r" ] && name_r="$(echo "$name_r" | cut -c1-14)2"
for k in "$left" "$right"; do
  if [[ "$k" == team:* ]] && [ ! -f "${k#team:}" ]; then echo "match.sh: start script not found: ${k#team:}" >&2; exit 1; fi
done
mkdir -p "$out"
rm -f "$out/match.rcg" "$out/match.rcl" "$out/match.csv" "$out/stats.json"

pids=()
cleanup() { for p in "${pids[@]}"; do kill -- -"$p" 2>/dev/null || kill "$p" 2>/dev/null || true; done; }
trap cleanup EXIT INT TERM

text_log=false
[ "$mode" = realtime ] && text_log=true
# player::random_seed fixes the heterogeneous player types drawn for the match. fs_server also seeds its noise
# from server::random_seed and holds cycle 0 until the 22 players and our teams' coaches are there (up to
# connect_wait x 50 ms = 30 s, for a loaded machine), so the same seed plays the same game.
per_server=(player::random_seed="$seed")
if [ "$(basename "$server_bin")" = fs_server ]; then
  coaches=0
  [[ "$left" == team:* || "$coach_l" == off ]] || coaches=$((coaches + 1))
  [[ "$right" == team:* || "$coach_r" == off ]] || coaches=$((coaches + 1))
  per_server+=(server::random_seed="$seed" server::connect_wait=600 --expect-coaches "$coaches")
fi
# The server runs in DIR: rcssserver 19 writes its default configuration to "~/.rcssserver/" taken literally,
# i.e. relative to its working directory, so each match gets fresh defaults and the repository stays clean.
abs_out=$(cd "$out" && pwd)
cd "$abs_out"
setsid "$server_bin" server::port="$port" server::coach_port=$((port + 1)) server::olcoach_port=$((port + 2)) \
  server::synch_mode="$synch" server::auto_mode=true server::half_time="$half_time" server::nr_normal_halfs=2 \
  server::nr_extra_halfs=0 server::penalty_shoot_outs=false "${per_server[@]}" \
  server::game_logging=true server::game_log_dir="$abs_out" server::game_log_fixed=true server::game_log_fixed_name=match \
  server::game_log_compression=0 server::text_logging="$text_log" server::text_log_dir="$abs_out" \
  server::text_log_fixed=true server::text_log_fixed_name=match server::text_log_compression=0 \
  ${extra[@]+"${extra[@]}"} >"$abs_out/server.log" 2>&1 &
server_pid=$!
cd "$root"
out=$abs_out
pids+=("$server_pid")
sleep 0.5

# start_team SIDE KIND NAME SEED COACH OPTIONS...: our team through tools/start.sh, another through its own
# script.
start_team() {
  local side=$1 kind=$2 name=$3 s=$4 coach_flag=()
  [ "$5" = off ] && coach_flag=(--without-coach)
  shift 5
  if [[ "$kind" == team:* ]]; then
    local script=${kind#team:}
    setsid bash "$script" -h 127.0.0.1 -p "$port" -t "$name" >"$out/$side.log" 2>&1 &
  else
    setsid bash tools/start.sh -h 127.0.0.1 -p "$port" -t "$name" --formation "$kind" ${coach_flag[@]+"${coach_flag[@]}"} \
      --log-dir "$out/$side" --trace-dir "$out/$side" -- --seed "$s" "$@" >"$out/$side.log" 2>&1 &
  fi
  team_pid=$!
}
start_team left "$left" "$name_l" "$seed" "$coach_l" ${opt_l[@]+"${opt_l[@]}"}
left_pid=$team_pid
pids+=("$left_pid")
sleep 0.5
start_team right "$right" "$name_r" $((seed + 100)) "$coach_r" ${opt_r[@]+"${opt_r[@]}"}
right_pid=$team_pid
pids+=("$right_pid")

status=0
wait "$server_pid" || status=$?
if [ "$status" -ne 0 ]; then
  echo "match.sh: $(basename "$server_bin") exited with $status; see $out/server.log" >&2
  tail -5 "$out/server.log" >&2
  exit 1
fi
[ -f "$out/match.rcg" ] || { echo "match.sh: no game log $out/match.rcg (see $out/server.log)" >&2; exit 1; }
"$bin/fs_stats" --json "$out/match.rcg" >"$out/stats.json.tmp" && mv "$out/stats.json.tmp" "$out/stats.json"
result=$("$bin/fs_stats" "$out/match.rcg")
# Our players leave 1 s after time_over, our coach at kick-off (or 5 s after a game it joined too late for):
# give each of our teams 8 s to end, so its logs are complete and a
# player that failed (exit code != 0) fails the match. Another team's script is only stopped.
team_status() {  # PID KIND -> sets st to the team's exit status, "running", or "-" for another team
  local i
  st=-
  [[ "$2" == team:* ]] && return 0
  for i in $(seq 80); do kill -0 "$1" 2>/dev/null || break; sleep 0.1; done
  st=running
  if ! kill -0 "$1" 2>/dev/null; then st=0; wait "$1" || st=$?; fi
}
team_status "$left_pid" "$left"; left_status=$st
team_status "$right_pid" "$right"; right_status=$st
echo "$result"
if [[ "$left_status" != [0-] ]] || [[ "$right_status" != [0-] ]]; then
  echo "match.sh: teams did not end cleanly (left: $left_status, right: $right_status); see $out/left.log, $out/right.log" >&2
  exit 1
fi

if [ -x "$bin/fs_view" ]; then
  "$bin/fs_view" traces "$out/match.rcg" -o "$out/match.png" >/dev/null 2>&1 || true
  overlays=()
  for f in "$out"/left/*.trace.csv "$out"/right/*.trace.csv; do [ -f "$f" ] && overlays+=(--overlay "$f"); done
  if [ "$view" -eq 1 ]; then
    "$bin/fs_view" html "$out/match.rcg" ${overlays[@]+"${overlays[@]}"} -o "$out/match.html" >/dev/null
    echo "replay: $out/match.html"
  fi
fi
echo "log: $out/match.rcg  stats: $out/stats.json  picture: $out/match.png"
