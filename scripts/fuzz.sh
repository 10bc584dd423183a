#!/usr/bin/env bash
# Fuzzes the readers of user files with libFuzzer: builds build-fuzz/ with clang, -DCG_FUZZ=ON
# and AddressSanitizer + UndefinedBehaviorSanitizer, then runs each target for SECONDS.
#   scripts/fuzz.sh SECONDS [TARGET...]      targets: fuzz_patch fuzz_model fuzz_scene fuzz_import (default all)
# Inputs that crash (or leak, or break a checked invariant) are saved as
# build-fuzz/crashes/<target>-crash-<sha1>; the corpus each run grows is kept in
# build-fuzz/corpus-run/<target>/ and reused by the next run. Reproduce one with
#   build-fuzz/fuzz/<target> build-fuzz/crashes/<file>
# and add it to tests/bad_inputs/. Exit status: 0 when no target found anything, 1 otherwise.
set -euo pipefail
cd "$(dirname "$0")/.."

seconds=${1:?usage: scripts/fuzz.sh SECONDS [TARGET...]}
shift
targets=("$@")
((${#targets[@]})) || targets=(fuzz_patch fuzz_model fuzz_scene fuzz_import)
build=${FUZZ_BUILD_DIR:-$PWD/build-fuzz}

CC=clang CXX=clang++ cmake -S . -B "$build" -G Ninja -DCG_FUZZ=ON -DCG_SANITIZE=ON \
  -DCG_BUILD_TESTS=OFF -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
ninja -C "$build" -j"${FUZZ_BUILD_JOBS:-2}" "${targets[@]}"

mkdir -p "$build/crashes"
# Leaks inside the libraries the project uses (not its own) are suppressed as in the test suite.
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$PWD/.ci/lsan.supp}
found=0
for t in "${targets[@]}"; do
  mkdir -p "$build/corpus-run/$t"
  log="$build/crashes/$t.log"
  echo "== $t: ${seconds}s =="
  status=0
  # -timeout: one input running longer than 10 s is a hang; -rss_limit_mb: so is exhausting memory.
  "$build/fuzz/$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix="$build/crashes/$t-" "$build/corpus-run/$t" "$build/fuzz/corpus/$t" \
    >"$log" 2>&1 || status=$?
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  echo "$t: ${execs:-?} executions, exit $status, corpus $(ls "$build/corpus-run/$t" | wc -l) inputs (log: $log)"
  if ((status != 0)); then
    found=1
    grep -E "ERROR|SUMMARY|check failed|Test unit written" "$log" | head -20 || true
  fi
done
exit $found
