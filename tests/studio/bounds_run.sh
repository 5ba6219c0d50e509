#!/usr/bin/env bash
# The script words' bounds and waits (issue 15): a count past its bound is refused as the line
# is read, naming the line, the word and the bound, before any window opens; wait-answer with no
# question open fails at once instead of holding the window for ever.
#   bash bounds_run.sh BIN_DIR SOURCE_DIR
set -euo pipefail
BIN=$(cd "$1" && pwd)
STUDIO=$BIN/meshsmooth-studio
CLI=$BIN/meshsmooth
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
cd "$T"
fail() { echo "FAIL: $*"; exit 1; }
"$CLI" generate quad-grid --size 16 -o in.off 2> /dev/null
expect_error() {  # expect_error SCRIPT_LINE MESSAGE: exit 2 naming line 2, within 20 s
  printf 'fit\n%s\nquit\n' "$1" > s.txt
  set +e
  timeout 20 "${run[@]}" "$STUDIO" --script s.txt in.off > out.txt 2> err.txt
  local code=$?
  set -e
  [[ $code == 2 ]] || { cat err.txt; fail "'$1': exit $code, expected 2 (124: it hung)"; }
  grep -qF "s.txt:2: $2" err.txt || { cat err.txt; fail "'$1': expected 's.txt:2: $2'"; }
  echo "ok: '$1' -> $(head -1 err.txt)"
}
run=(env -u DISPLAY)  # read before any window opens: no display needed
expect_error "frames 2147483648" "frames: 2147483648 is out of range [1, 100000]"
expect_error "frames 0" "frames: 0 is out of range [1, 100000]"
expect_error "step 100001" "step: 100001 is out of range [1, 100000]"
expect_error "progressive 99999999999999999999" "progressive: 99999999999999999999 is out of range"
expect_error "pin 2147483648" "pin: 2147483648 is out of range [-1, 2147483647]"
expect_error "range 0 inf" "range: inf is not a finite number"
if ! command -v xvfb-run >/dev/null; then
  echo "SKIP: xvfb-run is not installed; the wait-answer check needs a window"
  exit 0
fi
run=(xvfb-run -a -s "-screen 0 800x600x24")
expect_error "wait-answer" "wait-answer: no question is open"
echo "PASS"
