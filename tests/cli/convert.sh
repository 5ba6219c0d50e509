#!/usr/bin/env bash
# meshsmooth convert: exit codes (0 ok, 2 bad input with the file named on stderr) and that
# OBJ -> VTK -> OBJ keeps the node count (unused node included) and the faces.
# Usage: convert.sh BIN_DIR SOURCE_DIR
set -u
bin="$1/meshsmooth"
src="$2"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

in="$src/tests/data/good/polygons.obj"
"$bin" convert "$in" "$tmp/a.vtk" 2>"$tmp/err" || fail "convert OBJ->VTK exited $?: $(cat "$tmp/err")"
"$bin" convert "$tmp/a.vtk" "$tmp/b.obj" 2>"$tmp/err" || fail "convert VTK->OBJ exited $?"
nodes_in=$(grep -c '^v ' "$in")
nodes_out=$(grep -c '^v ' "$tmp/b.obj")
[ "$nodes_in" -eq "$nodes_out" ] || fail "node count $nodes_in -> $nodes_out"
faces_in=$(grep '^f ' "$in")
faces_out=$(grep '^f ' "$tmp/b.obj")
[ "$faces_in" = "$faces_out" ] || fail "faces changed: $faces_out"

# Every other format, there and back.
for ext in off ply msh vtk; do
  "$bin" convert "$src/tests/data/good/sparse-v41.msh" "$tmp/c.$ext" 2>/dev/null ||
    fail "convert MSH->$ext exited $?"
  "$bin" convert "$tmp/c.$ext" "$tmp/c-$ext.obj" 2>/dev/null || fail "convert $ext->OBJ exited $?"
done

# Bad input: exit 2 and the file's name on stderr; an existing output stays untouched.
echo "keep me" >"$tmp/out.obj"
for bad in "$src"/tests/data/bad/*; do
  "$bin" convert "$bad" "$tmp/out.obj" 2>"$tmp/err"
  rc=$?
  [ $rc -eq 2 ] || fail "$bad: exit $rc, expected 2"
  grep -qF "$(basename "$bad")" "$tmp/err" || fail "$bad: stderr does not name the file: $(cat "$tmp/err")"
  [ "$(cat "$tmp/out.obj")" = "keep me" ] || fail "$bad: output was overwritten"
done
"$bin" convert "$tmp/missing.obj" "$tmp/x.obj" 2>"$tmp/err"
[ $? -eq 2 ] || fail "missing input: expected exit 2"
grep -qF "missing.obj" "$tmp/err" || fail "missing input not named"
"$bin" convert "$in" "$tmp/x.xyz" 2>"$tmp/err"
[ $? -eq 2 ] || fail "unknown output extension: expected exit 2"
grep -qF "x.xyz" "$tmp/err" || fail "unknown output not named"
"$bin" convert "$in" 2>/dev/null
[ $? -eq 2 ] || fail "missing argument: expected exit 2"
# --binary writes binary PLY, --msh-version 22 writes MSH 2.2; both read back with the same counts.
"$bin" convert "$in" "$tmp/b.ply" --binary || fail "convert --binary failed"
grep -aq "format binary_little_endian" "$tmp/b.ply" || fail "--binary did not write binary PLY"
msh_in="$src/tests/data/good/plate-gmsh41.msh"
"$bin" convert "$msh_in" "$tmp/v22.msh" --msh-version 22 2>/dev/null || fail "convert --msh-version 22 failed"
grep -q "^2.2 0 8" "$tmp/v22.msh" || fail "--msh-version 22 did not write MSH 2.2"
count_nodes() { "$bin" stats "$1" --json 2>/dev/null | python3 -c 'import json,sys; print(json.load(sys.stdin)["nodes"])'; }
[ "$(count_nodes "$tmp/b.ply")" = "$(count_nodes "$in")" ] || fail "binary PLY lost nodes"
[ "$(count_nodes "$tmp/v22.msh")" = "$(count_nodes "$msh_in")" ] || fail "MSH 2.2 lost nodes"
# STL: binary by default (84 + 50 bytes per facet, a header not starting with "solid"), ASCII
# with --ascii; both weld back to the plate's nodes. A polygon mesh cannot go to STL (exit 2).
"$bin" generate plate --size 200 -o "$tmp/tri.obj" 2>/dev/null || fail "generate plate failed"
"$bin" convert "$tmp/tri.obj" "$tmp/p.stl" 2>/dev/null || fail "convert to STL failed"
elements=$("$bin" stats "$tmp/tri.obj" --json 2>/dev/null |
  python3 -c 'import json,sys; print(json.load(sys.stdin)["elements"])')
[ "$(stat -c %s "$tmp/p.stl")" -eq $((84 + 50 * elements)) ] || fail "binary STL has the wrong size"
head -c 5 "$tmp/p.stl" | grep -q solid && fail "binary STL header starts with solid"
"$bin" convert "$tmp/tri.obj" "$tmp/pa.stl" --ascii 2>/dev/null || fail "convert --ascii failed"
head -1 "$tmp/pa.stl" | grep -q "^solid" || fail "--ascii did not write ASCII STL"
[ "$(count_nodes "$tmp/p.stl")" = "$(count_nodes "$tmp/tri.obj")" ] || fail "binary STL lost nodes"
[ "$(count_nodes "$tmp/pa.stl")" = "$(count_nodes "$tmp/tri.obj")" ] || fail "ASCII STL lost nodes"
"$bin" convert "$in" "$tmp/poly.stl" 2>"$tmp/err"
[ $? -eq 2 ] || fail "polygons to STL: expected exit 2"
# --big-endian writes big-endian PLY, and a big-endian input stays big-endian.
"$bin" convert "$in" "$tmp/be.ply" --big-endian 2>/dev/null || fail "convert --big-endian failed"
grep -aq "format binary_big_endian" "$tmp/be.ply" || fail "--big-endian did not write it"
"$bin" convert "$tmp/be.ply" "$tmp/be2.ply" 2>/dev/null || fail "convert big-endian PLY failed"
grep -aq "format binary_big_endian" "$tmp/be2.ply" || fail "big-endian input came back otherwise"
[ "$(count_nodes "$tmp/be2.ply")" = "$(count_nodes "$in")" ] || fail "big-endian PLY lost nodes"
"$bin" convert "$in" "$tmp/v.msh" --msh-version 30 2>/dev/null
[ $? -eq 2 ] || fail "bad --msh-version: expected exit 2"
# A write interrupted by SIGTERM leaves no temporary file behind and the target untouched: the
# signal comes once the temporary file exists (a 3M-quad OBJ takes over a second to write).
mkdir "$tmp/sig"
echo "old" > "$tmp/sig/big.obj"
"$bin" generate quad-grid --size 3000000 -o "$tmp/sig/big.obj" 2>/dev/null &
pid=$!
for _ in $(seq 1 2000); do
  compgen -G "$tmp/sig/.meshsmooth-*" >/dev/null && break
  sleep 0.01
done
if compgen -G "$tmp/sig/.meshsmooth-*" >/dev/null; then
  kill -TERM $pid
  wait $pid
  rc=$?
  [ $rc -eq 143 ] || fail "interrupted write: exit $rc, expected 143 (SIGTERM)"
  [ "$(ls -A "$tmp/sig")" = "big.obj" ] || fail "interrupted write left: $(ls -A "$tmp/sig")"
  [ "$(cat "$tmp/sig/big.obj")" = "old" ] || fail "interrupted write touched the target"
else
  wait $pid
  echo "convert: the write ended before its temporary file was seen; interrupt not tried"
fi
echo "convert: ok"
