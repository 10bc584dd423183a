#!/usr/bin/env bash
# Writes the web page into OUT as a self-contained folder that any static host serves: the page,
# three.js (from web/package-lock.json), and the scene module (scene_reader.js and .wasm, built by
# scripts/build-wasm.sh), so that scenes are read in the browser (index.html?scene=...). Put the
# scene folders beside index.html (e.g. OUT/files/) or drop them on the page.
#   scripts/build-web.sh OUT
# Exit status 3, saying so, when emscripten or node is missing.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${BUILD_DIR:-$root/build}
out=${1:?usage: scripts/build-web.sh OUT}
"$root/scripts/build-wasm.sh" "$build"
"$root/web/install.sh" "$out"
cp "$build/wasm/scene_reader.js" "$build/wasm/scene_reader.wasm" "$out/"
echo "build-web: $out holds the page ($(du -sh "$out" | cut -f1)); serve it with any static server, e.g. python3 -m http.server -d $out"
