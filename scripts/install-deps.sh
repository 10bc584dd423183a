#!/usr/bin/env bash
# Installs everything the project needs from Debian 12's archive. Idempotent: packages already
# present are left as they are. Runs as root, or through sudo when started by another user.
set -euo pipefail

packages=(
  cmake g++ ninja-build pkg-config          # build
  freeglut3-dev                             # the interactive window
  libglew-dev                               # GL capability check in the window
  libimgui-dev                              # the window's panel: Dear ImGui, its backends' sources
  libegl-dev libegl-mesa0 libgl1-mesa-dri   # headless rendering with EGL (the engine's --headless)
  libosmesa6-dev                            # headless rendering with OSMesa (the test suite)
  libtinyxml2-dev                           # scene files
  libglm-dev                                # vector and matrix maths
  libstb-dev                                # PNG/JPEG reading
  libgtest-dev                              # tests
  xvfb xauth xdotool                        # driving the real window in tests
  clang libclang-rt-14-dev                  # libFuzzer targets (scripts/fuzz.sh)
  time                                      # /usr/bin/time -v: peak memory in bench/
  nlohmann-json3-dev                        # glTF JSON (export and import)
  libtinygltf-dev                           # reading glTF models (<model file="x.glb">)
  libassimp-dev                             # reading PLY, STL and OBJ-with-materials models
  ffmpeg                                    # videos (engine --output NAME.mp4); test_3_1.mp4's frames (report/)
  libfmt-dev                                # Dragonbox: shortest float text in model files
  libspng-dev                               # fast PNG writing (headless frames, screenshots)
  chromium                                  # the browser test of the web viewer (tests/browser)
  emscripten                                # the web page's scene module (web/wasm, scripts/build-wasm.sh)
  dpkg-dev                                  # apt-get source: tinyxml2's source for that module
)
# node and npm run the Khronos glTF-Validator in the tests (tests/gltf_validator), install three.js
# for the web viewer (web/, scripts/serve-web.sh) and drive Chromium in the browser test. A node
# already installed (from any source, which may bundle its own npm) is kept.
if ! command -v node >/dev/null || ! command -v npm >/dev/null; then
  packages+=(nodejs npm)
fi

# The scene module compiles tinyxml2 from Debian's source package (scripts/fetch-web-sources.sh):
# apt needs a deb-src entry, made from the deb entries of the deb822 sources file when none exists.
deb822=/etc/apt/sources.list.d/debian.sources
deb_src=/etc/apt/sources.list.d/cg-deb-src.sources
needs_update=0
if ! grep -rqsE '^(Types:.*deb-src|deb-src )' /etc/apt/sources.list /etc/apt/sources.list.d/ && [ -f "$deb822" ]; then
  echo "install-deps: adding a deb-src entry ($deb_src)"
  sed 's/^Types: deb$/Types: deb-src/' "$deb822" | { if [ "$(id -u)" -eq 0 ]; then cat >"$deb_src"; else sudo tee "$deb_src" >/dev/null; fi; }
  needs_update=1
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]} == 0)); then
  echo "install-deps: all ${#packages[@]} packages already installed"
  if ((needs_update)); then
    if [ "$(id -u)" -eq 0 ]; then apt-get update -qq; else sudo apt-get update -qq; fi
  fi
  exit 0
fi

as_root=()
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "install-deps: not root and no sudo; install: ${missing[*]}" >&2; exit 1; }
  as_root=(sudo)
fi
echo "install-deps: installing ${missing[*]}"
"${as_root[@]}" apt-get update -qq
DEBIAN_FRONTEND=noninteractive "${as_root[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
