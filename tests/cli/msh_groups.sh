#!/usr/bin/env bash
# MSH physical groups (issue 14): `smooth` of the Gmsh plate in each version and encoding, into
# each version and encoding, writes back its $PhysicalNames and its "wall" line elements (the
# same tags on the same node tags); gmsh, when installed, reads each result and saves the same
# groups and line elements as its own file. The two-material plate keeps its interface nodes.
# Args: BIN_DIR SOURCE_DIR.
set -euo pipefail
BIN=$(cd "$1" && pwd)/meshsmooth
DATA=$2/tests/data
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

# The $PhysicalNames section and the element lines of one type (2.2 ASCII: "tag type ntags ...").
names() { sed -n '/^\$PhysicalNames/,/^\$EndPhysicalNames/p' "$1" | tr -d '\r'; }
elements_of_type() { sed -n '/^\$Elements/,/^\$EndElements/p' "$1" | tr -d '\r' | awk -v t="$2" 'NF > 3 && $2 == t'; }

ref="$DATA/good/plate-gmsh22.msh"
[ "$(elements_of_type "$ref" 1 | wc -l)" -eq 3 ] || fail "reference has no wall lines"
# gmsh renumbers the nodes of a 2.2 file it saves: through gmsh, line elements are compared by
# tags and node positions (the wall is on the fixed boundary).
lines_at() {
  python3 - "$1" <<'PY'
import sys
lines = [l.strip() for l in open(sys.argv[1])]
i = lines.index("$Nodes")
xy = {l.split()[0]: "%.12g %.12g" % tuple(map(float, l.split()[1:3]))
      for l in lines[i + 2:i + 2 + int(lines[i + 1])]}
i = lines.index("$Elements")
for l in lines[i + 2:i + 2 + int(lines[i + 1])]:
    w = l.split()
    if w[1] == "1":
        print(w[0], w[3], w[4], xy[w[5]], xy[w[6]])
PY
}
want_lines=$(lines_at "$ref")
for f in plate-gmsh22 plate-gmsh41 plate-gmsh22-binary plate-gmsh41-binary; do
  for v in 2.2 4.1; do
    for e in ascii binary; do
      "$BIN" smooth "$DATA/good/$f.msh" -o "$T/o.msh" --msh-version $v --$e 2>/dev/null \
        || fail "smooth $f --msh-version $v --$e"
      "$BIN" convert "$T/o.msh" "$T/o22.msh" --msh-version 2.2 --ascii 2>/dev/null \
        || fail "convert $f $v $e to 2.2"
      [ "$(names "$T/o22.msh")" = "$(names "$ref")" ] || fail "$f $v $e: physical names differ"
      [ "$(elements_of_type "$T/o22.msh" 1)" = "$(elements_of_type "$ref" 1)" ] \
        || fail "$f $v $e: line elements differ"
      if command -v gmsh >/dev/null; then
        gmsh "$T/o.msh" -save -format msh22 -o "$T/g22.msh" -v 1 >/dev/null 2>&1 \
          || fail "gmsh cannot read $f written as $v $e"
        [ "$(names "$T/g22.msh")" = "$(names "$ref")" ] || fail "$f $v $e via gmsh: names differ"
        [ "$(lines_at "$T/g22.msh")" = "$want_lines" ] \
          || fail "$f $v $e via gmsh: line elements differ"
        [ "$(elements_of_type "$T/g22.msh" 2 | cut -d' ' -f1-5)" = \
          "$(elements_of_type "$ref" 2 | cut -d' ' -f1-5)" ] \
          || fail "$f $v $e via gmsh: triangle tags differ"
      fi
    done
  done
done

# Two materials: the inclusion circle's nodes do not move in a default smooth; other nodes do.
"$BIN" smooth "$DATA/good/two-material-gmsh22.msh" -o "$T/m.msh" 2>/dev/null || fail "smooth two-material"
python3 - "$DATA/good/two-material-gmsh22.msh" "$T/m.msh" <<'PY' || fail "interface nodes moved"
import math, sys
def nodes(path):
    lines = open(path).read().split("\n")
    i = lines.index("$Nodes")
    return {int(l.split()[0]): tuple(map(float, l.split()[1:3]))
            for l in lines[i + 2:i + 2 + int(lines[i + 1])]}
a, b = nodes(sys.argv[1]), nodes(sys.argv[2])
ring = [t for t, p in a.items() if abs(math.hypot(p[0] - 0.5, p[1] - 0.5) - 0.3) < 1e-9]
assert len(ring) > 8, len(ring)
worst = max(math.dist(a[t], b[t]) for t in ring)
assert worst <= 1e-12, worst
assert max(math.dist(a[t], b[t]) for t in a) > 1e-3  # the rest was smoothed
PY

# --pin-group: by name, every node of the matrix stays, the inclusion's inside moves; an unknown
# group is refused (exit 2) with a line naming it after the read's warnings.
"$BIN" smooth "$DATA/good/two-material-gmsh41.msh" -o "$T/p.msh" --pin-group matrix 2>/dev/null \
  || fail "smooth --pin-group matrix"
python3 - "$DATA/good/two-material-gmsh41.msh" "$T/p.msh" <<'PY' || fail "--pin-group matrix moved it"
import math, sys
def nodes(path):
    lines = [l.strip() for l in open(path)]
    i, pts = lines.index("$Nodes"), {}
    blocks = int(lines[i + 1].split()[0]); i += 2
    for _ in range(blocks):
        n = int(lines[i].split()[3]); tags = lines[i + 1:i + 1 + n]
        for t, l in zip(tags, lines[i + 1 + n:i + 1 + 2 * n]):
            pts[int(t)] = tuple(map(float, l.split()[:2]))
        i += 1 + 2 * n
    return pts
a, b = nodes(sys.argv[1]), nodes(sys.argv[2])
r = lambda p: math.hypot(p[0] - 0.5, p[1] - 0.5)
assert max(math.dist(a[t], b[t]) for t in a if r(a[t]) > 0.3 - 1e-9) == 0.0
assert max(math.dist(a[t], b[t]) for t in a if r(a[t]) < 0.3 - 1e-9) > 1e-3
PY
set +e
"$BIN" smooth "$DATA/good/two-material-gmsh41.msh" -o "$T/p.msh" --pin-group roof 2>"$T/err"
rc=$?
set -e
[ $rc -eq 2 ] && tail -1 "$T/err" | grep -q "^meshsmooth: --pin-group: no physical group 'roof'" \
  || fail "--pin-group roof: exit $rc: $(cat "$T/err")"
