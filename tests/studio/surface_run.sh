#!/usr/bin/env bash
# meshsmooth-studio on a surface (the Stanford bunny) in script mode under a virtual X server
# (Mesa llvmpipe): the 3D view draws the lit surface, five cycles improve it while keeping its
# shape, and the surface options are script commands.
#   bash surface_run.sh BIN_DIR SOURCE_DIR
set -euo pipefail
BIN=$(cd "$1" && pwd)
SRC=$(cd "$2" && pwd)
STUDIO=$BIN/meshsmooth-studio
CLI=$BIN/meshsmooth
if ! command -v xvfb-run >/dev/null; then
  echo "SKIP: xvfb-run is not installed (scripts/setup installs it); studio surface test not run"
  exit 0
fi
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
cd "$T"
cp "$SRC/assets/bunny.obj" bunny.obj

cat > surface.txt <<'S'
fit
screenshot before.png
project on
feature-angle 30
max-deviation 0.025
step 5
screenshot after.png
export after.off
# One colour for every element, no edges and no feature lines: what varies across the surface
# is the lighting.
colormap grayscale
range 0 0.000001
edges off
features off
panels off
screenshot lit.png
quit
S
xvfb-run -a -s "-screen 0 1280x800x24" "$STUDIO" --size 1000x600 --script surface.txt bunny.obj \
  2> log.txt || { cat log.txt; exit 1; }
grep -q "feature-angle 30$" log.txt || { cat log.txt; exit 1; }

python3 - "$CLI" "$SRC/tests/studio" <<'PY'
import json, subprocess, sys
sys.path.insert(0, sys.argv[2])
from pngread import read_png
cli = sys.argv[1]

def run_json(*args):
    return json.loads(subprocess.run([cli, *args, "--json"], check=True, capture_output=True,
                                     text=True).stdout)

before, after = run_json("stats", "bunny.obj")["quality"], run_json("stats", "after.off")["quality"]
assert after["mean"] > before["mean"] + 0.01, (before, after)
assert after["invalid"] == 0 if "invalid" in after else True, after
error = run_json("compare", "bunny.obj", "after.off")["hausdorff"]["relative"]
assert error < 0.05, "geometric error %.4f >= 0.05" % error
print("ok surface smoothing: mean %.4f -> %.4f, geometric error %.4f" %
      (before["mean"], after["mean"], error))

BACKGROUND = tuple(round(v * 255) for v in (0.16, 0.17, 0.19))
def pixel(rows, x, y):
    return tuple(rows[y][3 * x:3 * x + 3])
def is_background(c):
    return max(abs(a - b) for a, b in zip(c, BACKGROUND)) <= 3

# The viewport is right of the 360 px sidebar: its centre is where fit puts the bunny's centre.
for path in ("before.png", "after.png"):
    w, h, rows = read_png(path)
    assert (w, h) == (1000, 600), (w, h)
    c = pixel(rows, 360 + (w - 360) // 2, h // 2)
    assert not is_background(c), "%s: nothing drawn at the viewport's centre (%s)" % (path, c)
print("ok surface drawn at the viewport centre")

# lit.png: every element maps to white, so each surface pixel is white times the headlight
# shading 0.3 + 0.7 |cos|: grey, and different greys across the surface.
w, h, rows = read_png("lit.png")
greys = []
for y in range(h // 4, 3 * h // 4, 4):
    for x in range(w // 4, 3 * w // 4, 4):
        c = pixel(rows, x, y)
        if is_background(c):
            continue
        assert max(c) - min(c) <= 2, "lit.png: (%d, %d) is %s, not grey" % (x, y, c)
        greys.append(c[0])
assert len(greys) > 1000, "lit.png: only %d surface pixels in the middle half" % len(greys)
assert not is_background(pixel(rows, w // 2, h // 2)), "lit.png: centre is background"
lo, hi = min(greys), max(greys)
# Ambient 0.3 bounds the darkest face from below; facing faces reach near white.
assert lo >= round(0.3 * 255) - 3, "lit.png: grey %d darker than the ambient floor" % lo
assert hi - lo >= 80, "lit.png: shading spans only %d..%d (flat, not lit)" % (lo, hi)
distinct = len(set(greys))
assert distinct >= 30, "lit.png: only %d distinct greys" % distinct
print("ok lighting: %d surface pixels, greys %d..%d, %d distinct" % (len(greys), lo, hi, distinct))
PY
# MESHSMOOTH_STUDIO_KEEP=DIR keeps the screenshots (to look at them).
if [ -n "${MESHSMOOTH_STUDIO_KEEP:-}" ]; then cp before.png after.png lit.png "$MESHSMOOTH_STUDIO_KEEP/"; fi
