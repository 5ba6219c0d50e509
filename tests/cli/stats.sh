#!/usr/bin/env bash
# meshsmooth stats: JSON fields against values derived by hand for a tiny mesh, the human table,
# and exit code 2 (with the file named on stderr) for malformed files, missing files, bad options.
# Usage: stats.sh BIN_DIR SOURCE_DIR
set -u
cli="$1/meshsmooth"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failures=0
fail() { echo "FAIL: $*" >&2; failures=$((failures + 1)); }

# Two unit squares side by side and a right isosceles triangle (legs 1) on the right:
#   quads [0 1 4 3], [1 2 5 4]: quality 1 under every metric;
#   triangle [2 6 5]: radius ratio 2(sqrt2 - 1) = 0.828427, mean ratio sqrt3/2 = 0.866025.
cat > "$tmp/mesh.off" <<'MESH'
OFF
7 3 0
0 0 0
1 0 0
2 0 0
0 1 0
1 1 0
2 1 0
3 0 0
4 0 1 4 3
4 1 2 5 4
3 2 6 5
MESH

# expect_json FILE PYTHON-ASSERTIONS: runs the assertions with `j` the parsed JSON.
expect_json() {
  python3 -c '
import json, math, sys
j = json.load(open(sys.argv[1]))
close = lambda a, b: abs(a - b) < 1e-9
# The invariants docs/cli-stats.md promises, for every output:
h, q = j["histogram"], j["quality"]
assert sum(h["counts"]) + h["invalid"] == j["elements"]
assert h["invalid"] == q["invalid"]
assert sum(s["count"] for s in j["by_size"].values()) == j["elements"]
assert sum(s["invalid"] for s in j["by_size"].values()) == q["invalid"]
assert -1 <= q["min"] <= q["mean"] <= q["max"] <= 1
assert len(h["edges"]) == len(h["counts"]) + 1 and h["edges"] == sorted(h["edges"])
'"$2" "$1" || fail "JSON check failed: $2"
}

if "$cli" stats "$tmp/mesh.off" --json > "$tmp/auto.json" 2> "$tmp/err"; then
  expect_json "$tmp/auto.json" '
rr = 2 * (math.sqrt(2) - 1)
assert j["nodes"] == 7 and j["elements"] == 3, j
assert j["metric"] == "auto"
q = j["quality"]
assert close(q["mean"], (2 + rr) / 3) and close(q["min"], rr) and close(q["max"], 1), q
assert q["invalid"] == 0
assert set(j["by_size"]) == {"3", "4"}, j["by_size"]
t, s = j["by_size"]["3"], j["by_size"]["4"]
assert t["count"] == 1 and close(t["mean"], rr) and close(t["min"], rr) and t["invalid"] == 0
assert s["count"] == 2 and close(s["mean"], 1) and close(s["min"], 1) and close(s["max"], 1)
h = j["histogram"]
assert len(h["edges"]) == 21 and len(h["counts"]) == 20, h     # default 20 bins
assert close(h["edges"][0], 0) and close(h["edges"][20], 1) and close(h["edges"][1], 0.05)
assert h["counts"][16] == 1 and h["counts"][19] == 2 and sum(h["counts"]) == 3, h  # 0.828 in [0.80, 0.85)
assert h["invalid"] == 0
assert j["worst"] == [2, 0, 1], j["worst"]                     # lowest first, ties by id
'
else
  fail "stats --json exited $?: $(cat "$tmp/err")"
fi

"$cli" stats "$tmp/mesh.off" --json --metric mean-ratio --bins 4 --worst 1 > "$tmp/mr.json" ||
  fail "stats --metric mean-ratio --bins 4 exited $?"
expect_json "$tmp/mr.json" '
assert j["metric"] == "mean-ratio"
assert close(j["by_size"]["3"]["mean"], math.sqrt(3) / 2)
assert j["histogram"]["edges"] == [0, 0.25, 0.5, 0.75, 1]
assert j["histogram"]["counts"] == [0, 0, 0, 3]
assert j["worst"] == [2]
'

