#!/usr/bin/env bash
# Configures and builds the project into build/ (or $BUILD_DIR), Release unless told otherwise.
# CG_CMAKE_ARGS adds configure options (e.g. CG_CMAKE_ARGS="-DCG_SANITIZE=ON").
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${BUILD_DIR:-$root/build}
generator=()
command -v ninja >/dev/null && generator=(-G Ninja)
read -r -a extra <<<"${CG_CMAKE_ARGS:-}"
if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S "$root" -B "$build" "${generator[@]}" "${extra[@]}"
elif ((${#extra[@]})); then
  cmake -S "$root" -B "$build" "${extra[@]}"
fi
cmake --build "$build" --parallel "$(nproc)"
