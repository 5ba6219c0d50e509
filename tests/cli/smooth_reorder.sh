#!/usr/bin/env bash
# meshsmooth smooth --reorder: smoothing in a space-filling-curve numbering gives the output in the
# file's numbering: the same elements line for line, every node where the unreordered run put it
# (to rounding: a node's copies are summed in another order), pinned nodes where they were, the
# VTK quality of each element its own, the worst elements named by the file's ids, and the same
# bytes for any thread count. Args: BIN_DIR SOURCE_DIR.
set -euo pipefail
BIN=$1/meshsmooth
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

"$BIN" generate mixed --size 3000 --target-mean 0.5 --seed 5 -o "$T/in.vtk" 2>/dev/null
printf '11\n400\n1234\n' > "$T/pins.txt"
run() {  # out reorder extra...
  local out=$1 reorder=$2
  shift 2
  "$BIN" smooth "$T/in.vtk" -o "$T/$out" --reorder "$reorder" --pin-file "$T/pins.txt" \
    --cycles 20 --no-polish --report "$T/$out.json" "$@" 2>/dev/null || fail "smooth --reorder $reorder"
}
run off.vtk off
run on.vtk on
run on1.vtk on --threads 1
run on2.vtk on --threads 2
cmp -s "$T/on1.vtk" "$T/on2.vtk" || fail "reordered runs differ between 1 and 2 threads"

python3 - "$T" <<'PY' || fail "reordered output check"
import json, sys
t = sys.argv[1]

def read_vtk(path):
    lines = open(path).read().split("\n")
    i = next(k for k, l in enumerate(lines) if l.startswith("POINTS"))
    n = int(lines[i].split()[1])
    vals = " ".join(lines[i + 1:]).split()
    pts = [tuple(map(float, vals[3 * k:3 * k + 3])) for k in range(n)]
    j = next(k for k, l in enumerate(lines) if l.startswith("POLYGONS") or l.startswith("CELLS"))
    m = int(lines[j].split()[1])
    cells = lines[j + 1:j + 1 + m]
    q = next(k for k, l in enumerate(lines) if "quality" in l and l.startswith("SCALARS"))
    qual = [float(x) for x in " ".join(lines[q + 2:q + 2 + m]).split()[:m]]
    return pts, cells, qual

def read_input(path):
    lines = open(path).read().split("\n")
    i = next(k for k, l in enumerate(lines) if l.startswith("POINTS"))
    n = int(lines[i].split()[1])
    vals = " ".join(lines[i + 1:]).split()
    return [tuple(map(float, vals[3 * k:3 * k + 3])) for k in range(n)]

p_off, c_off, q_off = read_vtk(t + "/off.vtk")
p_on, c_on, q_on = read_vtk(t + "/on.vtk")
assert c_off == c_on, "element lines differ: the file's numbering was not restored"
assert len(p_off) == len(p_on)
worst = max(max(abs(a - b) for a, b in zip(u, v)) for u, v in zip(p_off, p_on))
assert worst < 1e-9, "positions differ by %g" % worst
assert max(abs(a - b) for a, b in zip(q_off, q_on)) < 1e-9, "per-element quality misplaced"
inp = read_input(t + "/in.vtk")
for pin in (11, 400, 1234):
    assert p_on[pin] == inp[pin], "pinned node %d moved" % pin
moved = sum(1 for a, b in zip(inp, p_on) if a != b)
assert moved > len(inp) // 2, "the reordered run did not smooth (%d nodes moved)" % moved
r_off = json.load(open(t + "/off.vtk.json"))
r_on = json.load(open(t + "/on.vtk.json"))
assert r_on["reordered"] is True and r_off["reordered"] is False
assert [w["element"] for w in r_on["worst"]] == [w["element"] for w in r_off["worst"]], \
    "worst elements not in the file's numbering"
PY
echo "smooth_reorder.sh: ok"