# One inverted element: a square fanned into four triangles about a node moved below the square,
# so that the bottom triangle (element 1) folds over: clockwise inside a part whose total area is
# counter-clockwise, so nothing is flipped. (A separate clockwise part would be oriented on its
# own and reversed.) One invalid element, outside the histogram.
cat > "$tmp/inverted.off" <<'MESH'
OFF
5 4 0
0 0 0
4 0 0
4 4 0
0 4 0
2 -1 0
3 1 2 4
3 0 1 4
3 2 3 4
3 3 0 4
MESH
"$cli" stats "$tmp/inverted.off" --json > "$tmp/inv.json" 2> "$tmp/err" || fail "inverted mesh exited $?"
expect_json "$tmp/inv.json" '
assert j["quality"]["invalid"] == 1 and j["histogram"]["invalid"] == 1
assert sum(j["histogram"]["counts"]) == 3
assert j["quality"]["min"] < 0 and j["worst"][0] == 1
'

# Human-readable table: sizes named, totals, histogram and worst list present.
"$cli" stats "$tmp/mesh.off" > "$tmp/table.txt" || fail "stats (table) exited $?"
for word in triangles quads all histogram "worst elements" "0.8284"; do
  grep -q "$word" "$tmp/table.txt" || fail "table lacks '$word'"
done

# expect_exit2 DESCRIPTION NEEDLE ARGS...: exit code 2 and NEEDLE on stderr.
expect_exit2() {
  local what="$1" needle="$2"
  shift 2
  "$cli" "$@" > "$tmp/out" 2> "$tmp/err"
  local rc=$?
  [ "$rc" -eq 2 ] || fail "$what: exit $rc, expected 2"
  grep -qF -- "$needle" "$tmp/err" || fail "$what: stderr lacks '$needle': $(cat "$tmp/err")"
}

printf 'OFF\n3 1 0\n0 0 0\n1 0 0\n' > "$tmp/truncated.off"
expect_exit2 "truncated file" "truncated.off" stats "$tmp/truncated.off"
printf 'OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n' > "$tmp/badindex.off"
expect_exit2 "index out of range" "badindex.off" stats "$tmp/badindex.off" --json
expect_exit2 "missing file" "no-such-mesh.off" stats "$tmp/no-such-mesh.off"
expect_exit2 "bad metric" "unknown metric 'fancy'" stats "$tmp/mesh.off" --metric fancy
expect_exit2 "zero bins" "--bins" stats "$tmp/mesh.off" --bins 0
expect_exit2 "non-numeric bins" "--bins" stats "$tmp/mesh.off" --bins many
expect_exit2 "unknown option" "--colour" stats "$tmp/mesh.off" --colour

# Output that cannot be written is an error, not a success: stdout on a full device (a redirect,
# so the device itself is never at risk), and a device, pipe or folder is not read as a mesh.
if [ -w /dev/full ]; then
  "$cli" stats "$tmp/mesh.off" --json > /dev/full 2> "$tmp/err"; rc=$?
  [ $rc -ne 0 ] && grep -q "standard output" "$tmp/err" || fail "stats > /dev/full: exit $rc"
fi
ln -s /dev/zero "$tmp/zero.obj"
timeout 20 "$cli" stats "$tmp/zero.obj" 2> "$tmp/err"; rc=$?
[ $rc -eq 2 ] && grep -q "zero.obj: is not a regular file" "$tmp/err" || fail "/dev/zero: exit $rc"
mkdir "$tmp/folder.obj"
"$cli" stats "$tmp/folder.obj" 2> "$tmp/err"; rc=$?
[ $rc -eq 2 ] && grep -q "folder.obj" "$tmp/err" || fail "folder: exit $rc"
"$cli" smooth "$tmp/mesh.off" -o "$tmp/o.off" --pin-file "$tmp/folder.obj" 2> "$tmp/err"; rc=$?
[ $rc -eq 2 ] && grep -q "not a pin file" "$tmp/err" || fail "folder as pin file: exit $rc"

if [ "$failures" -ne 0 ]; then
  echo "stats.sh: $failures failure(s)" >&2
  exit 1
fi
echo "stats.sh: all checks passed"
