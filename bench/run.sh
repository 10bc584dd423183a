#!/usr/bin/env bash
# Runs every benchmark: each bench/*_bench.sh (given the build folder), then each built
# bench_* executable (bare). Benchmarks measure; they never fail a build.
# Usage: bench/run.sh [build-folder]   (default: build)
set -uo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
# scripts/build.sh builds only what the demo needs; the benchmarks are built here.
if [ -f "$build/CMakeCache.txt" ]; then
  cmake --build "$build" --parallel "$(nproc)" >/dev/null || exit 1
fi
status=0
for script in "$root"/bench/*_bench.sh; do
  [ -e "$script" ] || continue
  echo "== $(basename "$script")"
  bash "$script" "$build" || status=1
done
for exe in "$build"/bench/bench_*; do
  [ -x "$exe" ] && [ -f "$exe" ] || continue
  echo "== $(basename "$exe")"
  "$exe" || status=1
done
exit $status
