#!/usr/bin/env bash
# Configure and build HyGear.  Usage: scripts/build.sh [BUILD_DIR] [extra cmake args...]
# Default: build/ (Release, warnings are errors). The CLI lands in BUILD_DIR/bin/hygear.
# A new build folder uses Ninja when it is installed (scripts/install-deps.sh installs it: it
# compiles a library's files while the one below is still linking, which Make's generator does
# not); an existing folder keeps the generator it was made with.
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${1:-build}
shift || true
generator=()
if [[ ! -f $build_dir/CMakeCache.txt ]] && command -v ninja > /dev/null; then
  generator=(-G Ninja)
fi
cmake -S . -B "$build_dir" "${generator[@]}" -DCMAKE_BUILD_TYPE=Release -DHYGEAR_WERROR=ON "$@" \
  > "$build_dir.cmake.log" 2>&1 || { cat "$build_dir.cmake.log"; exit 1; }
cmake --build "$build_dir" -j "$(nproc)"
