#!/usr/bin/env bash
# meshsmooth smooth's progress line: --progress draws every stage (reading, each cycle, finish
# pass, polish sweeps, writing) in order on stderr; without it a run whose stderr is not a
# terminal prints no progress at all (no carriage return), and --no-progress none on a terminal
# either. The line never changes the result. Args: BIN_DIR SOURCE_DIR.
set -euo pipefail
BIN=$1/meshsmooth
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

"$BIN" generate curved-quad --seed 2 -o "$T/in.obj" 2>/dev/null
"$BIN" smooth "$T/in.obj" -o "$T/forced.obj" --cycles 7 --progress 2>"$T/forced.err" \
  || fail "smooth --progress exited non-zero"
python3 - "$T/forced.err" "$T/in.obj" "$T/forced.obj" <<'PY' || fail "forced progress: $(tr '\r' '\n' <"$T/forced.err")"
import re, sys
err, src, dst = sys.argv[1:]
draws = [d.rstrip() for d in open(err).read().replace("\n", "\r").split("\r") if d.strip()]
summary = [d for d in draws if d.startswith("meshsmooth: smooth")]
assert len(summary) == 1, "one summary line"
lines = [d for d in draws if d.startswith("smooth: ")]
stages = [re.sub(r"^smooth: +\d+% \(\d/5\) +[\d.]+ s  ", "", d) for d in lines]
def first(prefix):
    hits = [i for i, s in enumerate(stages) if s.startswith(prefix)]
    assert hits, "no stage " + prefix
    return hits[0]
order = [first("reading " + src), first("smoothing"), first("finish pass: round 1"),
         first("polish: round 1"), first("writing " + dst)]
assert order == sorted(order), order
cycles = [int(m.group(1)) for s in stages for m in [re.match(r"smoothing: cycle (\d+) of 7,", s)] if m]
assert cycles == list(range(1, 8)), cycles
sweeps = [s for s in stages if re.match(r"polish: round \d+, sweep \d+$", s)]
assert sweeps, "no polish sweep drawn"
PY

# Not a terminal: the summary line alone.
"$BIN" smooth "$T/in.obj" -o "$T/quiet.obj" --cycles 7 2>"$T/quiet.err" || fail "smooth exited non-zero"
[ "$(wc -l <"$T/quiet.err")" -eq 1 ] || fail "non-terminal run printed more: $(cat "$T/quiet.err")"
if grep -q $'\r' "$T/quiet.err"; then fail "carriage return on a non-terminal stderr"; fi
cmp -s "$T/forced.obj" "$T/quiet.obj" || fail "the progress line changed the result"

# A terminal (script(1) gives the run one) with --no-progress: no progress line either.
if command -v script >/dev/null; then
  script -qec "'$BIN' smooth '$T/in.obj' -o '$T/tty.obj' --cycles 7 --no-progress" "$T/tty.log" \
    >/dev/null || fail "smooth on a terminal exited non-zero"
  if grep -q "smooth: .*%" "$T/tty.log"; then fail "--no-progress drew a line: $(cat "$T/tty.log")"; fi
  cmp -s "$T/forced.obj" "$T/tty.obj" || fail "the terminal run's result differs"
fi
echo "smooth progress: ok"
