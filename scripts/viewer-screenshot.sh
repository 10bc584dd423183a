#!/usr/bin/env bash
# Takes the picture of the viewer window that the README and docs/engine.md show: the solar
# system demo in a real GLUT window under Xvfb, with the panel (its edge dragged from 300 to 360
# pixels) and the 3D view beside it, Jupiter's group selected from the panel's tree, followed by
# the orbit camera, and the time scrubber zoomed to its period. Writes docs/figures/solar-viewer.png.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${BUILD_DIR:-$root/build}
BUILD_DIR=$build "$root/scripts/build.sh" >/dev/null
script=$(mktemp)
trap 'rm -f "$script"' EXIT
cat >"$script" <<SCRIPT
advance 6
drag 300 400 360 400
advance 0
click-panel group 13
key o
click-panel selection's period
move 800 300
advance 0
wheel -4
drag 800 300 700 360
advance 1.5
screenshot $root/docs/figures/solar-viewer.png
quit
SCRIPT
cd "$build/examples"  # where the build generated the demo's models
# The scene named relatively, so the picture shows no folder of this machine.
scene=$(realpath --relative-to=. "$root/examples/solar.xml")
xvfb-run -a -s "-screen 0 1400x1000x24" "$build/engine/engine" "$scene" --size 1100x680 --script "$script"
