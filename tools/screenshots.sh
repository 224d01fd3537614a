#!/usr/bin/env bash
# Regenerates the editor's screenshots in docs/images/: the real fs_edit window on an Xvfb display (the way
# edit_window_test drives it: Xvfb -fbdir mirrors the screen to an XWD file, xdotool sends the input, the window's
# part of the dump is written as PNG), and fs_edit --script renders of a reviewed snapshot.
#   fs_edit_window.png        formations/data/normal.csv, row 1, the ball dragged to (30, -20): the shipped nets
#                             (blue) and the Delaunay of its rows (orange) follow it
#   fs_edit_help.png          the same window with the help overlay (h)
#   fs_edit_review_draft.png  an added mark snapshot (ball in our corner) against the nets trained on the draft
#   fs_edit_review_after.png  the same snapshot against the shipped nets (trained on the reviewed data)
# Usage: tools/screenshots.sh [-o DIR] [--draft-weights W.fsw]  (default DIR docs/images; without
#   --draft-weights the draft's nets are trained here with fs_train, like tools/train_all.sh does)
# Needs Xvfb and xdotool (tools/setup.sh installs them), python3, a build (build/bin or FS_BIN_DIR).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
bin="${FS_BIN_DIR:-$root/build/bin}"
out="$root/docs/images"
draft_weights=""
while [[ $# -gt 0 ]]; do
  case "$1" in
    -o) mkdir -p "$2"; out="$(cd "$2" && pwd)"; shift 2 ;;
    --draft-weights) draft_weights="$2"; shift 2 ;;
    -h|--help) sed -n '2,13p' "$0"; exit 0 ;;
    *) echo "screenshots.sh: unknown option '$1' (see --help)" >&2; exit 2 ;;
  esac
