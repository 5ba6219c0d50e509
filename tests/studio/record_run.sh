#!/usr/bin/env bash
# meshsmooth-studio --record under a virtual X server: real key presses (xdotool, through X,
# GLFW and Dear ImGui) and script lines make a session; the recorded file, run with --script
# in another folder, exports the same bytes (mesh and pins).
#   bash record_run.sh BIN_DIR SOURCE_DIR
set -euo pipefail
BIN=$(cd "$1" && pwd)
STUDIO=$BIN/meshsmooth-studio
CLI=$BIN/meshsmooth
for tool in xvfb-run xdotool; do
  if ! command -v $tool >/dev/null; then
    echo "SKIP: $tool is not installed (scripts/setup installs it); studio record test not run"
    exit 0
  fi
done
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
cd "$T"
fail() { echo "FAIL: $*"; exit 1; }
"$CLI" generate plate -o plate.off 2> /dev/null

# The session: a script opens and waits; meanwhile keys smooth (S, Shift+S), unpin all (U),
# undo (Ctrl+Z) and play then pause (Space); then the script exports.
cat > live.txt <<'S'
open plate.off
screenshot ready.png
wait-file keys.done
export live.off
quit
S
cat > drive.sh <<'EOF'
"$1" --size 1000x700 --script live.txt --record session.txt > studio.log 2>&1 &
pid=$!
for _ in $(seq 600); do [[ -e ready.png ]] && break; sleep 0.05; done
win=$(xdotool search --name "meshsmooth studio" | head -1)
xdotool windowfocus "$win" 2> /dev/null || true
xdotool mousemove 700 400
# Held for 0.15 s, as a hand would: Dear ImGui 1.86 samples key state once a frame.
press() { xdotool keydown $1; sleep 0.15; xdotool keyup $1; sleep 0.2; }
press s; press s; press shift+s; press u; press s; press ctrl+z; press space; sleep 0.3
press space
touch keys.done
wait $pid
echo "exit $?" >> studio.log
EOF
timeout 120 xvfb-run -a -s "-screen 0 1600x1000x24" bash drive.sh "$STUDIO" || {
  cat studio.log; fail "the recorded session failed"; }
grep -q "exit 0" studio.log || { cat studio.log; fail "the recorded session did not exit 0"; }
cat session.txt
# The keys are in the record: cycles, the unpin, the undo (or the test pressed nothing).
grep -q "^unpin-all$" session.txt || fail "U is not in the record"
grep -q "^undo$" session.txt || fail "Ctrl+Z is not in the record"
[[ $(grep -c "^step " session.txt) -ge 2 ]] || fail "the cycles are not in the record"
grep -q "^export live.off$" session.txt || fail "the script's export is not in the record"

mkdir replay
cp plate.off replay/
(cd replay && xvfb-run -a -s "-screen 0 1600x1000x24" "$STUDIO" --size 1000x700 \
  --script ../session.txt > /dev/null 2> replay.log) || { cat replay/replay.log; fail "replay failed"; }
! cmp -s plate.off live.off || fail "the session did not move any node"
cmp live.off replay/live.off || fail "the replay exported other mesh bytes"
cmp live.pins replay/live.pins || fail "the replay exported other pins"
"$CLI" stats --json live.off > /dev/null 2>&1 || fail "the export does not read back"
echo "ok record: $(grep -c . session.txt) lines replay to identical live.off and live.pins"

# A record path that cannot be written fails at once, naming it.
if "$STUDIO" --record /nonexistent/dir/s.txt 2> err.txt; then fail "--record to a missing folder"; fi
grep -q "nonexistent" err.txt || { cat err.txt; fail "--record error does not name the path"; }
echo "ok record: unwritable path refused"
