#!/usr/bin/env bash
# meshsmooth-studio on a surface with real sharp edges (generate holed-block) in script mode under
# a virtual X server: the 3D view draws the engine's feature lines in their colour over the
# surface, a feature angle of 180 degrees (no feature lines) removes them, and inspecting the
# worst element logs its explanation (what limits it), as inspect does for planar meshes.
#   bash features_run.sh BIN_DIR SOURCE_DIR
set -euo pipefail
BIN=$(cd "$1" && pwd)
SRC=$(cd "$2" && pwd)
STUDIO=$BIN/meshsmooth-studio
CLI=$BIN/meshsmooth
if ! command -v xvfb-run >/dev/null; then
  echo "SKIP: xvfb-run is not installed (scripts/setup installs it); studio features test not run"
  exit 0
fi
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
cd "$T"
"$CLI" generate holed-block -o block.off >/dev/null
"$CLI" generate quad-grid --size 16 -o grid.off >/dev/null
worst() {
  python3 -c 'import json, sys; print(json.load(sys.stdin)["worst"][0])'
}
WORST=$("$CLI" stats block.off --json | worst)
GRID_WORST=$("$CLI" stats grid.off --json | worst)

cat > features.txt <<S
panels off
fit
screenshot lines.png
features off
screenshot hidden.png
features on
feature-angle 180
screenshot none.png
feature-angle 30
inspect $WORST
open grid.off
inspect $GRID_WORST
quit
S
xvfb-run -a -s "-screen 0 1280x800x24" "$STUDIO" --size 900x600 --script features.txt block.off \
  2> log.txt || { cat log.txt; exit 1; }

# The explanation of each inspected element: its id and quality, then the verdict with its
# reason (fixed nodes by kind, or free nodes and whether smoothing can move it).
python3 - "$WORST" "$GRID_WORST" <<'PY' || { cat log.txt; exit 1; }
import re, sys
log = open("log.txt").read()
for e in sys.argv[1:]:
    m = re.search(r"element %s \(quality [0-9.]+\): (.*)" % e, log)
    assert m, "no explanation of element %s in the log" % e
    why = m.group(1)
    assert ("free node" in why and ("smoothing can move it" in why or "reaches at most" in why
            or "best position" in why)) or "all " in why and "fixed" in why, why
    print("ok element %s explained: %s" % (e, why))
PY

python3 - "$SRC/tests/studio" <<'PY'
import sys
sys.path.insert(0, sys.argv[1])
from pngread import read_png

# The marked lines' colour (render/mesh_renderer.h kMarkedLineColor): bright red, which the
# viridis fill, its shading, the dark edges and the orange pins never come near.
def is_feature(c):
    return c[0] >= 230 and c[1] <= 60 and c[2] <= 60

def count(path):
    w, h, rows = read_png(path)
    assert (w, h) == (900, 600), (w, h)
    return sum(is_feature(rows[y][3 * x:3 * x + 3]) for y in range(h) for x in range(w))

lines, hidden, none = count("lines.png"), count("hidden.png"), count("none.png")
assert lines >= 2000, "lines.png: only %d feature-line pixels" % lines
assert hidden == 0, "hidden.png (features off): %d feature-line pixels" % hidden
assert none == 0, "none.png (feature-angle 180): %d feature-line pixels" % none
print("ok feature lines: %d pixels; none with the view off or at feature-angle 180" % lines)
PY
# MESHSMOOTH_STUDIO_KEEP=DIR keeps the screenshots (to look at them).
if [ -n "${MESHSMOOTH_STUDIO_KEEP:-}" ]; then cp lines.png hidden.png none.png "$MESHSMOOTH_STUDIO_KEEP/"; fi
