#!/usr/bin/env bash
# What the ImGui panel costs a frame: the solar-system demo in the real window under Xvfb,
# replaying N scripted frames, with the panel and with --no-ui, in turn (A B A B ...). A frame's
# cost is the difference between a long and a short run over the frames between them, so the
# start-up (window, models, textures) cancels out. Prints ms a frame for each side, and the
# median and spread of the pair ratios (panel / no panel).
# Usage: bench/window_panel_bench.sh [build-folder]   (needs Xvfb; skips without it)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
pairs=${PAIRS:-5}
short=20
long=220
command -v Xvfb >/dev/null || { echo "window_panel_bench: no Xvfb, skipped"; exit 0; }
work=$(mktemp -d)
# One private X server for every run; it picks a free display itself and says which (and
# -noreset: a server that resets when its last client leaves refuses the next for a moment).
Xvfb -displayfd 3 -screen 0 1024x768x24 -nolisten tcp -noreset 3>"$work/display" 2>/dev/null &
xvfb=$!
trap 'kill $xvfb 2>/dev/null; rm -rf "$work"' EXIT
for _ in $(seq 100); do [ -s "$work/display" ] && break; sleep 0.1; done
export DISPLAY=":$(head -1 "$work/display")"
echo "window_panel_bench: Xvfb on $DISPLAY" >&2
for n in $short $long; do
  { for ((i = 0; i < n; i++)); do echo "advance 0.04"; done; echo quit; } >"$work/frames_$n.txt"
done
scene=$root/examples/solar.xml
# Seconds one run takes: the engine on the demo, 800x600, replaying frames_N.txt.
run() {
  local n=$1 extra=$2 start end
  start=$(date +%s.%N)
  (cd "$build/examples" && "$build/engine/engine" "$scene" --size 800x600 \
     --script "$work/frames_$n.txt" $extra >/dev/null) || { echo "window_panel_bench: the engine failed" >&2; exit 1; }
  end=$(date +%s.%N)
  awk -v a="$start" -v b="$end" 'BEGIN { printf "%.4f", b - a }'
}
ratios=()
panel_ms=()
bare_ms=()
for ((p = 0; p < pairs; p++)); do
  a1=$(run $short ""); a2=$(run $long "")
  b1=$(run $short --no-ui); b2=$(run $long --no-ui)
  a=$(awk -v s="$a1" -v l="$a2" -v n=$((long - short)) 'BEGIN { printf "%.3f", (l - s) * 1000 / n }')
  b=$(awk -v s="$b1" -v l="$b2" -v n=$((long - short)) 'BEGIN { printf "%.3f", (l - s) * 1000 / n }')
  panel_ms+=("$a"); bare_ms+=("$b")
  ratios+=("$(awk -v a="$a" -v b="$b" 'BEGIN { printf "%.3f", a / b }')")
  echo "pair $((p + 1)): panel $a ms a frame, no panel $b ms a frame, ratio ${ratios[-1]}"
done
median() { printf '%s\n' "$@" | sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }
echo "panel: median $(median "${panel_ms[@]}") ms a frame; no panel: median $(median "${bare_ms[@]}") ms a frame"
echo "ratio panel / no panel: median $(median "${ratios[@]}"), spread $(printf '%s\n' "${ratios[@]}" | sort -g | head -1) .. $(printf '%s\n' "${ratios[@]}" | sort -g | tail -1) over $pairs pairs"
