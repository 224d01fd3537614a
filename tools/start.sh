#!/usr/bin/env bash
# Starts a formation-strategy team against rcssserver (or fs_server), like helios-base's start.sh:
# the goalie first, then the field players, all in this script's process group. Waits for them and stops them
# all on SIGINT/SIGTERM.
#
#   tools/start.sh -h HOST -p PORT -t TEAM [-n N] [--formation learned|learned-base|static|sbsp]
#                  [--formations DIR] [--player PATH] [--log-dir DIR] [--trace-dir DIR] [-P COACH_PORT] [-C]
#                  [-- extra fs_player options]
# After the players it starts the online coach fs_coach on COACH_PORT (default PORT+2, rcssserver's
# olcoach_port), which gives each player a heterogeneous type for its role; -C / --without-coach: no coach.
# Without --formation the team plays its best configuration against helios-base, learned-base: the learned
# formation with only its normal context (formations/contexts-normal-only.json) and fixed roles (--assignment
# off). learned = the same nets with the shipped contexts, role assignment and marking. Logs go to
# LOG_DIR/TEAM_UNUM.log, overlay traces to TRACE_DIR/TEAM_UNUM.trace.csv; the learned kinds default
# --formations to the repository's formations/.
set -euo pipefail

host=127.0.0.1
port=6000
team=FormationStr
num=11
formation=learned-base
formations=""
log_dir=""
trace_dir=""
here="$(cd "$(dirname "$0")/.." && pwd)"
player="${FS_PLAYER:-$here/build/bin/fs_player}"
coach="${FS_COACH:-$(dirname "$player")/fs_coach}"
coach_port=""
use_coach=1
extra=()

usage() {
  sed -n '2,15p' "$0" | sed 's/^# \{0,1\}//'
}

while [ $# -gt 0 ]; do
  case "$1" in
    -h|--host) host="$2"; shift 2 ;;
    -p|--port) port="$2"; shift 2 ;;
    -t|--team) team="$2"; shift 2 ;;
    -n|--number) num="$2"; shift 2 ;;
    --formation) formation="$2"; shift 2 ;;
    --formations) formations="$2"; shift 2 ;;
    --player) player="$2"; shift 2 ;;
    --log-dir) log_dir="$2"; shift 2 ;;
    --trace-dir) trace_dir="$2"; shift 2 ;;
    -P|--coach-port) coach_port="$2"; shift 2 ;;
    -C|--without-coach) use_coach=0; shift ;;
    --help) usage; exit 0 ;;
    --) shift; extra=("$@"); break ;;
    *) echo "start.sh: unknown option '$1' (see --help)" >&2; exit 1 ;;
  esac
done

if ! [[ "$num" =~ ^[0-9]+$ ]] || [ "$num" -lt 1 ] || [ "$num" -gt 11 ]; then
  echo "start.sh: -n must be 1..11, got '$num'" >&2
  exit 1
fi
if [ ! -x "$player" ]; then
  echo "start.sh: player binary '$player' not found (build first, or --player PATH)" >&2
  exit 1
fi

pids=()
stop() {
  trap - INT TERM
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null || true; done
  wait 2>/dev/null || true
  exit 130
}
trap stop INT TERM

kind_options=()
case "$formation" in
  learned|static|sbsp) ;;
  learned-base)
    formation=learned
    kind_options=(--contexts "$here/formations/contexts-normal-only.json" --assignment off) ;;
  *) echo "start.sh: unknown --formation '$formation' (learned, learned-base, static, sbsp)" >&2; exit 1 ;;
esac
# The learned formation reads the repository's formations/ unless told otherwise.
if [ "$formation" = learned ] && [ -z "$formations" ]; then formations="$here/formations"; fi
[ -n "$log_dir" ] && mkdir -p "$log_dir"
[ -n "$trace_dir" ] && mkdir -p "$trace_dir"

common=(-h "$host" -p "$port" -t "$team" --formation "$formation" ${kind_options[@]+"${kind_options[@]}"})
[ -n "$formations" ] && common+=(--formations "$formations")

for i in $(seq 1 "$num"); do
  args=("${common[@]}")
  [ "$i" -eq 1 ] && args+=(-g)
  [ -n "$log_dir" ] && args+=(--log "$log_dir/${team}_$i.log")
  [ -n "$trace_dir" ] && args+=(--trace "$trace_dir/${team}_$i.trace.csv")
  "$player" "${args[@]}" "${extra[@]}" &
  pids+=($!)
  # The server numbers players in connect order: give the goalie's init a head start.
  [ "$i" -eq 1 ] && sleep 0.5 || sleep 0.1
done

if [ "$use_coach" -eq 1 ] && [ "$num" -eq 11 ]; then
  if [ -x "$coach" ]; then
    coach_args=(-h "$host" -p "${coach_port:-$((port + 2))}" -t "$team")
    [ -n "$log_dir" ] && coach_args+=(--log "$log_dir/${team}_coach.log")
    "$coach" "${coach_args[@]}" &
    pids+=($!)
  else
    echo "start.sh: no coach binary at $coach: players keep the server's default types" >&2
  fi
fi

status=0
for pid in "${pids[@]}"; do
  wait "$pid" || status=$?
done
exit "$status"
