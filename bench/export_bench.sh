#!/usr/bin/env bash
# Export benchmark: `engine --export` of the solar-system demo, run in turn by bench/tools/in_turn
# (A B C A B C ...), so that every ratio compares runs that saw the same machine load:
#   cycle - the export's cycle layout (one animation over 3296 s; the default),
#   loops - --export-animation loops (one animation a period),
#   old   - with OLD_ENGINE=PATH, another build's engine on the same scene (its default layout),
#           first, so that every ratio is to it: e.g. the commit before a change, built in its own
#           worktree and build folder (git worktree add /tmp/old COMMIT; build it there).
# Prints what each export wrote (one untimed run each, first), then in_turn's table (median wall,
# user and system times, each command's ratio to the first: the median of the rounds' ratios,
# with min-max).
# Usage: [OLD_ENGINE=PATH] bench/export_bench.sh [build-folder] [rounds]   (defaults: build, 5)
set -euo pipefail
source "$(dirname "$0")/demo_bench_setup.sh"
demo_bench_setup export_bench "$@"
commands=()
removes=(--remove "$work/cycle.glb" --remove "$work/loops.glb")
if [ -n "${OLD_ENGINE:-}" ]; then
  [ -x "$OLD_ENGINE" ] || { echo "export_bench: OLD_ENGINE=$OLD_ENGINE is not an executable" >&2; exit 1; }
  commands+=("old=$OLD_ENGINE $scene --export $work/old.glb")
  removes+=(--remove "$work/old.glb")
fi
commands+=("cycle=$engine $scene --export $work/cycle.glb" "loops=$engine $scene --export $work/loops.glb --export-animation loops")
for c in "${commands[@]}"; do
  echo "${c%%=*}: $(${c#*=} | head -1)"  # the export's first line: what it wrote, and its size
done
echo
"$build/bench/in_turn" --rounds "$rounds" "${removes[@]}" "${commands[@]}"
