#!/usr/bin/env bash
# Box select on a surface in the real window (xvfb-run, Mesa llvmpipe): two stacked unit squares
# seen from above; a box over the whole view selects the visible nodes only (the upper square's),
# and pin-selection pins exactly those, as the exported pins file says; the selected nodes are
# drawn in the selection colour.
#   bash box3d_run.sh BIN_DIR SOURCE_DIR
set -euo pipefail
BIN=$(cd "$1" && pwd)
SRC=$(cd "$2" && pwd)
STUDIO=$BIN/meshsmooth-studio
if ! command -v xvfb-run >/dev/null; then
  echo "SKIP: xvfb-run is not installed (scripts/setup installs it); 3D box select test not run"
  exit 0
fi
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
cd "$T"
# Nodes 0-3 (1-based 1-4): the square at z = 0; nodes 4-7: the same square at z = 1, above it.
cat > stack.obj <<'OBJ'
v 0 0 0
v 1 0 0
v 1 1 0
v 0 1 0
v 0 0 1
v 1 0 1
v 1 1 1
v 0 1 1
f 1 2 3
f 1 3 4
f 5 6 7
f 5 7 8
OBJ
cat > box.txt <<'S'
panels off
fit
unpin-all
screenshot none.png
select-box 0 0 640 480
pin-selection
unpin-all
select-box 0 0 640 480
screenshot selected.png
pin-selection
export out.obj
quit
S
xvfb-run -a -s "-screen 0 1024x768x24" "$STUDIO" --size 640x480 --script box.txt stack.obj \
  > log.txt 2>&1 || { cat log.txt; echo "FAIL: editor run"; exit 1; }
# The camera looks down -z (the eye on +z): the upper square hides the lower one's corners.
pins=$(grep -v '^#' out.pins | sort -n | tr '\n' ' ')
[[ $pins == "4 5 6 7 " ]] || { echo "FAIL: pinned after the box select: '$pins', expected 4 5 6 7"; exit 1; }
python3 - "$SRC/tests/studio" <<'PY' || { echo "FAIL: selection colour"; exit 1; }
import sys
sys.path.insert(0, sys.argv[1])
from pngread import read_png
def cyan(path):  # selected nodes: (0, 0.9, 1) -> (0, 230, 255)
    w, h, rows = read_png(path)
    return sum(1 for y in range(h) for x in range(w)
               if rows[y][3 * x] < 30 and abs(rows[y][3 * x + 1] - 230) < 20 and rows[y][3 * x + 2] > 230)
a, b = cyan("none.png"), cyan("selected.png")
# Four selected nodes, 7-pixel points (partly hidden behind nothing): at least 4 * 12 pixels.
assert a == 0 and b >= 48, (a, b)
print("cyan pixels: none %d, selected %d" % (a, b))
PY
if [[ -n ${MESHSMOOTH_STUDIO_KEEP:-} ]]; then mkdir -p "$MESHSMOOTH_STUDIO_KEEP"; cp ./*.png "$MESHSMOOTH_STUDIO_KEEP"/; fi
echo "PASS: a box over the whole view selected and pinned nodes $pins(the visible ones)"
