#!/usr/bin/env bash
# The web page's time to the demo's first frame in headless Chromium, two ways, in turn (A B A B,
# one browser, one page after another): A opens index.html?scene=files/solar.xml (the scene
# module reads the XML and its files in the page, then draws), B opens the engine's export of the
# same scene in the layout the module writes (?src=files/solar.glb, --export-animation loops).
# Each time is from the page's navigation to its title saying
# "ready" (the frame on the screen), looked at every 10 ms. Prints each round, the medians, and
# the median of the pair ratios A/B with their spread (min-max). One warm-up page of each first.
# Needs scripts/build.sh's build (the engine and the scene module) and the browser test's npm
# packages (ctest -L browser installs them into the build folder).
# Usage: bench/web_first_frame_bench.sh [build-folder] [rounds]   (defaults: build, 5)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=$(cd "${1:-$root/build}" && pwd)
rounds=${2:-5}
for need in "$build/web/scene_reader.wasm" "$build/browser-driver/render_pages.mjs" "$build/engine/engine"; do
  [ -e "$need" ] || { echo "web_first_frame_bench: no $need (build, then ctest -L browser)" >&2; exit 1; }
done
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir "$work/files"
find "$build/examples" -maxdepth 1 -type f -exec cp {} "$work/files/" \;
cp "$root/examples/solar.xml" "$work/files/"
(cd "$work/files" && "$build/engine/engine" solar.xml --export solar.glb --export-animation loops >/dev/null)
node - "$work" "$build" "$rounds" <<'JS'
const [work, build, rounds] = process.argv.slice(2);
const fs = require('node:fs');
const page = (q) => ({ page: `index.html?${q}&t=30&ui=0`, width: 1024, height: 768 });
const a = page('scene=files/solar.xml'), b = page('src=files/solar.glb');
const jobs = [a, b];  // warm-up
for (let i = 0; i < Number(rounds); ++i) jobs.push(a, b);
fs.writeFileSync(`${work}/jobs.json`, JSON.stringify({
  root: `${build}/web`, mounts: [{ prefix: '/files/', dir: `${work}/files` }], results: `${work}/results.json`,
  timeout_s: 120, poll_ms: 10, jobs }));
JS
node "$build/browser-driver/render_pages.mjs" "$work/jobs.json" 2>/dev/null || { echo "web_first_frame_bench: the browser run failed" >&2; exit 1; }
node - "$work/results.json" <<'JS'
const results = JSON.parse(require('node:fs').readFileSync(process.argv[2], 'utf8')).slice(2);
const median = (xs) => { const s = [...xs].sort((p, q) => p - q); const m = s.length >> 1; return s.length % 2 ? s[m] : (s[m - 1] + s[m]) / 2; };
const A = [], B = [], R = [];
for (let i = 0; i + 1 < results.length; i += 2) {
  if (results[i].title !== 'ready' || results[i + 1].title !== 'ready') throw new Error(`not ready: ${results[i].title} / ${results[i + 1].title}`);
  A.push(results[i].seconds); B.push(results[i + 1].seconds); R.push(results[i].seconds / results[i + 1].seconds);
  console.log(`round ${i / 2 + 1}: scene ${results[i].seconds.toFixed(3)} s, glb ${results[i + 1].seconds.toFixed(3)} s, ratio ${R.at(-1).toFixed(2)}`);
}
console.log(`median: scene (?scene=solar.xml) ${median(A).toFixed(3)} s, export (?src=solar.glb) ${median(B).toFixed(3)} s`);
console.log(`scene / export: median of the pair ratios ${median(R).toFixed(2)} (spread ${Math.min(...R).toFixed(2)}-${Math.max(...R).toFixed(2)})`);
JS
