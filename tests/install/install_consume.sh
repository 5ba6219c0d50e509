#!/usr/bin/env bash
# The library as a user gets it: `cmake --install` into a temporary prefix, then examples/ built
# as a project of its own with find_package(meshsmooth), and again with pkg-config, each example
# run on a mesh; then the installed Python module imported from the prefix alone and the
# README's Python snippet (examples/smooth.py) run. The results are checked with the CLI: the
# example's output has the input's nodes and elements and a higher minimum quality. Also: the
# installed headers hold no internal ones, and the package hands a consumer no -lcudart, no
# -ffp-contract=off, no -Werror.
# Usage: install_consume.sh BUILD_DIR SOURCE_DIR PYTHON (PYTHON empty: no Python module built)
set -u
build=$1 src=$2 python=${3:-}
cli="$build/bin/meshsmooth"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failures=0
fail() { echo "FAIL: $*" >&2; failures=$((failures + 1)); }
prefix="$tmp/prefix"
mesh="$src/assets/small/plate.obj"

cmake --install "$build" --prefix "$prefix" > "$tmp/install.log" || { cat "$tmp/install.log"; exit 1; }

# Headers: the public ones, none from a detail/ or cuda/ folder.
[[ -f $prefix/include/meshsmooth/meshsmooth.h ]] || fail "meshsmooth.h not installed"
[[ -f $prefix/include/meshsmooth/core/smoother/smoother.h ]] || fail "smoother.h not installed"
internal=$(find "$prefix/include" -path '*/detail/*' -o -path '*/cuda/*' | head -3)
[[ -z $internal ]] || fail "internal headers installed: $internal"
targets=$(cat "$prefix"/lib*/cmake/meshsmooth/meshsmoothTargets*.cmake)
for leak in ffp-contract Werror cudart OpenMP; do
  if grep -q -- "$leak" <<< "$targets"; then fail "the package hands consumers $leak"; fi
done

# stats of a file as "NODES ELEMENTS MIN" (the CLI's JSON)
summary() {
  "$cli" stats "$1" --json | "${python:-python3}" -c \
    'import json,sys; j=json.load(sys.stdin); print(j["nodes"], j["elements"], j["quality"]["min"])'
}
# check_smoothed IN OUT WHAT: same nodes and elements, a higher minimum.
check_smoothed() {
  read -r n0 e0 m0 <<< "$(summary "$1")"
  read -r n1 e1 m1 <<< "$(summary "$2")" || { fail "$3: no readable output"; return; }
  [[ $n0 == "$n1" && $e0 == "$e1" ]] || fail "$3: $n0/$e0 nodes/elements became $n1/$e1"
  awk -v a="$m0" -v b="$m1" 'BEGIN { exit !(b > a) }' || fail "$3: min quality $m0 -> $m1"
}
# check_grid OUT WHAT: the from_arrays example's 3 x 3 grid, smoothed to a higher minimum than
# its input's 0.5.
check_grid() {
  read -r n e m <<< "$(summary "$1")" || { fail "$2: no readable output"; return; }
  [[ $n == 16 && $e == 9 ]] || fail "$2: $n nodes / $e elements, not 16 / 9"
  awk -v b="$m" 'BEGIN { exit !(b > 0.9) }' || fail "$2: grid minimum $m, not above 0.9"
}

# CMake: find_package(meshsmooth) against the prefix only.
if cmake -S "$src/examples" -B "$tmp/cmake" -DCMAKE_PREFIX_PATH="$prefix" > "$tmp/cmake.log" 2>&1 &&
   cmake --build "$tmp/cmake" -j2 >> "$tmp/cmake.log" 2>&1; then
  "$tmp/cmake/smooth_file" "$mesh" "$tmp/cmake.obj" > /dev/null || fail "cmake smooth_file failed"
  check_smoothed "$mesh" "$tmp/cmake.obj" "cmake smooth_file"
  "$tmp/cmake/from_arrays" "$tmp/grid.obj" > /dev/null || fail "cmake from_arrays failed"
  check_grid "$tmp/grid.obj" "cmake from_arrays"
  if readelf -d "$tmp/cmake/smooth_file" | grep -q cudart; then fail "the example needs cudart"; fi
else
  cat "$tmp/cmake.log" >&2
  fail "examples/ did not configure and build against the installed package"
fi

# pkg-config: one compiler line.
pc_dir=$(dirname "$(find "$prefix" -name meshsmooth.pc | head -1)")
flags=$(PKG_CONFIG_PATH="$pc_dir" pkg-config --cflags --libs meshsmooth) || fail "pkg-config"
# shellcheck disable=SC2086
if c++ -o "$tmp/pc_example" "$src/examples/smooth_file.cpp" $flags \
     -Wl,-rpath,"$(PKG_CONFIG_PATH="$pc_dir" pkg-config --variable=libdir meshsmooth)"; then
  "$tmp/pc_example" "$mesh" "$tmp/pc.obj" > /dev/null || fail "pkg-config smooth_file failed"
  check_smoothed "$mesh" "$tmp/pc.obj" "pkg-config smooth_file"
else
  fail "examples/smooth_file.cpp did not build with pkg-config's flags: $flags"
fi

# Python: the module from the prefix alone (no build tree on the path), the README's snippet.
if [[ -n $python ]]; then
  site=$(find "$prefix" -type d -name meshsmooth -path '*-packages/*' | head -1)
  if [[ -z $site ]]; then
    fail "no Python package installed"
  else
    (cd "$tmp" && PYTHONPATH="$(dirname "$site")" "$python" "$src/examples/smooth.py" "$mesh" \
       "$tmp/py.vtk" > "$tmp/py.log" 2>&1) || { cat "$tmp/py.log" >&2; fail "examples/smooth.py"; }
    check_smoothed "$mesh" "$tmp/py.vtk" "examples/smooth.py"
    where=$(cd "$tmp" && PYTHONPATH="$(dirname "$site")" "$python" -c \
      'import meshsmooth; print(meshsmooth.__file__)')
    [[ $where == "$site"/* ]] || fail "meshsmooth imported from $where, not $site"
  fi
fi

# The README shows the examples as they are.
for f in smooth_file.cpp smooth.py; do
  "${python:-python3}" - "$src/README.md" "$src/examples/$f" <<'PY' || fail "README lacks examples/$f as it is"
import sys
readme, example = (open(p).read() for p in sys.argv[1:])
sys.exit(example.strip() not in readme)
PY
done

[[ $failures -eq 0 ]] || { echo "$failures failure(s)" >&2; exit 1; }
echo "install_consume: ok"
