#!/usr/bin/env bash
# The browser test's fixture: the web viewer (web/, with three.js) into BUILD/web and the
# Chromium driver (tests/browser, with puppeteer-core) into BUILD/browser-driver, each by
# scripts/npm-ci.sh from its lock file. Where node or npm is missing it installs nothing, says so,
# and succeeds: the browser test then skips, saying why.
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
  echo "browser_install: node or npm is not installed; the browser test will skip"
  exit 0
fi
exit "$status"
