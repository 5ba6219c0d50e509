#!/usr/bin/env bash
# meshsmooth inside another CMake project (add_subdirectory): no tests and no -Werror come with
# it, meshsmooth::core is there to link, and MESHSMOOTH_BUILD_CLI=OFF leaves the tool out.
# Configures only (seconds): what is built is what the top-level build builds.
# Usage: subproject.sh SOURCE_DIR
set -u
src=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failures=0
fail() { echo "FAIL: $*" >&2; failures=$((failures + 1)); }

mkdir -p "$tmp/parent"
cat > "$tmp/parent/CMakeLists.txt" <<CMAKE
cmake_minimum_required(VERSION 3.20)
project(parent LANGUAGES CXX)
add_subdirectory("$src" meshsmooth)
add_executable(app main.cpp)
target_link_libraries(app PRIVATE meshsmooth::core)
CMAKE
echo 'int main() {}' > "$tmp/parent/main.cpp"

configure() {  # configure BUILD_DIR [cache options]
  local dir=$1
  shift
  cmake -S "$tmp/parent" -B "$dir" -DMESHSMOOTH_BUILD_STUDIO=OFF -DMESHSMOOTH_BUILD_PYTHON=OFF \
    -DMESHSMOOTH_CUDA=OFF "$@" > "$dir.log" 2>&1 || { cat "$dir.log" >&2; return 1; }
}

if configure "$tmp/sub"; then
  cache="$tmp/sub/CMakeCache.txt"
  grep -q '^MESHSMOOTH_BUILD_TESTS:BOOL=OFF' "$cache" || fail "tests are on in a subproject"
  grep -q '^MESHSMOOTH_WERROR:BOOL=OFF' "$cache" || fail "-Werror is on in a subproject"
  targets=$(cmake --build "$tmp/sub" --target help)
  if grep -q meshsmooth_tests <<< "$targets"; then fail "a subproject builds meshsmooth_tests"; fi
  grep -q '\.\.\. meshsmooth$' <<< "$targets" || fail "no meshsmooth tool target by default"
else
  fail "the parent project did not configure"
fi
if configure "$tmp/nocli" -DMESHSMOOTH_BUILD_CLI=OFF; then
  if cmake --build "$tmp/nocli" --target help | grep -q '\.\.\. meshsmooth$'; then
    fail "MESHSMOOTH_BUILD_CLI=OFF still builds the tool"
  fi
else
  fail "MESHSMOOTH_BUILD_CLI=OFF did not configure"
fi
[[ $failures -eq 0 ]] || exit 1
echo "subproject: ok"
