#!/usr/bin/env bash
# Configures and builds the project into build/ (or $BUILD_DIR), Release unless told otherwise.
# By default only what the main job needs: the generator, the engine and the examples' models
# (what scripts/run-demo.sh runs), so that the first picture comes without waiting for the tests.
# `scripts/build.sh --all` builds every target (tests and benchmarks too), as scripts/test.sh does.
# CG_CMAKE_ARGS adds configure options (e.g. CG_CMAKE_ARGS="-DCG_SANITIZE=ON").
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${BUILD_DIR:-$root/build}
targets=(--target generator engine example_models)
case ${1:-} in
  "") ;;
  --all) targets=() ;;
  *) echo "usage: scripts/build.sh [--all]" >&2; exit 2 ;;
esac
generator=()
command -v ninja >/dev/null && generator=(-G Ninja)
read -r -a extra <<<"${CG_CMAKE_ARGS:-}"
if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S "$root" -B "$build" "${generator[@]}" "${extra[@]}"
elif ((${#extra[@]})); then
  cmake -S "$root" -B "$build" "${extra[@]}"
fi
cmake --build "$build" --parallel "$(nproc)" "${targets[@]}"
# With --all, the web page's scene module (web/wasm), where emscripten is installed (the main job
# does not need it; scripts/serve-web.sh FOLDER builds it when asked); CG_WEB_MODULE=0 skips it.
if ((${#targets[@]})); then
  :
elif [ "${CG_WEB_MODULE:-1}" = 0 ]; then
  echo "build: the web page's scene module is skipped (CG_WEB_MODULE=0)"
elif command -v emcc >/dev/null; then
  "$root/scripts/build-wasm.sh" "$build"
else
  echo "build: emscripten (emcc) is not installed, so the web page's scene module is not built and its browser tests skip (scripts/install-deps.sh installs it)"
fi
