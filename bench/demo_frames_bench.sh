#!/usr/bin/env bash
# Headless demo benchmark: the solar-system demo's `--frames 100 --fps 25 --curves` at its own
# 1024x768 (as scripts/run-demo.sh renders it), against the same command for one frame (the
# start-up: context, scene, textures, shader compilation), run in turn by bench/tools/in_turn.
# Prints in_turn's table, then frames a second for the whole 100-frame run (100 / its median
# wall time) and for the frames alone (99 / the difference of the two medians).
# Usage: bench/demo_frames_bench.sh [build-folder] [rounds]   (defaults: build, 5)
set -euo pipefail
source "$(dirname "$0")/demo_bench_setup.sh"
demo_bench_setup demo_frames_bench "$@"
table=$("$build/bench/in_turn" --rounds "$rounds" \
  "frames100=$engine $scene --headless --frames 100 --fps 25 --time 0 --curves --output $work/solar.png" \
  "frames1=$engine $scene --headless --frames 1 --fps 25 --time 0 --curves --output $work/one.png")
echo "$table"
echo "$table" | awk -F'|' '/^\| frames100 /{a=$3} /^\| frames1 /{b=$3}
  END { printf "\nwhole run: %.1f frames a second (100 frames in %.0f ms); frames alone: %.1f a second\n", 100000 / a, a, 99000 / (a - b) }'
