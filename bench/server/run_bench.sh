#!/usr/bin/env bash
# Synch-mode server speed with 22 trivial clients answering every (think) with (turn 0)(done).
#   bench/server/run_bench.sh [BUILD_DIR] [RUNS]
# Prints one table row per run for fs_server (and for rcssserver when it is on PATH). A full game
# (half_time 300, one half: 3000 cycles + game_over_wait) in auto mode; logs off so the figure is the protocol + engine.
set -euo pipefail
build=${1:-build}
runs=${2:-3}
extra=("${@:3}")   # further fs_server arguments, e.g. --synch-spin=0
bin="$build/bin"
port=$((20000 + RANDOM % 20000))
args=(server::synch_mode=true server::auto_mode=true server::nr_normal_halfs=1 server::game_logging=false server::text_logging=false)
printf '| server | run | cycles | wall s | cycles/s |\n|---|---|---|---|---|\n'
run_one() {  # NAME EXE
  local name=$1 exe=$2 i
  for i in $(seq 1 "$runs"); do
    port=$((port + 3))
    "$exe" "server::port=$port" "server::coach_port=$((port + 1))" "server::olcoach_port=$((port + 2))" \
      "${args[@]}" ${extra[@]+"${extra[@]}"} >/dev/null 2>&1 &
    local pid=$!
    sleep 0.3
    local json
    json=$("$bin/fs_trivial_clients" "$port" 11 11)
    wait "$pid" 2>/dev/null || true
    python3 - "$name" "$i" "$json" <<'PY'
import json, sys
d = json.loads(sys.argv[3])
print(f"| {sys.argv[1]} | {sys.argv[2]} | {d['cycles']} | {d['wall_s']:.3f} | {d['cycles_per_s']:.0f} |")
PY
  done
}
run_one fs_server "$bin/fs_server"
extra=()
if command -v rcssserver >/dev/null 2>&1; then run_one rcssserver "$(command -v rcssserver)"; fi
