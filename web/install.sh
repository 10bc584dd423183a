#!/usr/bin/env bash
# Installs the web viewer into DEST: the page's files and three.js from the lock file (npm ci,
# through scripts/npm-ci.sh; again only when the lock changes). DEST is then a folder to serve
# (node DEST/serve.mjs DEST). Exit status as scripts/npm-ci.sh's (3: node or npm is missing).
#   web/install.sh DEST
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
exec "$here/../scripts/npm-ci.sh" "$here" "${1:?usage: web/install.sh DEST}" index.html style.css serve.mjs src
