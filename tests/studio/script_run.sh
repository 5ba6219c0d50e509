#!/usr/bin/env bash
# meshsmooth-studio in script mode under a virtual X server (Mesa llvmpipe): colours on screen,
# smoothing, pins, undo/redo and export, asserted on the files and pixels it writes.
#   bash script_run.sh BIN_DIR SOURCE_DIR
set -euo pipefail
BIN=$(cd "$1" && pwd)
SRC=$(cd "$2" && pwd)
STUDIO=$BIN/meshsmooth-studio
CLI=$BIN/meshsmooth
if ! command -v xvfb-run >/dev/null; then
  echo "SKIP: xvfb-run is not installed (scripts/setup installs it); studio script test not run"
  exit 0
fi
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
cd "$T"
run_studio() {  # run_studio SCRIPT [MESH]
  xvfb-run -a -s "-screen 0 1280x800x24" "$STUDIO" --size 1000x600 --script "$@"
}

python3 - <<'PY'
# A 2:1 strip: unit square (mean ratio 1), 2x1 rectangle (mean ratio: W = I for a square, so at
# every corner S = diag(2, 1) up to rotation and q = 2 det S / |S|_F^2 = 2*2/(4+1) = 0.8), and a
# separate quad with a straight corner at (3.5, 0.5) (a triangle's outline; that corner's
# Jacobian is 0, so its mean ratio is 0 and it is drawn as invalid), all crossing the line
# y = 0.5. (A separate clockwise triangle no longer serves: each part of a mesh is oriented on its
# own, so it is reversed on loading.)
open("strip.off", "w").write("""OFF
10 3 0
0 0 0
1 0 0
3 0 0
3 1 0
1 1 0
0 1 0
3.5 0 0
4.5 0.5 0
3.5 1 0
3.5 0.5 0
4 0 1 4 5
4 1 2 3 4
4 6 7 8 9
""")
# A 6x6-node quad grid with its 16 interior nodes displaced by a fixed pattern (no element
# inverted): smoothing must improve it. Node 14 = (2, 2) is interior.
pts = []
for j in range(6):
    for i in range(6):
        x, y = float(i), float(j)
        if 0 < i < 5 and 0 < j < 5:
            x += 0.35 * ((i * 7 + j * 3) % 5 - 2) / 2
            y += 0.35 * ((i * 2 + j * 5) % 5 - 2) / 2
        pts.append((x, y))
quads = [(j * 6 + i, j * 6 + i + 1, (j + 1) * 6 + i + 1, (j + 1) * 6 + i)
         for j in range(5) for i in range(5)]
with open("grid.off", "w") as f:
    f.write("OFF\n%d %d 0\n" % (len(pts), len(quads)))
    for x, y in pts:
        f.write("%.17g %.17g 0\n" % (x, y))
    for q in quads:
        f.write("4 %d %d %d %d\n" % q)
PY

# --- 1. colours: the pixel at each element is the colour its quality maps to -------------------
cat > colours.txt <<'S'
panels off   # the mesh fills the window
nodes none
fit
range unit
colormap grayscale
screenshot gray.png
colormap viridis
screenshot viridis.png
reverse on
screenshot reversed.png
reverse off
select-range 0.9 1   # histogram range: the square stays lit, the others dim
screenshot range.png
quit
S
run_studio colours.txt strip.off
python3 - "$SRC/tests/studio" <<'PY'
import sys
sys.path.insert(0, sys.argv[1])
from pngread import read_png

