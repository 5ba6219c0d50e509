#!/usr/bin/env bash
# Methods side by side (issue 18) under a virtual X server: the editor's comparison, run by a
# script synchronously and as the window runs it (background on), reports for each method the
# statistics that `meshsmooth smooth --method X` then `meshsmooth stats --json` give on the same
# mesh, number for number; "keep" takes that method's result, which exports the CLI's bytes.
#   bash compare_run.sh BIN_DIR SOURCE_DIR
set -euo pipefail
BIN=$(cd "$1" && pwd)
STUDIO=$BIN/meshsmooth-studio
CLI=$BIN/meshsmooth
if ! command -v xvfb-run >/dev/null; then
  echo "SKIP: xvfb-run is not installed (scripts/setup installs it); comparison test not run"
  exit 0
fi
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
cd "$T"
fail() { echo "FAIL: $*"; exit 1; }
"$CLI" generate plate --size 600 -o in.off 2> /dev/null
for m in sso getme smart-laplace laplace; do
  "$CLI" smooth in.off --method $m -o "cli-$m.off" 2> /dev/null
  "$CLI" stats --json "cli-$m.off" > "cli-$m.json"
done
run() {  # run SCRIPT OUT: the editor on in.off, its print lines in OUT
  xvfb-run -a -s "-screen 0 1024x768x24" "$STUDIO" --size 900x700 --script "$1" in.off \
    > "$2" 2> "$1.log" || { cat "$1.log"; fail "the editor run of $1 failed"; }
}
printf 'compare\nprint compare\nkeep getme\nexport kept-getme.off\nquit\n' > sync.txt
printf 'background on\ncompare\nprint compare\nkeep laplace\nexport kept-laplace.off\nquit\n' \
  > background.txt
run sync.txt sync.json
run background.txt background.json
python3 - <<'PY' || fail "the side-by-side numbers differ from the command line's"
import json
for run in ("sync", "background"):
    printed = json.loads(open(f"{run}.json").read().splitlines()[-1])
    assert printed["from_cycle"] == 0, printed["from_cycle"]
    methods = {m["method"]: m for m in printed["methods"]}
    assert sorted(methods) == sorted(["sso", "getme", "smart-laplace", "laplace"]), list(methods)
    for name, m in methods.items():
        cli = json.load(open(f"cli-{name}.json"))
        for key in ("mean", "min", "max", "invalid"):
            got, want = m["stats"]["quality"][key], cli["quality"][key]
            assert got == want, f"{run} {name} {key}: editor {got!r}, meshsmooth {want!r}"
        assert m["stats"]["histogram"] == cli["histogram"], f"{run} {name}: histogram differs"
    print(f"ok: {run}: " + ", ".join(f"{n} mean {m['stats']['quality']['mean']:.4f}"
                                      for n, m in methods.items()))
PY
# The methods really differ on this mesh (else the check above could not tell them apart).
[[ $(python3 -c 'import json; print(json.load(open("cli-sso.json"))["quality"]["mean"] != json.load(open("cli-laplace.json"))["quality"]["mean"])') == True ]] \
  || fail "sso and laplace gave the same mean: the test mesh cannot tell the methods apart"
for m in getme laplace; do
  "$CLI" stats --json "kept-$m.off" > "kept-$m.json"
  cmp -s <(python3 -c "import json; print(json.load(open('kept-$m.json'))['quality'])") \
    <(python3 -c "import json; print(json.load(open('cli-$m.json'))['quality'])") \
    || fail "keep $m did not take the $m result"
done
echo "ok: keep takes the method's result (getme, laplace: the CLI's statistics)"
echo "PASS"
