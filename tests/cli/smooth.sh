#!/usr/bin/env bash
# meshsmooth smooth: exit codes, output and report written, pin file errors name file and line,
# option values out of bounds name the flag and the bounds,
# pinned nodes unchanged, thread counts give identical bytes. Args: BIN_DIR SOURCE_DIR.
set -euo pipefail
BIN=$1/meshsmooth
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

"$BIN" generate mixed --size 200 --target-mean 0.5 --seed 3 -o "$T/in.off" 2>/dev/null
printf '# pins\n5\n\n7  # another\n' > "$T/pins.txt"
"$BIN" smooth "$T/in.off" -o "$T/out.off" --pin-file "$T/pins.txt" --report "$T/r.json" 2>"$T/err" \
  || fail "smooth exited non-zero"
grep -q "meshsmooth: smooth (sso, default): mean" "$T/err" || fail "no summary line: $(cat "$T/err")"
python3 - "$T" <<'PY' || fail "report check"
import json, sys
t = sys.argv[1]
j = json.load(open(t + "/r.json"))
for k in ("options", "before", "after", "cycles", "finish", "worst", "run"):
    assert k in j, k
assert j["after"]["quality"]["invalid"] == 0
assert j["after"]["quality"]["mean"] > j["before"]["quality"]["mean"]
assert len(j["cycles"]) == j["run"]["cycles_run"] >= 1
def nodes(p):
    lines = [l for l in open(p) if l.strip() and not l.startswith("#")]
    n = int(lines[1].split()[0])
    return lines[2:2 + n]
a, b = nodes(t + "/in.off"), nodes(t + "/out.off")
assert a[5].split() == b[5].split() and a[7].split() == b[7].split(), "pinned nodes moved"
PY

printf '3\nabc\n' > "$T/bad.txt"
set +e
"$BIN" smooth "$T/in.off" -o "$T/x.off" --pin-file "$T/bad.txt" 2>"$T/err"; rc=$?
set -e
[ $rc -eq 2 ] || fail "bad pin file: exit $rc"
grep -q "bad.txt:2:" "$T/err" || fail "bad pin file message: $(cat "$T/err")"
# A huge junk line: the message is one short line, the junk cut and its bytes escaped.
{ printf '\001\377'; head -c 100000 /dev/zero | tr '\0' 'x'; printf '\n'; } > "$T/junk.txt"
set +e
"$BIN" smooth "$T/in.off" -o "$T/x.off" --pin-file "$T/junk.txt" 2>"$T/err"; rc=$?
set -e
[ $rc -eq 2 ] && [ "$(wc -l < "$T/err")" -eq 1 ] && [ "$(wc -c < "$T/err")" -lt 300 ] \
  && grep -q 'junk.txt:1:.*\\x01\\xffxxx.*(100002 characters)' "$T/err" \
  || fail "junk pin line: exit $rc: $(head -c 300 "$T/err")"
printf '999999\n' > "$T/range.txt"
set +e
"$BIN" smooth "$T/in.off" -o "$T/x.off" --pin-file "$T/range.txt" 2>"$T/err"; rc=$?
set -e
[ $rc -eq 2 ] && grep -q "range.txt:1:.*out of range" "$T/err" || fail "out-of-range pin: $rc $(cat "$T/err")"
set +e
"$BIN" smooth "$T/in.off" -o "$T/x.off" --method nope 2>/dev/null; rc=$?
set -e
[ $rc -eq 2 ] || fail "bad method: exit $rc"
# A value outside an option's bounds: exit 2, one line naming the flag and the bounds.
for bad in "--cycles -3" "--stretch nan" "--max-deviation 11" "--relax-rho 0.03,2" \
  "--threads 100000" "--threads 2147483647" "--threads -1"; do
  set +e
  "$BIN" smooth "$T/in.off" -o "$T/x.off" $bad 2>"$T/err"; rc=$?
  set -e
  flag=${bad%% *}
  [ $rc -eq 2 ] && [ "$(wc -l < "$T/err")" -eq 1 ] && grep -q "^meshsmooth: $flag: .*[[(].*, .*]" "$T/err" \
    || fail "$bad: exit $rc: $(cat "$T/err")"
done

"$BIN" smooth "$T/in.off" -o "$T/t1.off" --threads 1 2>/dev/null
"$BIN" smooth "$T/in.off" -o "$T/t2.off" --threads 2 2>/dev/null
cmp -s "$T/t1.off" "$T/t2.off" || fail "threads 1 and 2 differ"
for m in laplace smart-laplace getme; do
  "$BIN" smooth "$T/in.off" -o "$T/m.off" --method $m 2>/dev/null || fail "method $m"
done
"$BIN" smooth "$T/in.off" -o "$T/p.off" --variant paper --boundary slide 2>/dev/null || fail "paper/slide"
# --device cuda goes through the Smoother: the cycles on the GPU, or without one a single line
# and exit 2; --device auto then runs on the CPU and gives the CPU's bytes.
set +e
"$BIN" smooth "$T/in.off" -o "$T/g.off" --device cuda 2>"$T/err"; rc=$?
set -e
if [ $rc -eq 0 ]; then
  [ -s "$T/g.off" ] || fail "cuda: no output"
else
  [ $rc -eq 2 ] && [ "$(wc -l < "$T/err")" -eq 1 ] && grep -q "^meshsmooth: no CUDA device: " "$T/err" \
    || fail "cuda without a GPU: exit $rc: $(cat "$T/err")"
  "$BIN" smooth "$T/in.off" -o "$T/a.off" --device auto --report "$T/a.json" 2>/dev/null \
    || fail "auto without a GPU"
  cmp -s "$T/t1.off" "$T/a.off" || fail "auto without a GPU differs from the CPU"
  python3 -c 'import json, sys; d = json.load(open(sys.argv[1]))["device"]
assert d["kind"] == "auto" and d["cycles_on_device"] == 0 and d["cpu_reason"].startswith("no CUDA device: "), d' \
    "$T/a.json" || fail "auto report"
fi
echo "smooth.sh: ok"
