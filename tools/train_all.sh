#!/usr/bin/env bash
# Rebuilds every weight file of formations/contexts.json from formations/data/<context>.csv with fs_train,
# reproducibly (fixed seeds, one thread), and writes formations/reports/<context>.json.
# Also trains the normal context's "expert" and "novice" data sets (formations/weights/datasets/, not loaded by
# the player) to compare them.
#
# Usage: tools/train_all.sh [-o OUTDIR] [-c CONTEXT]... [--regenerate]
#   -o OUTDIR      write weights to OUTDIR/weights and reports to OUTDIR/reports (default: formations/)
#   -c CONTEXT     only this context (repeatable)
#   --regenerate   first rebuild formations/data with tools/make_data.sh (the rule generator's draft, then the
#                  expert's fs_edit scripts formations/edits/<context>.txt)
# Env: FS_TRAIN (default build/bin/fs_train), FS_EDIT (build/bin/fs_edit), FS_HIDDEN (20), FS_EPOCHS (300).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
fs_train="${FS_TRAIN:-$root/build/bin/fs_train}"
hidden="${FS_HIDDEN:-20}"
epochs="${FS_EPOCHS:-300}"
out="formations"
only=()
regen=0
while [[ $# -gt 0 ]]; do
  case "$1" in
    -o) mkdir -p "$2"; out="$(cd "$2" && pwd)"; shift 2 ;;
    -c) only+=("$2"); shift 2 ;;
    --regenerate) regen=1; shift ;;
    -h|--help) sed -n '2,14p' "$0"; exit 0 ;;
    *) echo "train_all.sh: unknown option '$1' (see --help)" >&2; exit 2 ;;
  esac
done
[[ -x "$fs_train" ]] || { echo "train_all.sh: fs_train not found at $fs_train (build first or set FS_TRAIN)" >&2; exit 1; }
if [[ $regen == 1 ]]; then "$root/tools/make_data.sh"; fi
cd "$root"  # relative paths in the reports
mkdir -p "$out/weights/datasets" "$out/reports"

# context name, scheme path, weight path (relative to formations/) from contexts.json
mapfile -t rows < <(python3 - "$root/formations/contexts.json" <<'PY'
import json, sys
for c in json.load(open(sys.argv[1]))["contexts"]:
    print(c["name"], c["scheme"], c["weights"])
PY
)
rows+=("normal_expert schemes/modular.json weights/datasets/normal_expert.fsw")
rows+=("normal_novice schemes/modular.json weights/datasets/normal_novice.fsw")

start=$(date +%s)
for row in "${rows[@]}"; do
  read -r name scheme weights <<<"$row"
  if [[ ${#only[@]} -gt 0 && ! " ${only[*]} " == *" $name "* ]]; then continue; fi
  data="formations/data/$name.csv"
  [[ -f "$data" ]] || { echo "train_all.sh: missing data $data" >&2; exit 1; }
  t0=$(date +%s)
  "$fs_train" train --data "$data" --scheme "formations/$scheme" --context "$name" \
    --hidden "$hidden" --epochs "$epochs" --seed 1 --test-seed 2012 --val-seed 1 -j 1 -q \
    --out "$out/$weights" --report "$out/reports/$name.json" >/dev/null
  err=$(python3 -c "import json,sys; print('%.3f' % json.load(open(sys.argv[1]))['test']['mean_error_m'])" "$out/reports/$name.json")
  echo "$name: $(( $(date +%s) - t0 )) s, test mean error ${err} m -> $weights"
done
echo "total $(( $(date +%s) - start )) s"
# The novice nets judged against the expert's placements (the paper's data-set comparison).
if [[ ${#only[@]} -eq 0 ]]; then
  "$fs_train" eval --weights "$out/weights/datasets/normal_novice.fsw" --data "formations/data/normal_expert.csv" \
    --report "$out/reports/normal_novice_on_expert.json" >/dev/null
  "$fs_train" eval --weights "$out/weights/datasets/normal_expert.fsw" --data "formations/data/normal_novice.csv" \
    --report "$out/reports/normal_expert_on_novice.json" >/dev/null
  echo "novice nets on the expert data: $(python3 -c "import json,sys; r=json.load(open(sys.argv[1])); print(json.dumps(r)[:160])" "$out/reports/normal_novice_on_expert.json")"
fi
