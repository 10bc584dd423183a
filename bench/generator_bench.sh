#!/usr/bin/env bash
# Generator benchmark: times `generator` on sphere 1 1000 1000, box 2 500 and the teapot at
# tessellation 100, each as a triangle list and --indexed, and reads each file back with
# bench_model_read_bench. Prints a Markdown table: wall time, MB written, MB/s, peak RSS.
# Usage: bench/generator_bench.sh [build-folder]   (default: build)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
generator=$build/generator/generator
reader=$build/bench/bench_model_read_bench
[ -x "$generator" ] || { echo "generator_bench: no $generator (build first)" >&2; exit 1; }
[ -x /usr/bin/time ] || { echo "generator_bench: /usr/bin/time missing (scripts/install-deps.sh installs it)" >&2; exit 1; }

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cases=(
  "sphere 1 1000 1000"
  "--indexed sphere 1 1000 1000"
  "box 2 500"
  "--indexed box 2 500"
  "patch $root/examples/teapot.patch 100"
)
echo "| command | wall s | MB written | MB/s | peak RSS MB | read s | read MB/s |"
echo "|---|---|---|---|---|---|---|"
n=0
for c in "${cases[@]}"; do
  n=$((n + 1))
  out=$work/model_$n.3d
  # shellcheck disable=SC2086
  /usr/bin/time -v -o "$work/time_$n" "$generator" $c "$out" > "$work/stdout_$n"
  file=$(sed -n 's/^wrote \(.*\): .*/\1/p' "$work/stdout_$n")
  wall=$(awk -F': ' '/Elapsed \(wall clock\)/ {n = split($2, p, ":"); s = 0; for (i = 1; i <= n; i++) s = s * 60 + p[i]; print s}' "$work/time_$n")
  rss_kb=$(awk -F': ' '/Maximum resident set size/ {print $2}' "$work/time_$n")
  bytes=$(stat -c %s "$file")
  read_line=$("$reader" "$file")
  read_s=$(echo "$read_line" | sed -n 's/.*: \([0-9.]*\) s, .*/\1/p')
  read_rate=$(echo "$read_line" | sed -n 's/.* \([0-9]*\) MB\/s.*/\1/p')
  label=${c/$root\//}
  awk -v c="$label" -v w="$wall" -v b="$bytes" -v r="$rss_kb" -v rs="$read_s" -v rr="$read_rate" \
    'BEGIN { printf "| `%s` | %.2f | %.1f | %.0f | %.1f | %.3f | %s |\n", c, w, b / 1e6, (w > 0 ? b / 1e6 / w : 0), r / 1024, rs, rr }'
  rm -f "$file"
done
