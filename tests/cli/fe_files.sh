#!/usr/bin/env bash
# Finite-element files (issue 14): every output, extension, report path and option is checked
# before the input is read; --report - is stdout; volume meshes are refused with exit 2; an MSH
# comes back in its own version and encoding unless told otherwise, and the gmsh binary (when
# installed) reads every one; a planar mesh in any plane is planar. Args: BIN_DIR SOURCE_DIR.
set -euo pipefail
BIN=$(cd "$1" && pwd)/meshsmooth
DATA=$2/tests/data
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

# A command that must exit 2 with one line on stderr matching a pattern.
refused() {
  local pattern=$1; shift
  set +e
  "$@" >"$T/out" 2>"$T/err"; local rc=$?
  set -e
  [ $rc -eq 2 ] && [ "$(wc -l < "$T/err")" -eq 1 ] && grep -q -- "$pattern" "$T/err" \
    || fail "$*: exit $rc: $(cat "$T/err")"
}

# Fail fast: the input would fail to parse, yet each error names the output, report or option.
printf 'this is not a mesh\n' > "$T/bad.obj"
refused "^meshsmooth: /nonexistent/x.obj: cannot write: folder '/nonexistent'" \
  "$BIN" smooth "$T/bad.obj" -o /nonexistent/x.obj
refused "^meshsmooth: $T/x.xyz: unknown mesh format '.xyz'" "$BIN" smooth "$T/bad.obj" -o "$T/x.xyz"
refused "^meshsmooth: $T: is a folder" "$BIN" smooth "$T/bad.obj" -o "$T"
refused "^meshsmooth: /nonexistent/r.json: cannot write" \
  "$BIN" smooth "$T/bad.obj" -o "$T/x.obj" --report /nonexistent/r.json
refused "^meshsmooth: --binary: .*\.obj has no binary form" \
  "$BIN" smooth "$T/bad.obj" -o "$T/x.obj" --binary
refused "^meshsmooth: --msh-version: .*x.ply is not an .msh file" \
  "$BIN" smooth "$T/bad.obj" -o "$T/x.ply" --msh-version 2.2
refused "^meshsmooth: --cycles: " "$BIN" smooth "$T/bad.obj" -o "$T/x.obj" --cycles -1
refused "^meshsmooth: $T/nopins.txt: cannot open pin file" \
  "$BIN" smooth "$T/bad.obj" -o "$T/x.obj" --pin-file "$T/nopins.txt"
refused "^meshsmooth: /nonexistent/x.ply: cannot write" "$BIN" convert "$T/bad.obj" /nonexistent/x.ply
refused "^meshsmooth: /nonexistent/g.obj: cannot write" "$BIN" generate quad-grid -o /nonexistent/g.obj
[ ! -e "$T/x.obj" ] || fail "an output was written by a refused run"
# The input is still read, and named, once the outputs are fine.
refused "^meshsmooth: $T/bad.obj" "$BIN" smooth "$T/bad.obj" -o "$T/x.obj"

# --report - writes the JSON to stdout (and no file named '-'); the summary stays on stderr.
"$BIN" generate quad-grid --size 64 -o "$T/g.obj" 2>/dev/null
(cd "$T" && "$BIN" smooth g.obj -o s.obj --report - >"$T/report.json" 2>"$T/err") \
  || fail "smooth --report -: $(cat "$T/err")"
[ ! -e "$T/-" ] || fail "--report - wrote a file named -"
python3 -c 'import json, sys; j = json.load(open(sys.argv[1])); assert j["output"] == "s.obj", j["output"]' \
  "$T/report.json" || fail "--report - did not print the report"
grep -q "^meshsmooth: smooth" "$T/err" || fail "no summary on stderr"

# Volume meshes: stats, smooth and convert read them as volumes; a surface output is refused.
for f in tet-box-gmsh22.msh tet-box-gmsh41-binary.msh tet-box.vtk tet-box.mesh; do
  "$BIN" stats "$DATA/volume/$f" >"$T/st" 2>"$T/err" || fail "stats $f: $(cat "$T/err")"
  grep -q "100 cells" "$T/st" || fail "stats $f: $(head -1 "$T/st")"
  "$BIN" smooth "$DATA/volume/$f" -o "$T/v.vtk" --cycles 5 2>"$T/err" || fail "smooth $f: $(cat "$T/err")"
  grep -q "invalid 0 -> 0" "$T/err" || fail "smooth $f: $(cat "$T/err")"
  "$BIN" convert "$DATA/volume/$f" "$T/v.mesh" 2>"$T/err" || fail "convert $f: $(cat "$T/err")"
  refused "unknown volume mesh format '.obj'" "$BIN" convert "$DATA/volume/$f" "$T/x.obj"
  refused "--binary: volume meshes are written in ASCII" "$BIN" convert "$DATA/volume/$f" "$T/x.msh" --binary
done
[ ! -e "$T/x.obj" ] || fail "a refused volume conversion wrote x.obj"

