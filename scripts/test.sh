#!/usr/bin/env bash
# Builds the project and runs every test (unit, CLI, golden images, conformance with the staff's
# scenes when ../shared/official exists, the window under Xvfb). Extra arguments go to ctest.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${BUILD_DIR:-$root/build}
BUILD_DIR=$build "$root/scripts/build.sh" --all  # the tests, beyond what the demo needs
cd "$build"
rm -rf test-scratch test-output  # left by the previous run
ctest --output-on-failure --parallel "$(nproc)" "$@"
