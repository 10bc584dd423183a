#!/usr/bin/env bash
# Fetches the source of the libraries the web page's scene module compiles that are not
# header-only (tinyxml2), from Debian's source packages, into DIR (the build folder's
# web-sources/; never committed). Needs a deb-src entry in apt's sources (scripts/install-deps.sh
# adds one) and dpkg-dev. Does nothing when DIR already holds them. Prints the tinyxml2 folder.
#   scripts/fetch-web-sources.sh DIR
set -euo pipefail
dir=${1:?usage: scripts/fetch-web-sources.sh DIR}
mkdir -p "$dir"
found() { find "$dir" -maxdepth 2 -name tinyxml2.cpp -printf '%h\n' | head -n 1; }
if [ -z "$(found)" ]; then
  command -v dpkg-source >/dev/null || { echo "fetch-web-sources: dpkg-source is missing (apt-get install dpkg-dev)" >&2; exit 1; }
  # apt-get source unpacks into the working directory; a failed fetch leaves nothing behind.
  scratch=$(mktemp -d "$dir/.fetch.XXXXXX")
  trap 'rm -rf "$scratch"' EXIT
  if ! (cd "$scratch" && apt-get source -qq tinyxml2 >/dev/null 2>"$scratch.err"); then
    echo "fetch-web-sources: apt-get source tinyxml2 failed (is there a deb-src entry? scripts/install-deps.sh adds one):" >&2
    cat "$scratch.err" >&2
    rm -f "$scratch.err"
    exit 1
  fi
  rm -f "$scratch.err"
  src=$(find "$scratch" -maxdepth 2 -name tinyxml2.cpp -printf '%h\n' | head -n 1)
  [ -n "$src" ] || { echo "fetch-web-sources: no tinyxml2.cpp in Debian's tinyxml2 source" >&2; exit 1; }
  mv "$src" "$dir/"
fi
found