done
for t in Xvfb xdotool python3; do command -v "$t" >/dev/null || { echo "screenshots.sh: $t not found (tools/setup.sh)" >&2; exit 1; }; done
[[ -x "$bin/fs_edit" ]] || { echo "screenshots.sh: $bin/fs_edit not built" >&2; exit 1; }
work="$(mktemp -d "${TMPDIR:-/tmp}/fs_screens.XXXXXX")"
xvfb=""; app=""
cleanup() {
  [[ -n "$app" ]] && kill "$app" 2>/dev/null || true
  [[ -n "$xvfb" ]] && kill "$xvfb" 2>/dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT
cd "$root"

# --- the scripted renders: a reviewed snapshot against the draft's nets and against the shipped nets
if [[ -z "$draft_weights" ]]; then
  "$root/tools/make_data.sh" -o "$work/data" --draft "$work/draft" >/dev/null
  "$bin/fs_train" train --data "$work/draft/mark.csv" --scheme formations/schemes/modular.json --context mark \
    --hidden 20 --epochs 300 --seed 1 --test-seed 2012 --val-seed 1 -j 1 -q --out "$work/mark_draft.fsw" >/dev/null
  draft_weights="$work/mark_draft.fsw"
fi
# the first snapshot formations/edits/mark.txt adds (rows appended after the draft's 250, less its 5 deletions)
printf "select 245\n" >"$work/select_row_245.txt"
"$bin/fs_edit" --data formations/data/mark.csv --script "$work/select_row_245.txt" --weights "$draft_weights" \
  --render "$work/review_draft.png" >/dev/null
"$bin/fs_edit" --data formations/data/mark.csv --script "$work/select_row_245.txt" --weights formations/weights/mark.fsw \
  --render "$work/review_after.png" >/dev/null

# --- the window on Xvfb
Xvfb -displayfd 3 -screen 0 1024x768x24 -fbdir "$work" -nolisten tcp -noreset >"$work/xvfb.log" 2>&1 3>"$work/display" &
xvfb=$!
for _ in $(seq 100); do [[ -s "$work/display" ]] && break; sleep 0.1; done
display=":$(head -1 "$work/display")"
[[ "$display" != ":" ]] || { echo "screenshots.sh: Xvfb did not start: $(cat "$work/xvfb.log")" >&2; exit 1; }
cp formations/data/normal.csv "$work/normal.csv"
mkdir -m 700 "$work/xdg"
DISPLAY="$display" QT_QPA_PLATFORM=xcb XDG_RUNTIME_DIR="$work/xdg" \
  "$bin/fs_edit" "$work/normal.csv" --weights formations/weights/normal.fsw >"$work/fs_edit.log" 2>&1 &
app=$!
xdo() { DISPLAY="$display" xdotool "$@"; }
wid=""
for _ in $(seq 150); do wid="$(xdo search --onlyvisible --name 'fs_edit - normal.csv' 2>/dev/null | head -1 || true)"; [[ -n "$wid" ]] && break; sleep 0.1; done
[[ -n "$wid" ]] || { echo "screenshots.sh: no fs_edit window: $(cat "$work/fs_edit.log")" >&2; exit 1; }
sleep 1.5  # the first picture shown, the window at its size
eval "$(xdo getwindowgeometry --shell "$wid")"  # X Y WIDTH HEIGHT
# pixel of a field point: 8 px/m, the field's origin as fs_viz FieldCanvas places it (from row 1's ball)
read -r bx by < <(python3 -c "
import csv; r = next(csv.DictReader(open('$work/normal.csv'))); print(r['ball_x'], r['ball_y'])")
px() { python3 -c "print(int($X + 460 + 8 * $1), int($Y + 312 + 8 * $2))"; }
read -r fx fy < <(px "$bx" "$by")
read -r tx ty < <(px 30 -20)
xdo mousemove "$fx" "$fy" sleep 0.3 mousedown 1 sleep 0.2 mousemove $(( (fx + tx) / 2 )) $(( (fy + ty) / 2 )) sleep 0.2 \
  mousemove "$tx" "$ty" sleep 0.2 mouseup 1 sleep 0.2 mousemove 1010 760
sleep 1.5
dump() {  # the window's part of the screen dump as PNG
  python3 - "$work/Xvfb_screen0" "$X" "$Y" "$WIDTH" "$HEIGHT" "$1" <<'PY'
import struct, sys, zlib, os
path, x0, y0, w, h, out = sys.argv[1], *map(int, sys.argv[2:6]), sys.argv[6]
d = open(path, 'rb').read()
be = lambda at: struct.unpack('>I', d[at:at + 4])[0]
header, fmt, width, height, order, bpp, bpl, ncolors = be(0), be(8), be(16), be(20), be(28), be(44), be(48), be(76)
assert fmt == 2 and bpp == 32, 'unexpected XWD layout'
off = header + ncolors * 12
raw = bytearray()
for y in range(y0, y0 + h):
    raw.append(0)
    row = d[off + y * bpl + x0 * 4: off + y * bpl + (x0 + w) * 4]
    for i in range(0, len(row), 4):
        b, g, r = (row[i], row[i + 1], row[i + 2]) if order == 0 else (row[i + 3], row[i + 2], row[i + 1])
        raw += bytes((r, g, b))
chunk = lambda t, data: struct.pack('>I', len(data)) + t + data + struct.pack('>I', zlib.crc32(t + data) & 0xffffffff)
png = b'\x89PNG\r\n\x1a\n' + chunk(b'IHDR', struct.pack('>IIBBBBB', w, h, 8, 2, 0, 0, 0)) + \
      chunk(b'IDAT', zlib.compress(bytes(raw), 9)) + chunk(b'IEND', b'')
tmp = out + '.tmp'
open(tmp, 'wb').write(png)
os.replace(tmp, out)
PY
}
dump "$work/window.png"
xdo key h
sleep 1.5
dump "$work/help.png"
xdo key h sleep 0.3 key Q
for _ in $(seq 50); do kill -0 "$app" 2>/dev/null || break; sleep 0.1; done
app=""
mkdir -p "$out"
for f in window help review_draft review_after; do mv "$work/$f.png" "$out/fs_edit_$f.png"; echo "$out/fs_edit_$f.png"; done
