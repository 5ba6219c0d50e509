#!/usr/bin/env bash
# The editor's panels under a virtual X server (Mesa llvmpipe), at the 1600x1000 a user has:
# the SSO inspector and the statistics agree with `meshsmooth stats`, on a surface (the
# Stanford bunny) and a planar mesh; the statistics table is right on the first frame after
# `open`; the histogram has its axis and follows the data; the convergence plot has its axes;
# the sidebar fits the window; the pointer leaves no trace in a script's screenshots; dense
# edges fade.
#   bash panels_run.sh BIN_DIR SOURCE_DIR
set -euo pipefail
BIN=$(cd "$1" && pwd)
SRC=$(cd "$2" && pwd)
STUDIO=$BIN/meshsmooth-studio
CLI=$BIN/meshsmooth
for tool in xvfb-run xdotool; do
  if ! command -v $tool >/dev/null; then
    echo "SKIP: $tool is not installed (scripts/setup installs it); studio panels test not run"
    exit 0
  fi
done
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
cd "$T"
export PYTHONPATH="$SRC/tests/studio"
cp "$SRC/assets/bunny.obj" bunny.obj
"$CLI" generate plate -o plate.off 2> /dev/null
"$CLI" generate noisy-sphere -o sphere.off 2> /dev/null  # smoothed: every q in [0.9, 1]
run_studio() {  # run_studio SIZE SCRIPT [POINTER_X POINTER_Y]: stdout is the script's print lines
  local size=$1 script=$2 px=${3:-1599} py=${4:-999}
  xvfb-run -a -s "-screen 0 1600x1000x24" bash -c \
    'xdotool mousemove "$1" "$2"; exec "$3" --size "$4" --script "$5"' _ \
    "$px" "$py" "$STUDIO" "$size" "$script"
}

# --- 1. the inspector's q before is the statistics' quality, on a surface and a planar mesh ---
for mesh in bunny.obj plate.off; do
  "$CLI" stats --json "$mesh" > "$mesh.stats.json" 2> /dev/null
  python3 - "$mesh" > "$mesh.script" <<'PY'
