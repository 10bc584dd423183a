#!/usr/bin/env bash
# The browser test's fixture: the web viewer (web/, with three.js) into BUILD/web and the
# Chromium driver (tests/browser, with puppeteer-core) into BUILD/browser-driver, each by
# scripts/npm-ci.sh from its lock file, and the scene module (BUILD/wasm, built by
# scripts/build.sh where emscripten is installed) beside the page; without it the tests of
# scenes read in the browser skip. Where node or npm is missing it installs nothing, says so,
# and succeeds: the browser test then skips, saying why; where CI=true (as CI runs it) it fails
# instead, naming the missing tool.
#   tests/browser/install.sh BUILD
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:?usage: tests/browser/install.sh BUILD}
status=0
"$root/web/install.sh" "$build/web" || status=$?
if ((status == 0)); then
  "$root/scripts/npm-ci.sh" "$root/tests/browser" "$build/browser-driver" render_pages.mjs || status=$?
fi
if ((status == 0)); then
  rm -f "$build/web/scene_reader.js" "$build/web/scene_reader.wasm"
  if [ -f "$build/wasm/scene_reader.js" ]; then
    cp "$build/wasm/scene_reader.js" "$build/wasm/scene_reader.wasm" "$build/web/"
  else
    echo "browser_install: no scene module in $build/wasm (emscripten is not installed?); its tests will skip"
  fi
fi
if ((status == 3)); then
  missing=()
  for tool in node npm; do command -v "$tool" >/dev/null || missing+=("$tool"); done
  missing=$(printf '%s and ' "${missing[@]}")
  missing=${missing% and }
  if [ "${CI:-}" = true ]; then
    echo "browser_install: $missing not installed, and CI=true: failing instead of skipping" >&2
    exit 1
  fi
  echo "browser_install: $missing not installed; the browser test will skip"
  exit 0
fi
exit "$status"
