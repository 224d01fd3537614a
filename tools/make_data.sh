#!/usr/bin/env bash
# Makes formations/data/<context>.csv the way the shipped data was made: the rule generator's draft
# (tools/make_snapshots.py), then the expert's review of each context in fs_edit, replayed from
# formations/edits/<context>.txt (fs_edit --script). Deterministic: the same inputs give the same bytes.
# The comparison sets normal_expert and normal_novice have no edit script: they are shipped as drafted.
#
# Usage: tools/make_data.sh [-o OUTDIR] [--draft DIR]
#   -o OUTDIR     write the data sets there (default: formations/data)
#   --draft DIR   keep the drafts in DIR (default: a temporary directory, removed afterwards)
# Env: FS_EDIT (default build/bin/fs_edit).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
fs_edit="${FS_EDIT:-$root/build/bin/fs_edit}"
out="$root/formations/data"
draft=""
while [[ $# -gt 0 ]]; do
  case "$1" in
    -o) mkdir -p "$2"; out="$(cd "$2" && pwd)"; shift 2 ;;
    --draft) mkdir -p "$2"; draft="$(cd "$2" && pwd)"; shift 2 ;;
    -h|--help) sed -n '2,11p' "$0"; exit 0 ;;
    *) echo "make_data.sh: unknown option '$1' (see --help)" >&2; exit 2 ;;
  esac
done
[[ -x "$fs_edit" ]] || { echo "make_data.sh: fs_edit not found at $fs_edit (build first or set FS_EDIT)" >&2; exit 1; }
if [[ -z "$draft" ]]; then
  draft="$(mktemp -d "${TMPDIR:-/tmp}/fs_draft.XXXXXX")"
  trap 'rm -rf "$draft"' EXIT
fi
mkdir -p "$out"
python3 "$root/tools/make_snapshots.py" --out "$draft" >/dev/null
cd "$root"  # the scripts' names as fs_edit reports them in errors: formations/edits/<context>.txt
for csv in "$draft"/*.csv; do
  name="$(basename "$csv" .csv)"
  script="formations/edits/$name.txt"
  if [[ -f "$script" ]]; then
    # --force: the data set is this pipeline's product, rewritten from the draft every time
    "$fs_edit" --data "$csv" --script "$script" --out "$out/$name.csv.tmp.$$" --force >/dev/null
    mv "$out/$name.csv.tmp.$$" "$out/$name.csv"
    echo "$name: $(( $(wc -l <"$csv") - 1 )) drafted, $(( $(wc -l <"$out/$name.csv") - 1 )) after $script"
  else
    cp "$csv" "$out/$name.csv.tmp.$$" && mv "$out/$name.csv.tmp.$$" "$out/$name.csv"
    echo "$name: $(( $(wc -l <"$csv") - 1 )) drafted, no edit script: shipped as drafted"
  fi
done
for script in formations/edits/*.txt; do
  [[ -f "$draft/$(basename "$script" .txt).csv" ]] || { echo "make_data.sh: $script has no draft context" >&2; exit 1; }
done