import json, sys
mesh = sys.argv[1]
stats = json.load(open(mesh + ".stats.json"))
n = stats["elements"]
# The worst element, element 100 (the bunny's read -0.27 when the inspector took its shadow on
# xy; its quality is 0.85), and a spread of others.
elements = [stats["worst"][0], 100] + list(range(7, n, n // 12))
print("open " + mesh)
for e in elements:
    print("inspect %d\nprint inspector" % e)
print("quit")
PY
  run_studio 1600x1000 "$mesh.script" > "$mesh.inspector.jsonl" 2> /dev/null
  python3 - "$CLI" "$mesh" <<'PY'
import json, subprocess, sys
cli, mesh = sys.argv[1:3]
stats = json.load(open(mesh + ".stats.json"))
printed = [json.loads(l) for l in open(mesh + ".inspector.jsonl")]
assert len(printed) >= 12, "%s: %d inspector lines" % (mesh, len(printed))

def read_mesh_text(path):
    """Nodes (xyz) and elements (0-based) of an OFF or OBJ file."""
    pts, elems = [], []
    lines = [l.split() for l in open(path) if l.strip() and not l.startswith("#")]
    if path.endswith(".off"):
        nv, ne = int(lines[1][0]), int(lines[1][1])
        pts = [tuple(map(float, l[:3])) for l in lines[2:2 + nv]]
        elems = [list(map(int, l[1:1 + int(l[0])])) for l in lines[2 + nv:2 + nv + ne]]
    else:
        for l in lines:
            if l[0] == "v":
                pts.append(tuple(map(float, l[1:4])))
            elif l[0] == "f":
                elems.append([int(t.split("/")[0]) - 1 for t in l[1:]])
    return pts, elems

pts, elems = read_mesh_text(mesh)
# The worst element is the statistics' minimum.
worst = printed[0]
assert worst["element"] == stats["worst"][0]
assert abs(worst["q_before"] - stats["quality"]["min"]) < 1e-9, (worst, stats["quality"])
# Every other one: that element alone, as `meshsmooth stats` reads it (a lone polygon is a
# planar mesh in its own plane).
for p in printed:
    e = p["element"]
    with open("one.off", "w") as f:
        f.write("OFF\n%d 1 0\n" % len(elems[e]))
        for v in elems[e]:
            f.write("%.17g %.17g %.17g\n" % pts[v])
        f.write("%d %s\n" % (len(elems[e]), " ".join(str(i) for i in range(len(elems[e])))))
    one = json.loads(subprocess.run([cli, "stats", "--json", "one.off"], check=True,
                                    capture_output=True, text=True).stdout)
    assert abs(p["q_before"] - one["quality"]["mean"]) < 1e-9, \
        "%s element %d: inspector %.12f, stats %.12f" % (mesh, e, p["q_before"],
                                                          one["quality"]["mean"])
    assert p["nodes"] == len(elems[e]) and p["lambda"] >= 0 and p["k"] > 0, p
e100 = [p for p in printed if p["element"] == 100][0]
print("ok inspector = stats on %d elements of %s (element 100: q %.4f -> %.4f)" %
      (len(printed), mesh, e100["q_before"], e100["q_after"]))
PY
done

# --- 2. the statistics table on the first frame after open ------------------------------------
cat > first.txt <<'S'
open plate.off
screenshot first.png
print stats
frames 10
screenshot later.png
quit
S
run_studio 1600x1000 first.txt > first.json 2> /dev/null
python3 - plate.off.stats.json <<'PY'
import json, sys
from pngread import read_png
printed, cli = json.load(open("first.json")), json.load(open(sys.argv[1]))
assert printed == cli, "print stats differs from stats --json:\n%s\n%s" % (printed, cli)
# The sidebar (the panels above the log) of the first frame is the settled one's, pixel for
# pixel: no table drawn with its columns one character wide.
_, _, first = read_png("first.png")
_, _, later = read_png("later.png")
differ = [y for y in range(800) if first[y][:3 * 360] != later[y][:3 * 360]]
assert not differ, "first frame after open differs from a later one in sidebar rows %s" % differ[:10]
print("ok first frame: statistics = stats --json, sidebar identical to 10 frames later")
PY

# --- 3. histogram, colour range mark and convergence plot ------------------------------------
cat > plots.txt <<'S'
open sphere.off
step 8
histogram-range data
screenshot data.png
histogram-range unit
screenshot unit.png
histogram-range data
range 0.9 0.95
screenshot marked.png
open plate.off
step 3
screenshot planar.png
quit
S
run_studio 1600x1000 plots.txt > /dev/null 2>&1
python3 - <<'PY'
from pngread import read_png
PLOT_BG = (25, 25, 28)

def plot_boxes(rows):
    """The sidebar's plot rectangles (histogram, then convergence plot), top to bottom, as
    (x0, y0, x1, y1): runs of rows with at least 30 pixels of the plots' background (bars,
    lines and labels cover the rest), across gaps of a row or two (grid lines)."""
    boxes, run = [], []
    for y in range(len(rows)):
        xs = [x for x in range(360) if tuple(rows[y][3 * x:3 * x + 3]) == PLOT_BG]
        if len(xs) >= 30:
            if run and y - run[-1][0] > 3:
                boxes.append(run)
                run = []
            run.append((y, xs[0], xs[-1]))
    if run:
        boxes.append(run)
    return [(min(r[1] for r in b), b[0][0], max(r[2] for r in b), b[-1][0]) for b in boxes
            if b[-1][0] - b[0][0] > 40]

def px(rows, x, y):
    return tuple(rows[y][3 * x:3 * x + 3])

def bar_columns(rows, box):
    """Columns of the histogram with a bar pixel in its lower half."""
    x0, y0, x1, y1 = box
    return [x for x in range(x0 + 20, x1) if any(
        px(rows, x, y) != PLOT_BG and max(px(rows, x, y)) > 60 for y in range((y0 + y1) // 2, y1 - 2))]

def label_clusters(rows, y_from, y_to, x0, x1, test):
    """Groups of adjacent columns holding label pixels between rows y_from and y_to."""
    cols = [x for x in range(x0, x1) if any(test(px(rows, x, y)) for y in range(y_from, y_to))]
    return sum(1 for i, x in enumerate(cols) if i == 0 or x > cols[i - 1] + 6)

light = lambda c: min(c) >= 150 and max(c) - min(c) < 20
cyan = lambda c: c[2] > 200 and c[1] > 150 and c[0] < 140
shots = {n: read_png(n + ".png")[2] for n in ("data", "unit", "marked", "planar")}
for name, rows in shots.items():
    boxes = plot_boxes(rows)
    assert len(boxes) >= 2, "%s: expected the histogram and the convergence plot, got %s" % (name, boxes)
    hist, conv = boxes[0], boxes[1]
    # The quality axis under the histogram: tick labels at round values (0.0, 0.2, ... over
    # [0, 1]; the fitted smoothed sphere's 0.85, 0.90, ...).
    n = label_clusters(rows, hist[3] + 10, hist[3] + 28, hist[0], hist[2] + 1, light)
    assert n >= (6 if name == "unit" else 3), "%s: %d tick labels under the histogram" % (name, n)
    # The convergence plot: quality labels left of its axis, cycle labels under it.
    n = label_clusters(rows, conv[1] + 20, conv[3] - 30, conv[0], conv[0] + 34, light)
    assert n >= 1, "%s: no quality labels on the convergence plot" % name
    has_error_axis = label_clusters(rows, conv[1], conv[3], conv[2] - 44, conv[2] + 1, cyan) > 0
    assert has_error_axis == (name != "planar"), "%s: geometric error axis %s" % (name, has_error_axis)
    shots[name] = (rows, hist)
# The bins follow the data: fitted, the smoothed sphere's bars fill the plot; over [0, 1] they
# crowd into its right part.
for name, want in (("data", 0.4), ("unit", None)):
    rows, (x0, y0, x1, y1) = shots[name]
    cols = bar_columns(rows, (x0, y0, x1, y1))
    spread = (cols[-1] - cols[0]) / (x1 - x0)
    if want:
        assert spread > want, "%s: bars span %.2f of the histogram" % (name, spread)
    else:
        assert cols[0] > x0 + 0.7 * (x1 - x0), "%s: bars start at %.2f" % (name, (cols[0] - x0) / (x1 - x0))
    print("ok histogram %s: bars over %.2f of the width" % (name, spread))
# The colour range [0.9, 0.95] marked by two white lines inside the fitted histogram.
rows, (x0, y0, x1, y1) = shots["marked"]
lines = [x for x in range(x0 + 40, x1 - 2)
         if sum(1 for y in range(y0 + 2, y0 + (y1 - y0) // 3) if light(px(rows, x, y))) > 8]
assert len(lines) >= 2, "colour range marks at columns %s" % lines
rows_u, box_u = shots["data"]
assert not [x for x in range(x0 + 40, x1 - 2)
            if sum(1 for y in range(y0 + 2, y0 + (y1 - y0) // 3) if light(px(rows_u, x, y))) > 8]
print("ok colour range marked at columns %s; axes on both plots" % lines)
PY

# --- 4. the sidebar fits 1600x1000, with the inspector open on a smoothed surface -------------
cat > fit.txt <<'S'
open bunny.obj
step 3
inspect 100
screenshot fit.png
quit
S
run_studio 1600x1000 fit.txt > /dev/null 2>&1
mv fit.png fit1000.png
run_studio 1600x700 fit.txt > /dev/null 2>&1
python3 - <<'PY'
from pngread import read_png
GRAB = (79, 79, 79)  # Dear ImGui's dark scrollbar grab

def grab_rows(path):
    w, h, rows = read_png(path)
    # The panels' scrollbar, right of the sidebar, above the log (its bottom 100 rows).
    return sum(1 for y in range(h - 100) if any(
        max(abs(a - b) for a, b in zip(rows[y][3 * x:3 * x + 3], GRAB)) <= 2 for x in range(340, 360)))

assert grab_rows("fit.png") > 20, "the check finds no scrollbar even at 700 rows"
assert grab_rows("fit1000.png") == 0, "the sidebar scrolls at 1600x1000"
print("ok sidebar fits 1600x1000 (scrolls at 1600x700)")
PY

# --- 5. the pointer leaves no trace: over the histogram, or in a corner, the same picture -----
# The window is focused and the pointer moved once the script is under way (an unfocused
# window gets no pointer position), then the script draws 300 more frames and takes its shot.
cat > pointer.txt <<'S'
open plate.off
screenshot ready.png
frames 300
screenshot pointer.png
quit
S
cat > pointer.sh <<'SH2'
"$1" --size 1600x1000 --script pointer.txt > /dev/null 2>&1 &
pid=$!
for _ in $(seq 600); do [[ -e ready.png ]] && break; sleep 0.05; done
win=$(xdotool search --name "meshsmooth studio" | head -1)
xdotool windowfocus "$win" 2> /dev/null || true
xdotool mousemove "$2" "$3"
wait $pid
SH2
rm -f ready.png
xvfb-run -a -s "-screen 0 1600x1000x24" bash pointer.sh "$STUDIO" 170 520
mv pointer.png over.png
rm -f ready.png
xvfb-run -a -s "-screen 0 1600x1000x24" bash pointer.sh "$STUDIO" 1599 999
cmp over.png pointer.png || { echo "FAIL: the pointer over the histogram changed the screenshot"; exit 1; }
echo "ok pointer: no hover trace in script screenshots"

# --- 6. dense edges fade: a fine block keeps its colour, a coarse one keeps its edges ---------
python3 - <<'PY'
pts, quads = [], []
def block(x0, n, h):
    base = len(pts)
    pts.extend((x0 + i * h, j * h) for j in range(n + 1) for i in range(n + 1))
    quads.extend((base + j * (n + 1) + i, base + j * (n + 1) + i + 1, base + (j + 1) * (n + 1) + i + 1,
                  base + (j + 1) * (n + 1) + i) for j in range(n) for i in range(n))
block(0.0, 250, 0.004)  # about 1.6 px a cell at 1000x600
block(1.2, 5, 0.2)      # about 80 px a cell
with open("blocks.off", "w") as f:
    f.write("OFF\n%d %d 0\n" % (len(pts), len(quads)))
    f.writelines("%.17g %.17g 0\n" % p for p in pts)
    f.writelines("4 %d %d %d %d\n" % q for q in quads)
PY
cat > edges.txt <<'S'
panels off
open blocks.off
nodes none
screenshot edges.png
edges off
screenshot plain.png
quit
S
run_studio 1000x600 edges.txt > /dev/null 2>&1
python3 - <<'PY'
from pngread import read_png
_, h, on = read_png("edges.png")
_, _, off = read_png("plain.png")
row = off[h // 2]
# The two blocks along the middle row: runs of the fill colour (every square has q = 1).
runs, start = [], None
for x in range(1000):
    yellow = row[3 * x] > 200 and row[3 * x + 1] > 200 and row[3 * x + 2] < 100
    if yellow and start is None:
        start = x
    elif not yellow and start is not None:
        runs.append((start, x))
        start = None
assert len(runs) == 2, runs
(fa, fb), (ca, cb) = runs
ys = range(h // 2 - 100, h // 2 + 100)
diff = max(abs(on[y][i] - off[y][i]) for y in ys for i in range(3 * (fa + 5), 3 * (fb - 5)))
assert diff <= 3, "edges darken the fine block by up to %d levels" % diff
dark = sum(1 for y in ys for x in range(ca + 5, cb - 5) if max(on[y][3 * x:3 * x + 3]) < 80)
assert dark > 300, "only %d edge pixels in the coarse block" % dark
print("ok edges: fine block unchanged (max diff %d), coarse block %d edge pixels" % (diff, dark))
PY
