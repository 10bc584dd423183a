#!/usr/bin/env bash
# Installs the npm packages pinned by a folder's package-lock.json into DEST with `npm ci`: once,
# and again whenever the lock file changes (the last installed lock is kept as a stamp). Copies
# the folder's package.json and lock, and the files or folders named after DEST (relative to
# SRC), into DEST first, so DEST holds a working copy of SRC that the source tree never sees.
#   scripts/npm-ci.sh SRC DEST [FILE_OR_FOLDER ...]
# Exit status: 0 installed (or already so), 1 npm failed, 2 bad arguments, 3 node or npm is not
# installed (scripts/install-deps.sh installs both).
set -euo pipefail
if (($# < 2)); then
  echo "usage: scripts/npm-ci.sh SRC DEST [FILE_OR_FOLDER ...]" >&2
  exit 2
fi
src=$1 dest=$2
shift 2
for f in package.json package-lock.json "$@"; do
  [ -e "$src/$f" ] || { echo "npm-ci: $src/$f does not exist" >&2; exit 2; }
done
if ! command -v node >/dev/null || ! command -v npm >/dev/null; then
  echo "npm-ci: node or npm is not installed (scripts/install-deps.sh installs them)" >&2
  exit 3
fi
mkdir -p "$dest"
cp "$src/package.json" "$src/package-lock.json" "$dest/"
for f in "$@"; do
  rm -rf "${dest:?}/$f"
  mkdir -p "$dest/$(dirname "$f")"
  cp -R "$src/$f" "$dest/$f"
done
stamp=$dest/installed-lock.json
if [ -d "$dest/node_modules" ] && [ -f "$stamp" ] && cmp -s "$stamp" "$src/package-lock.json"; then
  exit 0
fi
rm -f "$stamp"
if ! (cd "$dest" && npm ci --no-audit --no-fund --loglevel=error); then
  echo "npm-ci: npm ci failed in $dest" >&2
  exit 1
fi
cp "$src/package-lock.json" "$stamp"
