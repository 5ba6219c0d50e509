#!/usr/bin/env bash
# Issue 15's adversarial corpus (scripts/adversarial): malformed and mutated files, hard valid
# meshes at extreme scales, command-line misuse and faults while writing. Fails when any case
# crashed, hung, blew up memory, lost data or was silently wrong. Usage: adversarial.sh BIN SRC
set -euo pipefail
BIN=${1:?usage: adversarial.sh BIN_DIR SOURCE_DIR}
SRC=${2:?usage: adversarial.sh BIN_DIR SOURCE_DIR}
python3 "$SRC/scripts/adversarial" "$BIN" >/dev/null
