#!/usr/bin/env bash
# Generator benchmark: `generator` against two baselines, run in turn (A B C A B C ...) by
# bench/tools/in_turn, so that every ratio compares runs that saw the same machine load:
#   course - bench/tools/course_writer: the same mesh written as course generators write it
#            (std::ofstream <<, one vertex a line),
#   raw    - bench/tools/raw_write: the same number of bytes written raw (the file system's floor).
# Cases: the indexed and the triangle-list sphere 1 1000 1000, and the staff's small sphere
# 1 10 10 in both forms. Prints one Markdown table a case: median wall, user and system times,
# page faults, and each command's time over the generator's (median of the rounds' ratios, with
# min-max), then the load average and the machine.
# Usage: bench/generator_bench.sh [build-folder] [rounds]   (defaults: build, 7; small cases 31)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
rounds=${2:-7}
generator=$build/generator/generator
tools=$build/bench
for exe in "$generator" "$tools/in_turn" "$tools/course_writer" "$tools/raw_write"; do
  [ -x "$exe" ] || { echo "generator_bench: no $exe (build first)" >&2; exit 1; }
done

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# case_in_turn ROUNDS [--indexed] ARGS...: one table for `generator [--indexed] ARGS FILE`.
case_in_turn() {
  local n=$1
  shift
  local ours=$work/ours.3d course=$work/course.3d raw=$work/raw.3d
  local written=$ours
  [ "$1" = --indexed ] && written=$ours.indexed
  "$generator" "$@" "$ours" > /dev/null
  local bytes
  bytes=$(stat -c %s "$written")
  echo
  echo "### \`generator $*\` ($bytes bytes)"
  echo
  "$tools/in_turn" --rounds "$n" --remove "$written" --remove "$course" --remove "$raw" \
    "generator=$generator $* $ours" "course=$tools/course_writer $* $course" "raw=$tools/raw_write $bytes $raw"
}

case_in_turn "$rounds" --indexed sphere 1 1000 1000
case_in_turn "$rounds" sphere 1 1000 1000
small=$((rounds > 31 ? rounds : 31))
case_in_turn "$small" sphere 1 10 10
case_in_turn "$small" --indexed sphere 1 10 10
