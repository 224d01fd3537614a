#!/usr/bin/env bash
# How well does a learned formation reproduce SBSP? Plays two matches of the project's SBSP team (once on each
# side, against the static team), turns the logs into snapshots with `fs_train import-rcg` (play_on cycles,
# every 5th, the right-side match rotated to attack +x), trains the modular scheme on them and prints the
# report's test error.
#   tools/sbsp_from_logs.sh [--half-time S] [--out DIR] [--port P]
# Env: FS_BIN (default build/bin), FS_PLAYER (default FS_BIN/fs_player).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
bin="${FS_BIN:-$root/build/bin}"
export FS_BIN="$bin" FS_PLAYER="${FS_PLAYER:-$bin/fs_player}"
half=150; out=out/sbsp_logs; port=6500
while [[ $# -gt 0 ]]; do
  case "$1" in
    --half-time) half="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --port) port="$2"; shift 2 ;;
    -h|--help) sed -n '2,8p' "$0"; exit 0 ;;
    *) echo "sbsp_from_logs.sh: unknown option '$1'" >&2; exit 2 ;;
  esac
done
mkdir -p "$out"
"$root/tools/match.sh" --left sbsp --right static --half-time "$half" --seed 7 --out "$out/m1" --port "$port" >/dev/null
"$root/tools/match.sh" --left static --right sbsp --half-time "$half" --seed 8 --out "$out/m2" --port $((port + 10)) >/dev/null
"$bin/fs_train" import-rcg "$out/m1/match.rcg" --side FS_SBSP --every 5 "$out/m1.csv"
"$bin/fs_train" import-rcg "$out/m2/match.rcg" --side FS_SBSP --every 5 "$out/m2.csv"
{ cat "$out/m1.csv"; tail -n +2 "$out/m2.csv"; } > "$out/sbsp.csv"
"$bin/fs_train" train --data "$out/sbsp.csv" --scheme "$root/formations/schemes/modular.json" --context sbsp \
  --hidden 20 --epochs 300 --seed 1 -j 1 -q --out "$out/sbsp.fsw" --report "$out/sbsp.json" >/dev/null
python3 -c "import json,sys; r=json.load(open(sys.argv[1])); t=r['test']; d=r['delaunay']['test']; print('SBSP from logs: %d test samples, nets mean %.2f m (max %.2f), Delaunay %.2f m' % (t['samples'], t['mean_error_m'], t['max_error_m'], d['mean_error_m']))" "$out/sbsp.json"
