#!/usr/bin/env bash
# The player tests' fixture: three.js (tests/player's lock file) and the players' scripts into
# BUILD/gltf-player by scripts/npm-ci.sh. Where node or npm is missing it installs nothing, says
# so, and succeeds: the tests that need three.js then skip, saying why.
#   tests/player/install.sh BUILD
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:?usage: tests/player/install.sh BUILD}
status=0
"$root/scripts/npm-ci.sh" "$root/tests/player" "$build/gltf-player" play_three.mjs play_blender.py || status=$?
if ((status == 3)); then
  echo "gltf_player_install: node or npm is not installed; the three.js player tests will skip"
  exit 0
fi
exit "$status"
