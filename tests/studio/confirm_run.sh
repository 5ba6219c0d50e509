#!/usr/bin/env bash
# The editor's confirmations and file drops in a real window under a virtual X server: overwriting
# an existing file on export asks first; quitting and opening with unsaved work ask first; a file
# dropped onto the window opens it, a bad one keeps the previous mesh with the error shown.
# The dialogs are answered with real key presses (xdotool, through X, GLFW and Dear ImGui); the
# script's `interactive on` sends its later commands through the same request path the panels,
# keys and drops use. A drop is `drop PATH`, which calls the window's GLFW drop callback: this
# tests everything after the X server hands over the paths, not the drag itself.
#   bash confirm_run.sh BIN_DIR SOURCE_DIR
set -euo pipefail
BIN=$(cd "$1" && pwd)
SRC=$(cd "$2" && pwd)
STUDIO=$BIN/meshsmooth-studio
CLI=$BIN/meshsmooth
for tool in xvfb-run xdotool; do
  if ! command -v $tool >/dev/null; then
    echo "SKIP: $tool is not installed (scripts/setup installs it); confirmation test not run"
    exit 0
  fi
done
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
cd "$T"
"$CLI" generate quad-grid --size 36 -o first.off >/dev/null 2>&1
"$CLI" generate quad-grid --size 100 -o other.off >/dev/null 2>&1
printf 'OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 9\n' > bad.off  # node 9 does not exist
nodes() { "$CLI" stats --json "$1" | python3 -c 'import json,sys; print(json.load(sys.stdin)["nodes"])'; }
N_FIRST=$(nodes first.off)
N_OTHER=$(nodes other.off)
[[ $N_FIRST != "$N_OTHER" ]] || { echo "FAIL: test meshes must differ in size"; exit 1; }
keep() { if [[ -n ${MESHSMOOTH_STUDIO_KEEP:-} ]]; then mkdir -p "$MESHSMOOTH_STUDIO_KEEP"; cp ./*.png "$MESHSMOOTH_STUDIO_KEEP"/ 2>/dev/null || true; fi; }
fail() { echo "FAIL: $*"; keep; exit 1; }

# Runs the editor on SCRIPT in the background of a virtual X server and, for each "FILE KEYS"
# pair of the steps file, waits for FILE to appear, then sends KEYS to the window.
cat > drive.sh <<'SH'
set -euo pipefail
studio=$1 script=$2 steps=$3
"$studio" --size 800x600 --script "$script" first.off > studio.log 2>&1 &
pid=$!
while read -r file keys; do
  for _ in $(seq 600); do [[ -e $file ]] && break; kill -0 $pid 2>/dev/null || break; sleep 0.05; done
  [[ -e $file ]] || { echo "drive: $file never appeared"; kill $pid 2>/dev/null; exit 3; }
  sleep 0.3
  xdotool mousemove 400 300
  win=$(xdotool search --name "meshsmooth studio" | head -1)
  xdotool windowfocus "$win" 2>/dev/null || true
  # Held for 0.15 s, as a hand would: Dear ImGui 1.86 samples key state once a frame, so a
  # press and release within one frame (xdotool key) would go unseen.
  xdotool keydown $keys
  sleep 0.15
  xdotool keyup $keys
  touch "$file.sent"  # a script that must wait for a question these keys open: wait-file FILE.sent
done < "$steps"
set +e
for _ in $(seq 600); do kill -0 $pid 2>/dev/null || break; sleep 0.05; done
if kill -0 $pid 2>/dev/null; then echo "drive: editor still running"; kill $pid; exit 4; fi
wait $pid
echo "exit $?" >> studio.log
SH
drive() {  # drive SCRIPT STEPS
  # Files an earlier run left must not trigger keys.
  rm -f studio.log $(cut -d' ' -f1 "$2") $(cut -d' ' -f1 "$2" | sed 's/$/.sent/')
  timeout 120 xvfb-run -a -s "-screen 0 1024x768x24" bash drive.sh "$STUDIO" "$@" || {
    cat studio.log 2>/dev/null; fail "the editor run for $1 failed"; }
}

# The pixel checks: the modal dialogs dim what is behind them with Dear ImGui's dark style's
# ModalWindowDimBg, (0.8, 0.8, 0.8) at alpha 0.35, so the viewport's background (0.16, 0.17,
# 0.19) * 255 = (41, 43, 48) becomes 0.65 * bg + 0.35 * 204 = (98, 99, 103) once the dimming has
# faded in (ImGui fades it over about 0.17 s, so a screenshot a few frames after the question
# may catch it part way: "dimmed" accepts anything lighter than the background up to that).
cat > pixels.py <<'PY'
import sys
sys.path.insert(0, sys.argv[1])
from pngread import read_png
def px(path, x, y):
    w, h, rows = read_png(path)
    return tuple(rows[y][3 * x:3 * x + 3])
def near(a, b, tol=3):
    return all(abs(p - q) <= tol for p, q in zip(a, b))
kind, path = sys.argv[2], sys.argv[3]
bg, dimmed = (41, 43, 48), (98, 99, 103)
corner = px(path, 5, 595)  # bottom-left corner of the 800x600 window: background (panels off)
if kind == "dimmed":
    assert all(b + 4 <= c <= d + 3 for b, c, d in zip(bg, corner, dimmed)), \
        f"{path}: corner {corner}, expected between {bg} and {dimmed} (dimmed)"
elif kind == "clear":
    assert near(corner, bg), f"{path}: corner {corner}, expected background {bg}"
elif kind == "banner":
    # The error banner: (0.45, 0.08, 0.08) at alpha 0.9 over the view, top left of the viewport.
    w, h, rows = read_png(path)
    red = sum(1 for y in range(0, 80) for x in range(0, w)
              if rows[y][3 * x] > 90 and rows[y][3 * x + 1] < 45 and rows[y][3 * x + 2] < 45)
    assert red > 2000, f"{path}: {red} banner-red pixels, expected the error banner"
elif kind == "same":
    a, b = read_png(path), read_png(sys.argv[4])
    assert a == b, f"{path} and {sys.argv[4]} differ"
elif kind == "differ":
    a, b = read_png(path), read_png(sys.argv[4])
    assert a != b, f"{path} and {sys.argv[4]} are the same"
PY
check() { python3 pixels.py "$SRC/tests/studio" "$@" || fail "pixels: $*"; }

# --- 1. overwrite on export asks first -----------------------------------------------------------
cat > overwrite.txt <<'S'
panels off
step 1
export existing.off
step 1
interactive on
export existing.off
frames 20
screenshot overwrite-asked.png
wait-answer
screenshot overwrite-cancelled.png
frames 2
export existing.off
frames 20
screenshot overwrite-asked-again.png
wait-answer
quit
S
printf 'overwrite-asked.png Escape\noverwrite-asked-again.png o\n' > steps1
# What the file must hold after each answer, from runs without the dialogs.
printf 'step 1\nexport one-cycle.off\nstep 1\nexport two-cycles.off\nquit\n' > ref.txt
xvfb-run -a -s "-screen 0 1024x768x24" "$STUDIO" --size 800x600 --script ref.txt first.off \
  >/dev/null 2>&1 || fail "reference run failed"
drive overwrite.txt steps1
grep -q "exit 0" studio.log || { cat studio.log; fail "overwrite run did not exit 0"; }
check dimmed overwrite-asked.png
check clear overwrite-cancelled.png
check dimmed overwrite-asked-again.png
cmp -s existing.off two-cycles.off || fail "Overwrite (O) did not write the two-cycle mesh"
echo "ok: export over an existing file asks; Esc keeps it, O overwrites it"

# The cancelled case on its own: after Esc the file must still be the first export. The same run
# up to the answer, then quit without exporting (the quit dialog is answered with D).
cat > overwrite-cancel.txt <<'S'
panels off
step 1
export kept.off
step 1
interactive on
export kept.off
frames 20
screenshot asked.png
wait-answer
frames 2
screenshot answered.png
quit
frames 20
screenshot quit-asked.png
wait-answer
S
printf 'asked.png Escape\nquit-asked.png d\n' > steps1b
drive overwrite-cancel.txt steps1b
grep -q "exit 0" studio.log || { cat studio.log; fail "cancel run did not exit 0"; }
cmp -s kept.off one-cycle.off || fail "Esc on the overwrite question still overwrote the file"
check dimmed quit-asked.png
echo "ok: Esc on the overwrite question leaves the file as it was"

# --- 2. quit and open with unsaved work ask first ------------------------------------------------
cat > unsaved.txt <<'S'
panels off
step 1
interactive on
quit
frames 20
screenshot quit-asked.png
wait-answer
frames 2
screenshot quit-cancelled.png
open other.off
frames 20
screenshot open-asked.png
wait-answer
frames 2
screenshot open-cancelled.png
open other.off
frames 20
screenshot open-asked-again.png
wait-answer
frames 2
export opened.off
step 1
frames 2
screenshot ready.png
wait-file ready.png.sent
wait-answer
S
# Esc on quit (the editor keeps running), Esc on open (the mesh stays), D on open (it opens),
# then a real Ctrl+Q with unsaved work, answered with D (the editor exits 0).
printf 'quit-asked.png Escape\nopen-asked.png Escape\nopen-asked-again.png d\nready.png ctrl+q\nready.png d\n' > steps2
drive unsaved.txt steps2
grep -q "exit 0" studio.log || { cat studio.log; fail "unsaved run did not exit 0"; }
check dimmed quit-asked.png
check clear quit-cancelled.png
check dimmed open-asked.png
check same quit-cancelled.png open-cancelled.png  # Esc on open: the same mesh, same state
check differ open-cancelled.png open-asked-again.png
[[ $(nodes opened.off) == "$N_OTHER" ]] || fail "D on the open question did not open other.off"
echo "ok: quit and open with unsaved work ask; Esc keeps the work, D goes on; Ctrl+Q asks too"

# --- 3. drag and drop ----------------------------------------------------------------------------
cat > drop.txt <<'S'
panels off
frames 2
screenshot first.png
drop other.off
frames 20
screenshot dropped.png
export dropped.off
drop bad.off
frames 20
screenshot bad-dropped.png
export after-bad.off
step 1
drop first.off
frames 20
screenshot drop-asked.png
wait-answer
frames 2
export back.off
quit
S
printf 'drop-asked.png d\n' > steps3
drive drop.txt steps3
grep -q "exit 0" studio.log || { cat studio.log; fail "drop run did not exit 0"; }
[[ $(nodes dropped.off) == "$N_OTHER" ]] || fail "dropping other.off did not open it"
check differ first.png dropped.png
check banner bad-dropped.png
[[ $(nodes after-bad.off) == "$N_OTHER" ]] || fail "a bad drop replaced the mesh"
check dimmed drop-asked.png
[[ $(nodes back.off) == "$N_FIRST" ]] || fail "a drop with unsaved work, answered D, did not open"
echo "ok: a dropped file opens; a bad one keeps the mesh and shows the error; unsaved work asks"
keep
echo "PASS"
