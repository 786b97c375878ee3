#!/usr/bin/env bash
# The project's set-up script: installs the Debian 12 packages slerpviz needs, skipping those that
# are there. Idempotent; runs apt-get as root or through sudo. Used by ./run.sh, ./test.sh and CI.
set -euo pipefail

packages=(
  build-essential cmake pkg-config git
  dpkg-dev file
  libglm-dev libglfw3-dev libimgui-dev python3-glad
  libgl-dev libegl-dev libegl-mesa0 libgl1-mesa-dri libosmesa6-dev
  libstb-dev libdeflate-dev nlohmann-json3-dev libcli11-dev libtinyobjloader-dev libtinygltf-dev
  libfontconfig-dev fonts-dejavu-core
  libgtest-dev libbenchmark-dev python3 python3-jsonschema
  xvfb xauth ffmpeg
  libx11-dev libxtst-dev
)
# hardening: the fuzzers (clang) and lintian for the Debian package test (label install).
case " ${SLERPVIZ_DEPS_EXTRA:-} " in *" hardening "*) packages+=(clang libclang-rt-14-dev lintian) ;; esac
# The web build and its browser test (./run.sh --web, label "web"): Debian's emscripten and
# chromium; node and npm fetch puppeteer-core (no browser download). dpkg-dev: apt-get source.
case " ${SLERPVIZ_DEPS_EXTRA:-} " in *" web "*)
  packages+=(emscripten chromium)
  command -v node >/dev/null || packages+=(nodejs)
  command -v npm >/dev/null || packages+=(npm) ;;
esac

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "slerpviz set-up: installing ${missing[*]}"
if [ "$(id -u)" -eq 0 ]; then
  sudo=()
elif command -v sudo >/dev/null; then
  sudo=(sudo)
else
  echo "slerpviz set-up: need root or sudo to install: ${missing[*]}" >&2
  exit 1
fi
export DEBIAN_FRONTEND=noninteractive
"${sudo[@]}" apt-get update -qq
"${sudo[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
