#!/usr/bin/env bash
# The browser test's fixture: the web viewer (web/, with three.js) into BUILD/web and the
# Chromium driver (tests/browser, with puppeteer-core) into BUILD/browser-driver, each by
# scripts/npm-ci.sh from its lock file. Where node or npm is missing it installs nothing, says so,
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