# MSH version and encoding kept by smooth and convert, or chosen; gmsh reads each back.
header() { sed -n 2p "$1" | tr -d '\r'; }
for f in plate-gmsh22 plate-gmsh41 plate-gmsh22-binary plate-gmsh41-binary; do
  want=$(header "$DATA/good/$f.msh")
  "$BIN" smooth "$DATA/good/$f.msh" -o "$T/s.msh" 2>/dev/null || fail "smooth $f"
  [ "$(header "$T/s.msh")" = "$want" ] || fail "smooth $f wrote '$(header "$T/s.msh")', not '$want'"
  "$BIN" convert "$DATA/good/$f.msh" "$T/c.msh" 2>/dev/null || fail "convert $f"
  [ "$(header "$T/c.msh")" = "$want" ] || fail "convert $f wrote '$(header "$T/c.msh")'"
  for v in 2.2 4.1; do
    for e in ascii binary; do
      "$BIN" smooth "$DATA/good/$f.msh" -o "$T/o.msh" --msh-version $v --$e 2>/dev/null \
        || fail "smooth $f --msh-version $v --$e"
      want_e=$([ $e = binary ] && echo 1 || echo 0)
      [ "$(header "$T/o.msh")" = "$v $want_e 8" ] || fail "$f $v $e: '$(header "$T/o.msh")'"
      if command -v gmsh >/dev/null; then
        gmsh "$T/o.msh" -save -format msh41 -o "$T/back.msh" -v 1 >/dev/null 2>&1 \
          || fail "gmsh cannot read $f written as $v $e"
        n=$("$BIN" stats "$T/back.msh" 2>/dev/null | head -1)
        m=$("$BIN" stats "$T/o.msh" 2>/dev/null | head -1)
        [ "${n#*: }" = "${m#*: }" ] || fail "$f $v $e through gmsh: $n vs $m"
      fi
    done
  done
done
# From a non-MSH input: MSH 4.1 ASCII.
"$BIN" convert "$T/g.obj" "$T/g.msh" 2>/dev/null
[ "$(header "$T/g.msh")" = "4.1 0 8" ] || fail "obj -> msh: $(header "$T/g.msh")"
# Planar by the best-fit plane: the plate in the xz plane, with one node at z = 1e-12 and in a
# general plane smooths as in xy (rotated back), and the summary and report say which path.
"$BIN" generate plate --size 600 -o "$T/p.off" 2>/dev/null
python3 - "$T" <<'PY'
import math, sys
t = sys.argv[1]
lines = open(t + "/p.off").read().split("\n")
nv = int(lines[1].split()[0])
axis = [1 / math.sqrt(14), 2 / math.sqrt(14), 3 / math.sqrt(14)]
def general(p):  # 0.7 rad about (1, 2, 3), then a shift
    c, s = math.cos(0.7), math.sin(0.7)
    d = sum(a * v for a, v in zip(axis, p))
    cr = (axis[1] * p[2] - axis[2] * p[1], axis[2] * p[0] - axis[0] * p[2], axis[0] * p[1] - axis[1] * p[0])
    return [p[i] * c + cr[i] * s + axis[i] * d * (1 - c) + (3, -2, 5)[i] for i in range(3)]
moves = {"xz": lambda p, i: (p[0], 0.0, p[1]),
         "eps": lambda p, i: (p[0], p[1], 1e-12 if i == 7 else p[2]),
         "gen": lambda p, i: general(p),
         "bent": lambda p, i: (p[0], p[1], 0.01 * p[0] * p[0])}
for name, move in moves.items():
    out = lines[:2]
    for i in range(nv):
        out.append(" ".join(repr(v) for v in move(tuple(map(float, lines[2 + i].split())), i)))
    open("%s/p-%s.off" % (t, name), "w").write("\n".join(out + lines[2 + nv:]))
PY
check_plane() {  # NAME OPTIONS...: smooth p.off and p-NAME.off, compare the nodes
  local name=$1; shift
  "$BIN" smooth "$T/p.off" -o "$T/s.off" "$@" 2>/dev/null
  "$BIN" smooth "$T/p-$name.off" -o "$T/s-$name.off" --report "$T/r-$name.json" "$@" 2>"$T/err" \
    || fail "smooth p-$name: $(cat "$T/err")"
  python3 - "$T" "$name" <<'PY' || fail "plane $name: $(cat "$T/err")"
import json, math, re, sys
t, name = sys.argv[1], sys.argv[2]
def nodes(f):
    lines = open(f).read().split("\n")
    return [tuple(map(float, lines[2 + i].split())) for i in range(int(lines[1].split()[0]))]
err = open(t + "/err").read()
report = json.load(open("%s/r-%s.json" % (t, name)))
if name == "bent":
    assert re.search(r", surface\n", err) and report["path"] == "surface", (err, report["path"])
    sys.exit(0)
assert report["path"] == "planar", report["path"]
n = report["plane_normal"]
assert re.search(r"planar \(plane normal %.6g %.6g %.6g\)" % tuple(n), err), (err, n)
xy, got = nodes(t + "/s.off"), nodes("%s/s-%s.off" % (t, name))
axis = [1 / math.sqrt(14), 2 / math.sqrt(14), 3 / math.sqrt(14)]
def general(p):
    c, s = math.cos(0.7), math.sin(0.7)
    d = sum(a * v for a, v in zip(axis, p))
    cr = (axis[1] * p[2] - axis[2] * p[1], axis[2] * p[0] - axis[0] * p[2], axis[0] * p[1] - axis[1] * p[0])
    return [p[i] * c + cr[i] * s + axis[i] * d * (1 - c) + (3, -2, 5)[i] for i in range(3)]
want = {"xz": lambda p, i: (p[0], 0.0, p[1]), "eps": lambda p, i: (p[0], p[1], 1e-12 if i == 7 else p[2]),
        "gen": lambda p, i: general(p)}[name]
worst = max(max(abs(a - b) for a, b in zip(want(p, i), q)) for i, (p, q) in enumerate(zip(xy, got)))
assert worst <= 1e-9, worst
PY
}
check_plane xz
check_plane eps
# The finish pass searches along the plane's axes: a general plane matches with the cycles only.
check_plane gen --no-finish --no-polish
check_plane bent
echo "fe_files: ok"