def runs(path):
    """Runs of one colour, at least 20 px long, along the middle row, left to right."""
    w, h, rows = read_png(path)
    assert (w, h) == (1000, 600), (w, h)
    row = rows[h // 2]
    px = [tuple(row[3 * x:3 * x + 3]) for x in range(w)]
    out, start = [], 0
    for x in range(1, w + 1):
        if x == w or max(abs(a - b) for a, b in zip(px[x], px[start])) > 2:
            if x - start >= 20:
                out.append((start, x - start, px[start + (x - start) // 2]))
            start = x
    return out

# matplotlib's viridis at t = 0.8 and 1 (its published table; t = 0.8 is a stop of the 11-stop
# sampling, so no interpolation is involved), computed here, not read from the program.
VIRIDIS_08 = (0.477504, 0.821444, 0.318195)
VIRIDIS_10 = (0.993248, 0.906157, 0.143936)
VIRIDIS_00 = (0.267004, 0.004874, 0.329415)
rgb = lambda c: tuple(round(v * 255) for v in c)
BACKGROUND = rgb((0.16, 0.17, 0.19))
MAGENTA = (255, 0, 255)

def check(path, expected):
    found = [r for r in runs(path) if max(abs(a - b) for a, b in zip(r[2], BACKGROUND)) > 3]
    colours = [r[2] for r in found]
    assert len(found) == 3, "%s: expected 3 element runs on the middle row, got %s" % (path, found)
    for got, want, what in zip(colours, expected, ["square q=1", "rectangle q=0.8", "invalid"]):
        assert max(abs(a - b) for a, b in zip(got, want)) <= 3, \
            "%s: %s drawn %s, expected %s" % (path, what, got, want)
    # Geometry: the rectangle is twice as wide as the square, the triangle as wide as the square
    # at y = 0.5 (edge lines take a pixel or two between runs).
    sq, rect, tri = (r[1] for r in found)
    assert abs(rect - 2 * sq) <= 6 and abs(tri - sq) <= 6, (path, sq, rect, tri)
    print("ok %s: %s" % (path, colours))

check("gray.png", [(255, 255, 255), (204, 204, 204), MAGENTA])
check("viridis.png", [rgb(VIRIDIS_10), rgb(VIRIDIS_08), MAGENTA])
# reversed: q = 1 takes the map's start; 0.8 takes t = 0.2, stop 2 of the 11
check("reversed.png", [rgb(VIRIDIS_00), rgb((0.253935, 0.265254, 0.529983)), MAGENTA])
# Outside the selected range an element is dimmed to 20% of its colour plus 80% of grey 0.35.
dim = lambda c: tuple(0.2 * v + 0.8 * 0.35 for v in c)
check("range.png", [rgb(VIRIDIS_10), rgb(dim(VIRIDIS_08)), rgb(dim((1, 0, 1)))])
PY

# --- 2. smoothing, pins, undo/redo, export -----------------------------------------------------
cat > smooth.txt <<'S'
open grid.off
export before.off
pin 14
step 5
export after.off
screenshot after.png
undo            # every cycle is its own step: back to cycle 4
export undo4.off
redo
export redone.off
jump 0
export undone.off
jump 5
pin-boundary
unpin-all
undo            # back to all boundary pinned + node 14
undo            # back to before pin-boundary (same pins)
export again.off
quit
S
cat > four.txt <<'S'
open grid.off
pin 14
step 4
export four.off
quit
S
run_studio four.txt
run_studio smooth.txt
python3 - "$CLI" <<'PY'
import json, subprocess, sys
cli = sys.argv[1]
def stats(path):
    return json.loads(subprocess.run([cli, "stats", "--json", path], check=True,
                                     capture_output=True, text=True).stdout)["quality"]
def points(path):
    lines = [l.split() for l in open(path) if l.strip() and not l.startswith("#")]
    nv = int(lines[1][0])
    return [tuple(map(float, l[:2])) for l in lines[2:2 + nv]]
before, after = stats("before.off"), stats("after.off")
assert after["mean"] > before["mean"] + 0.01, (before, after)
assert after["min"] > before["min"], (before, after)
p0, p1 = points("before.off"), points("after.off")
boundary = [j * 6 + i for j in range(6) for i in range(6) if i in (0, 5) or j in (0, 5)]
for n in boundary + [14]:
    assert p0[n] == p1[n], "pinned node %d moved: %s -> %s" % (n, p0[n], p1[n])
moved = sum(1 for a, b in zip(p0, p1) if a != b)
assert moved >= 10, "only %d nodes moved" % moved
pins = sorted(int(l) for l in open("after.pins") if l.strip() and not l.startswith("#"))
assert pins == sorted(boundary + [14]), pins
print("ok smoothing: mean %.4f -> %.4f, min %.4f -> %.4f, %d nodes moved" %
      (before["mean"], after["mean"], before["min"], after["min"], moved))
PY
cmp four.off undo4.off     # one undo after 5 cycles = exactly 4 cycles run separately
cmp before.off undone.off   # going back to cycle 0 restores the exact loaded positions
cmp after.off redone.off    # redo the exact later ones
cmp after.off again.off     # pin edits undo without touching positions
cmp after.pins again.pins
echo "ok undo/redo: exports byte-identical"

# --- 3. errors: a bad line and a failing command name the line, exit 2 -------------------------
printf 'panels off\nfrobnicate 3\n' > bad.txt
if run_studio bad.txt strip.off 2> err.txt; then echo "FAIL: bad script accepted"; exit 1; fi
grep -q "bad.txt:2: unknown command 'frobnicate'" err.txt || { cat err.txt; exit 1; }
printf '# pins\npin 3\npin 999\nquit\n' > range.txt
if run_studio range.txt strip.off 2> err.txt; then echo "FAIL: pin 999 accepted"; exit 1; fi
grep -q "range.txt:3: no node 999" err.txt || { cat err.txt; exit 1; }
printf 'open missing.off\n' > missing.txt
if run_studio missing.txt 2> err.txt; then echo "FAIL: missing file accepted"; exit 1; fi
grep -q "missing.txt:1: cannot open: missing.off" err.txt || { cat err.txt; exit 1; }
echo "ok script errors"

# --- 4. without a display: one clear line, non-zero exit ---------------------------------------
if env -u DISPLAY -u WAYLAND_DISPLAY "$STUDIO" strip.off 2> err.txt; then
  echo "FAIL: started without a display"; exit 1
fi
grep -q "no display" err.txt && [ "$(wc -l < err.txt)" -eq 1 ] || { cat err.txt; exit 1; }
echo "ok no display"
