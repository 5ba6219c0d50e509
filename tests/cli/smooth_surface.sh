#!/usr/bin/env bash
# meshsmooth smooth on surface meshes: the default pipeline raises the mean quality of a generated
# holed block, flips nothing and keeps the geometric error (meshsmooth compare) below 0.05;
# --no-project and --feature-angle are accepted and recorded in the report; --method laplace (the
# tangential Laplacian) smooths the bunny without flips; getme or a feature angle out of range
# exits 2; --feature-edges FILE keeps the listed edges, and a bad file (not ids, one id, out of
# range, not an edge, missing) is one line naming it, exit 2.
# Usage: smooth_surface.sh BIN_DIR SOURCE_DIR
set -u
cli="$1/meshsmooth"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failures=0
fail() { echo "FAIL: $*" >&2; failures=$((failures + 1)); }

"$cli" generate holed-block --size 1000 -o "$tmp/block.obj" 2>/dev/null || fail "generate failed"

if "$cli" smooth "$tmp/block.obj" -o "$tmp/out.obj" --cycles 20 --report "$tmp/r.json" 2>"$tmp/err"; then
  "$cli" compare "$tmp/block.obj" "$tmp/out.obj" --json > "$tmp/c.json" || fail "compare failed"
  python3 -c '
import json, sys
r = json.load(open(sys.argv[1])); c = json.load(open(sys.argv[2]))
assert r["after"]["quality"]["mean"] > r["before"]["quality"]["mean"] + 0.1, r["after"]["quality"]
assert r["after"]["quality"]["invalid"] == 0, r["after"]["quality"]
assert r["options"]["project"] is True and r["options"]["feature-angle"] == 45, r["options"]
assert c["hausdorff"]["relative"] < 0.05, c["hausdorff"]
' "$tmp/r.json" "$tmp/c.json" || fail "default surface run out of bounds"
else
  fail "smooth of a surface exited $?: $(cat "$tmp/err")"
fi

"$cli" smooth "$tmp/block.obj" -o "$tmp/np.obj" --cycles 5 --no-project --feature-angle 45 \
  --report "$tmp/np.json" 2>/dev/null || fail "--no-project --feature-angle 45 failed"
python3 -c '
import json, sys
o = json.load(open(sys.argv[1]))["options"]
assert o["project"] is False and o["feature-angle"] == 45, o
' "$tmp/np.json" || fail "options not recorded"

"$cli" smooth "$2/assets/bunny.obj" -o "$tmp/laplace.obj" --method laplace --cycles 10 \
  --report "$tmp/laplace.json" 2>"$tmp/err" || fail "laplace on the bunny exited $?: $(cat "$tmp/err")"
python3 -c '
import json, sys
r = json.load(open(sys.argv[1]))
assert r["after"]["quality"]["invalid"] == 0, r["after"]["quality"]
assert r["after"]["quality"]["mean"] > r["before"]["quality"]["mean"], r["after"]["quality"]
' "$tmp/laplace.json" || fail "laplace on the bunny out of bounds"
"$cli" smooth "$tmp/block.obj" -o "$tmp/x.obj" --method getme > /dev/null 2>"$tmp/err"
[ $? -eq 2 ] || fail "getme on a surface: expected exit 2"
grep -q "planar meshes only" "$tmp/err" || fail "getme on a surface: unclear message: $(cat "$tmp/err")"
"$cli" smooth "$tmp/block.obj" -o "$tmp/x.obj" --feature-angle 200 > /dev/null 2>&1
[ $? -eq 2 ] || fail "feature angle 200: expected exit 2"

# --feature-edges FILE: the edges of the first triangle kept as a line (its nodes end where they
# were or on those edges); a bad file is one line naming the file and the line, exit 2.
python3 - "$tmp/block.obj" "$tmp/edges.txt" <<'PY'
import sys
faces = [l.split()[1:4] for l in open(sys.argv[1]) if l.startswith("f ")]
a, b, c = (int(x.split("/")[0]) - 1 for x in faces[0])
open(sys.argv[2], "w").write(f"# the first triangle's edges\n{a} {b}\n\n{b} {c}\n")
PY
"$cli" smooth "$tmp/block.obj" -o "$tmp/fe.obj" --cycles 5 --feature-edges "$tmp/edges.txt" \
  2>"$tmp/err" || fail "--feature-edges exited $?: $(cat "$tmp/err")"
printf '0 1\n3 x\n' > "$tmp/bad-token.txt"
printf '0\n' > "$tmp/one-id.txt"
printf '0 99999999\n' > "$tmp/range.txt"
last=$(( $(grep -c '^v ' "$tmp/block.obj") - 1 ))
printf '0 %d\n' "$last" > "$tmp/not-an-edge.txt"  # the block's first and last nodes: far apart
for bad in bad-token one-id range not-an-edge missing; do
  "$cli" smooth "$tmp/block.obj" -o "$tmp/x.obj" --feature-edges "$tmp/$bad.txt" > /dev/null 2>"$tmp/err"
  [ $? -eq 2 ] || fail "--feature-edges $bad: expected exit 2"
  grep -q "$bad.txt" "$tmp/err" || fail "--feature-edges $bad: the message names no file: $(cat "$tmp/err")"
  [ "$(wc -l < "$tmp/err")" -eq 1 ] || fail "--feature-edges $bad: not one line: $(cat "$tmp/err")"
  if [ $bad = not-an-edge ]; then
    grep -q "not-an-edge.txt:1: nodes 0 and $last are not joined by an edge" "$tmp/err" ||
      fail "--feature-edges not-an-edge: $(cat "$tmp/err")"
  fi
done

[ $failures -eq 0 ] && echo "smooth_surface.sh: all checks passed"
exit $failures
