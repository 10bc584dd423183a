#!/usr/bin/env bash
# Builds the web page's scene module (web/wasm: the engine's GL-free rooms in WebAssembly) into
# BUILD/wasm with Debian's emscripten: BUILD/wasm/scene_reader.js and scene_reader.wasm.
# Exit status 3, saying so, when emscripten (emcc) is not installed.
#   scripts/build-wasm.sh [BUILD]     (default: build/, or $BUILD_DIR)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-${BUILD_DIR:-$root/build}}
if ! command -v emcmake >/dev/null || ! command -v emcc >/dev/null; then
  echo "build-wasm: emscripten (emcc) is not installed; the web page's scene module is not built (scripts/install-deps.sh installs it)"
  exit 3
fi
tinyxml2=$("$root/scripts/fetch-web-sources.sh" "$build/web-sources")
# emcc's optimiser runs on node and needs Debian's node-acorn, which a node from elsewhere does
# not find by itself.
export NODE_PATH=${NODE_PATH:+$NODE_PATH:}/usr/share/nodejs
generator=()
command -v ninja >/dev/null && generator=(-G Ninja)
if [ ! -f "$build/wasm/CMakeCache.txt" ]; then
  emcmake cmake -S "$root/web/wasm" -B "$build/wasm" "${generator[@]}" -DCG_TINYXML2_SOURCE="$tinyxml2" >/dev/null
fi
cmake --build "$build/wasm" --parallel "$(nproc)"
