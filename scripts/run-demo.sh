#!/usr/bin/env bash
# The main job: builds the generator, the engine and the models (scripts/build.sh, which leaves
# the tests to scripts/test.sh), and shows the solar system demo: in a window where there is a
# display, otherwise rendered headlessly as out/solar.mp4 (PNG frames in DEMO_OUTPUT=FOLDER, or
# where ffmpeg is missing); and writes it as out/solar.glb (DEMO_EXPORT=0 skips that).
# Extra arguments go to the engine (e.g. --size 1280x720).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${BUILD_DIR:-$root/build}
BUILD_DIR=$build "$root/scripts/build.sh" >/dev/null
scene=$root/examples/solar.xml
# The models were generated into $build/examples by the build; the engine finds them through
# the working directory.
cd "$build/examples"
# The demo as glTF 2.0 too (animated; opens in Blender, three.js and online viewers).
if [ "${DEMO_EXPORT:-1}" != 0 ]; then
  mkdir -p "$root/out"
  # One animation a period, each looped on its own (1.9 MiB; one over the cycle is 145 MiB).
  "$build/engine/engine" "$scene" --export "$root/out/solar.glb" --export-animation loops
fi
if [ -n "${DISPLAY:-}" ] && "$build/engine/engine" --check-display 2>/dev/null; then
  exec "$build/engine/engine" "$scene" "$@"
fi
frames=${DEMO_FRAMES:-100}
seconds=$(awk "BEGIN { print $frames / 25 }")
if command -v ffmpeg >/dev/null; then
  # One video of the run (the engine pipes the frames to ffmpeg); DEMO_OUTPUT=FOLDER for PNGs.
  video=$root/out/solar.mp4
  if [ -z "${DEMO_OUTPUT:-}" ]; then
    mkdir -p "$root/out"
    echo "run-demo: no display here; rendering $frames frames ($seconds s of the scene) headlessly as a video"
    "$build/engine/engine" "$scene" --headless --frames "$frames" --fps 25 --time 0 --curves --output "$video" "$@"
    echo "run-demo: play $video, or open the scene in a browser: scripts/serve-web.sh"
    exit 0
  fi
fi
out=${DEMO_OUTPUT:-$root/out/demo}
mkdir -p "$out"
echo "run-demo: no display here; rendering $frames frames ($seconds s of the scene) headlessly"
"$build/engine/engine" "$scene" --headless --frames "$frames" --fps 25 --time 0 \
  --curves --output "$out/solar.png" "$@"
echo "run-demo: frames are in $out (solar_0000.png ... solar_$(printf %04d $((frames - 1))).png)"
