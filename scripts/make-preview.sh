#!/usr/bin/env bash
# Makes the README's animated preview, docs/figures/solar-preview.gif: 8 s of the solar system
# demo with its paths, 640x360 at 25 frames a second, drawn headlessly and encoded by the engine
# itself (--output NAME.gif pipes the frames to ffmpeg; about 0.5 MB).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${BUILD_DIR:-$root/build}
BUILD_DIR=$build "$root/scripts/build.sh" >/dev/null
cd "$build/examples"  # the demo's models and textures
exec "$build/engine/engine" "$root/examples/solar.xml" --headless --curves --size 640x360 --fps 25 --frames 200 \
  --output "$root/docs/figures/solar-preview.gif"
