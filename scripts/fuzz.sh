#!/usr/bin/env bash
# Fuzzes the readers of user files with libFuzzer: builds build-fuzz/ with clang, -DCG_FUZZ=ON
# and AddressSanitizer + UndefinedBehaviorSanitizer, then runs each target for SECONDS.
#   scripts/fuzz.sh SECONDS [TARGET...]      (default: every target below)
# targets: in memory   fuzz_patch fuzz_model fuzz_scene fuzz_import
#          through files (block reader, image decoding, writers)
#                      fuzz_model_file fuzz_image_file fuzz_scene_file fuzz_obj_mtl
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
# FUZZ_BUDGET=cpu: SECONDS is the target's own CPU time, not wall-clock time; the run is interrupted
# (SIGINT, libFuzzer's clean stop) once the target has used that much CPU. For long runs on a
# machine doing other work, where a wall-clock hour may hold a few minutes of fuzzing.
set -euo pipefail
cd "$(dirname "$0")/.."

seconds=${1:?usage: scripts/fuzz.sh SECONDS [TARGET...]}
shift
targets=("$@")
((${#targets[@]})) || targets=(fuzz_patch fuzz_model fuzz_scene fuzz_import fuzz_model_file fuzz_image_file fuzz_scene_file fuzz_obj_mtl)
build=${FUZZ_BUILD_DIR:-$PWD/build-fuzz}
# The file targets write each input to a scratch folder: in memory where there is a tmpfs.
if [ -z "${TMPDIR:-}" ] && [ -d /dev/shm ] && [ -w /dev/shm ]; then export TMPDIR=/dev/shm; fi

CC=clang CXX=clang++ cmake -S . -B "$build" -G Ninja -DCG_FUZZ=ON -DCG_SANITIZE=ON \
  -DCG_BUILD_TESTS=OFF -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
ninja -C "$build" -j"${FUZZ_BUILD_JOBS:-2}" "${targets[@]}"

mkdir -p "$build/crashes"
# Leaks inside the libraries the project uses (not its own) are suppressed as in the test suite.
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$PWD/.ci/lsan.supp}
# cpu_budget_run SECONDS TIMING_FILE COMMAND...: runs COMMAND until it has used SECONDS of CPU
# (all its threads, user + system), then stops it with SIGINT. Writes "WALL CPU" (seconds) to
# TIMING_FILE. Returns COMMAND's status, except that libFuzzer's status for an interrupted run (72)
# becomes 0 when the interrupt was this budget's.
cpu_budget_run() {
  local budget=$1 timing=$2 started=$SECONDS ticks cpu=0 stopped=0 status=0
  shift 2
  ticks=$(getconf CLK_TCK)
  "$@" &
  local pid=$!
  while kill -0 "$pid" 2>/dev/null; do
    # Fields 14 and 15 of /proc/PID/stat: user and system time in clock ticks (after the name).
    cpu=$(awk -v t="$ticks" '{ sub(/^.*\) /, ""); printf "%d", ($12 + $13) / t }' "/proc/$pid/stat" 2>/dev/null || echo "$cpu")
    if ((cpu >= budget && !stopped)); then kill -INT "$pid" 2>/dev/null || true; stopped=1; fi
    sleep 2
  done
  wait "$pid" || status=$?
  echo "$((SECONDS - started)) $cpu" >"$timing"
  if ((stopped && status == 72)); then status=0; fi
  return $status
}

# Runs target $1, then prints its summary line (and what it found); returns 1 when it found something.
fuzz_one() {
  local t=$1 status=0
  mkdir -p "$build/corpus-run/$t"
  local log="$build/crashes/$t.log" timing="$build/crashes/$t.time"
  # -timeout: an input running longer than that is a hang; -rss_limit_mb: so is exhausting memory.
  local wall cpu
  local -a run=("$build/fuzz/$t" -timeout="${FUZZ_TIMEOUT:-10}" -rss_limit_mb=2048 -print_final_stats=1
    -artifact_prefix="$build/crashes/$t-" "$build/corpus-run/$t" "$build/fuzz/corpus/$t")
  if [ "${FUZZ_BUDGET:-wall}" = cpu ]; then
    cpu_budget_run "$seconds" "$timing" "${run[@]}" >"$log" 2>&1 || status=$?
    read -r wall cpu <"$timing" || true
  else
    local TIMEFORMAT='%R %U %S' user sys
    { time "${run[@]}" -max_total_time="$seconds" >"$log" 2>&1 ; } 2>"$timing" || status=$?
    read -r wall user sys <"$timing" || true
    cpu=$(awk -v u="${user:-0}" -v s="${sys:-0}" 'BEGIN { printf "%.0f", u + s }')
  fi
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
  if ((jobs_max > 1 && running >= jobs_max)); then
    wait -n || found=1
    running=$((running - 1))
  fi
  echo "== $t: ${seconds}s$([ "${FUZZ_BUDGET:-wall}" = cpu ] && echo " of CPU") =="
  if ((jobs_max <= 1)); then
    fuzz_one "$t" || found=1
    continue
  fi
  fuzz_one "$t" &
  running=$((running + 1))
done
while ((running > 0)); do
  wait -n || found=1
  running=$((running - 1))
done
exit $found
