# Sourced by the benchmarks that run the engine on the solar system demo (demo_frames_bench.sh,
# export_bench.sh), after `set -euo pipefail`: demo_bench_setup NAME [build-folder] [rounds]
# sets root, build (default build/), rounds (default 5), engine, work (a temporary folder removed
# on exit) and scene (examples/solar.xml), checks that the engine, in_turn and the demo's models
# are built (else says so under NAME and exits 1), and enters build/examples, where the demo's
# models resolve through the working directory.
demo_bench_setup() {
  local name=$1
  root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
  build=$(cd "${2:-$root/build}" && pwd)
  rounds=${3:-5}
  engine=$build/engine/engine
  [ -x "$engine" ] && [ -x "$build/bench/in_turn" ] || { echo "$name: build first" >&2; exit 1; }
  [ -e "$build/examples/planet.3d" ] || { echo "$name: no demo models in $build/examples" >&2; exit 1; }
  work=$(mktemp -d)
  trap 'rm -rf "$work"' EXIT
  cd "$build/examples"
  scene=$root/examples/solar.xml
}
