#!/usr/bin/env bash
# Opens a scene in the browser: exports it as glTF 2.0 (the demo when no file is given; one
# animation a period, each looping on its own: --export-animation loops), installs the web viewer
# (web/: three.js from its lock file) into the build folder, and serves both on 127.0.0.1,
# printing the URL to open. Ctrl-C stops the server.
#   scripts/serve-web.sh [SCENE.xml | FILE.glb | FILE.gltf | FOLDER] [--port N]
# A .glb or .gltf is served from its own folder (a .gltf's .bin and images beside it). A FOLDER
# is served under files/ with the scene module (scripts/build-wasm.sh), which reads its scenes in
# the browser: index.html?scene=files/NAME.xml (its one .xml is opened; with several, the first).
# The port defaults to 8000 (or $PORT); a port in use moves to the next free one.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${BUILD_DIR:-$root/build}
port=${PORT:-8000}
input=""
while (($#)); do
  case $1 in
    --port)
      (($# >= 2)) || { echo "serve-web: --port needs a number" >&2; exit 2; }
      port=$2
      shift 2
      ;;
    -h | --help)
      sed -n '2,10p' "$0" | sed 's/^# \{0,1\}//'
      exit 0
      ;;
    -*)
      echo "serve-web: unknown option $1" >&2
      exit 2
      ;;
    *)
      [ -z "$input" ] || { echo "serve-web: one file at a time ($input, $1)" >&2; exit 2; }
      input=$1
      shift
      ;;
  esac
done
if [ -n "$input" ] && [ ! -f "$input" ] && [ ! -d "$input" ]; then
  echo "serve-web: $input: no such file or folder" >&2
  exit 1
fi
command -v node >/dev/null || { echo "serve-web: node is not installed (scripts/install-deps.sh installs it)" >&2; exit 1; }

BUILD_DIR=$build "$root/scripts/build.sh" >/dev/null
"$root/web/install.sh" "$build/web"
scenes=$build/web/scenes
mkdir -p "$scenes"
mount=()
encode() { node -e 'process.stdout.write(encodeURIComponent(process.argv[1]))' "$1"; }
if [ -d "$input" ]; then
  "$root/scripts/build-wasm.sh" "$build" >/dev/null
  cp "$build/wasm/scene_reader.js" "$build/wasm/scene_reader.wasm" "$build/web/"
  scene=$(cd "$input" && find . -maxdepth 1 -iname '*.xml' | sort | head -n 1)
  open="?"
  [ -z "$scene" ] || open="?scene=files/$(encode "${scene#./}")"
  exec node "$build/web/serve.mjs" "$build/web" --port "$port" --mount "/files/=$(cd "$input" && pwd)" --open "$open"
fi
case ${input,,} in
  "")
    # The demo's models and textures are in the build's examples folder.
    (cd "$build/examples" && "$build/engine/engine" "$root/examples/solar.xml" --export "$scenes/solar.glb" \
      --export-animation loops)
    src=scenes/solar.glb
    ;;
  *.xml)
    name=$(basename "${input%.*}")
    "$build/engine/engine" "$input" --export "$scenes/$name.glb" --export-animation loops
    src=scenes/$(encode "$name.glb")
    ;;
  *.glb | *.gltf)
    mount=(--mount "/files/=$(cd "$(dirname "$input")" && pwd)")
    src=files/$(encode "$(basename "$input")")
    ;;
  *)
    echo "serve-web: $input is not a scene (.xml) or a glTF file (.glb, .gltf)" >&2
    exit 2
    ;;
esac
exec node "$build/web/serve.mjs" "$build/web" --port "$port" "${mount[@]}" --open "?src=$src"
