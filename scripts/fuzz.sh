#!/usr/bin/env bash
# Fuzzes the readers of user files with libFuzzer: builds build-fuzz/ with clang, -DCG_FUZZ=ON
# and AddressSanitizer + UndefinedBehaviorSanitizer, then runs each target for SECONDS.
#   scripts/fuzz.sh SECONDS [TARGET...]      (default: every target below)
# targets: in memory   fuzz_patch fuzz_model fuzz_scene fuzz_import
#          through files (block reader, image decoding, writers)
#                      fuzz_model_file fuzz_image_file fuzz_scene_file
# For each it prints its coverage: edges reached of those instrumented (libFuzzer's "cov"), its
# features ("ft") and corpus size.
# Inputs that crash (or leak, or break a checked invariant) are saved as
# build-fuzz/crashes/<target>-crash-<sha1>; the corpus each run grows is kept in
# build-fuzz/corpus-run/<target>/ and reused by the next run. Reproduce one with
#   build-fuzz/fuzz/<target> build-fuzz/crashes/<file>
# and add it to tests/bad_inputs/. Exit status: 0 when no target found anything, 1 otherwise.
# FUZZ_JOBS=N runs up to N targets at once (default 1: one after another), for long runs.
# FUZZ_TIMEOUT=S: one input running longer than S wall-clock seconds is a hang (default 10; raise
# it when targets share the CPU with more work than it has cores, where a starved run would
# otherwise be called a hang).
set -euo pipefail
cd "$(dirname "$0")/.."

seconds=${1:?usage: scripts/fuzz.sh SECONDS [TARGET...]}
shift
targets=("$@")
((${#targets[@]})) || targets=(fuzz_patch fuzz_model fuzz_scene fuzz_import fuzz_model_file fuzz_image_file fuzz_scene_file)
build=${FUZZ_BUILD_DIR:-$PWD/build-fuzz}
# The file targets write each input to a scratch folder: in memory where there is a tmpfs.
if [ -z "${TMPDIR:-}" ] && [ -d /dev/shm ] && [ -w /dev/shm ]; then export TMPDIR=/dev/shm; fi

CC=clang CXX=clang++ cmake -S . -B "$build" -G Ninja -DCG_FUZZ=ON -DCG_SANITIZE=ON \
  -DCG_BUILD_TESTS=OFF -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
ninja -C "$build" -j"${FUZZ_BUILD_JOBS:-2}" "${targets[@]}"

mkdir -p "$build/crashes"
# Leaks inside the libraries the project uses (not its own) are suppressed as in the test suite.
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$PWD/.ci/lsan.supp}
# Runs target $1, then prints its summary line (and what it found); returns 1 when it found something.
fuzz_one() {
  local t=$1 status=0
  mkdir -p "$build/corpus-run/$t"
  local log="$build/crashes/$t.log" timing="$build/crashes/$t.time"
  # -timeout: an input running longer than that is a hang; -rss_limit_mb: so is exhausting memory.
  local TIMEFORMAT='%R %U %S'
  { time "$build/fuzz/$t" -max_total_time="$seconds" -timeout="${FUZZ_TIMEOUT:-10}" -rss_limit_mb=2048 \
      -print_final_stats=1 -artifact_prefix="$build/crashes/$t-" "$build/corpus-run/$t" "$build/fuzz/corpus/$t" \
      >"$log" 2>&1 ; } 2>"$timing" || status=$?
  local wall user sys cpu
  read -r wall user sys <"$timing" || true
  cpu=$(awk -v u="${user:-0}" -v s="${sys:-0}" 'BEGIN { printf "%.0f", u + s }')
  local execs edges last cov ft share
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  edges=$(sed -n 's/.*(\([0-9]*\) inline 8-bit counters).*/\1/p' "$log" | head -1)
  last=$(grep -E "^#[0-9]+.* cov: " "$log" | tail -1 || true)
  cov=$(sed -n 's/.* cov: \([0-9]*\).*/\1/p' <<<"$last")
  ft=$(sed -n 's/.* ft: \([0-9]*\).*/\1/p' <<<"$last")
  share=$(awk -v c="${cov:-0}" -v e="${edges:-0}" 'BEGIN { if (e > 0) printf "%.1f%%", 100 * c / e; else print "?" }')
  echo "$t: ${execs:-?} executions in ${wall%.*} s (${cpu} s of CPU), exit $status, coverage ${cov:-?} of ${edges:-?} edges ($share)," \
    "${ft:-?} features, corpus $(ls "$build/corpus-run/$t" | wc -l) inputs (log: $log)"
  if ((status != 0)); then
    grep -E "ERROR|SUMMARY|check failed|Test unit written" "$log" | head -20 || true
    return 1
  fi
}

found=0
jobs_max=${FUZZ_JOBS:-1}
running=0
for t in "${targets[@]}"; do
  echo "== $t: ${seconds}s =="
  if ((jobs_max <= 1)); then
    fuzz_one "$t" || found=1
    continue
  fi
  if ((running >= jobs_max)); then
    wait -n || found=1
    running=$((running - 1))
  fi
  fuzz_one "$t" &
  running=$((running + 1))
done
while ((running > 0)); do
  wait -n || found=1
  running=$((running - 1))
done
exit $found
