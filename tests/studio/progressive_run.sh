#!/usr/bin/env bash
# The progressive full redraw (render/progressive_redraw.*) in script mode under a virtual X
# server (Mesa llvmpipe): with one 4,096-primitive chunk a frame (`progressive 1`) the pictures
# build up over many frames, and every screenshot, which waits for the complete picture, is
# pixel-identical to the one drawn in a single frame (`progressive off`): fill, edges, all nodes,
# the ghost and the split view's two renderers, in 2D and on a surface (depth test, polygon
# offset), including a pass restarted by a change half-way.
#   bash progressive_run.sh BIN_DIR SOURCE_DIR
set -euo pipefail
BIN=$(cd "$1" && pwd)
SRC=$(cd "$2" && pwd)
STUDIO=$BIN/meshsmooth-studio
if ! command -v xvfb-run >/dev/null; then
  echo "SKIP: xvfb-run is not installed (scripts/setup installs it); progressive test not run"
  exit 0
fi
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
cd "$T"
# 100 x 100 quads: 20,000 display triangles (5 chunks), 20,200 edges (5), 10,201 nodes (3).
"$BIN/meshsmooth" generate quad-grid --size 10000 -o grid.off >/dev/null
cp "$SRC/assets/bunny.obj" bunny.obj

for mode in off 1; do
  mkdir -p "$mode"
  cat > "$mode/script.txt" <<S
panels off
progressive $mode
open grid.off
nodes all
ghost on
step 2
split on
screenshot $mode/grid.png
colormap coolwarm
frames 3        # a pass in progress ...
colormap turbo  # ... restarted by a change
screenshot $mode/turbo.png
open bunny.obj
nodes all
split off
fit
screenshot $mode/bunny.png
quit
S
  xvfb-run -a -s "-screen 0 1280x800x24" "$STUDIO" --size 1000x600 --timing \
    --script "$mode/script.txt" 2> "$mode/stderr.txt" || {
    cat "$mode/stderr.txt"
    exit 1
  }
done

python3 - "$SRC/tests/studio" <<'PY'
import re, sys
sys.path.insert(0, sys.argv[1])
from pngread import read_png

def frames(mode):
    m = re.search(r"full picture frames +n=(\d+) +median (\d+) +max (\d+)", open(mode + "/stderr.txt").read())
    assert m, mode + ": no 'full picture frames' timing line"
    return int(m.group(3))

# One frame per picture without progression; with one chunk a frame the grid's split view (two
# renderers: 2 x (5 fill + 5 ghost + 5 edge + 3 node chunks)) takes many.
assert frames("off") == 1, frames("off")
assert frames("1") >= 20, frames("1")
for name in ["grid", "turbo", "bunny"]:
    a, b = read_png("off/%s.png" % name), read_png("1/%s.png" % name)
    assert a[:2] == b[:2] == (1000, 600), (a[:2], b[:2])
    colours = set()
    for row in a[2]:
        colours.update(bytes(row[i:i + 3]) for i in range(0, len(row), 3 * 7))
    assert len(colours) > 20, "%s: a picture of %d colours is no test" % (name, len(colours))
    diff = sum(1 for ra, rb in zip(a[2], b[2]) for x, y in zip(ra, rb) if x != y)
    assert diff == 0, "%s: %d bytes differ between progressive and one-frame drawing" % (name, diff)
    print("ok %s: progressive picture identical to the one-frame one (%d colours)" % (name, len(colours)))
print("ok frames per picture: off %d, one chunk a frame up to %d" % (frames("off"), frames("1")))
PY
