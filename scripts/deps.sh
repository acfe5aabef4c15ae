#!/usr/bin/env bash
# Installs the Debian 12 packages tessera builds and tests with, if missing.
set -euo pipefail
# Every package that the builds of scripts/test.sh, the docs and the oracles
# need beyond a fresh Debian 12 image (apt brings their dependencies). Some are
# in that image already; they are named so that a smaller image works too.
packages=(
  # build: compilers (g++, clang with its sanitizer and libFuzzer runtimes)
  build-essential cmake pkg-config clang libclang-rt-14-dev
  # libraries
  libglm-dev libtbb-dev libopenimageio-dev nlohmann-json3-dev libtinyobjloader-dev zlib1g-dev
  openimageio-tools  # libopenimageio-dev's CMake package names its tools: configure fails without them
  # tests, benchmarks, API reference
  libgtest-dev libbenchmark-dev doxygen
  # scripts/tbb-tsan.sh: apt-get source of onetbb (verified with gpgv), unpacked with tar
  apt gpgv tar gzip xz-utils
  # oracles: Mesa's llvmpipe through OSMesa (legacy GL), and through EGL/GL ES on an X server
  libosmesa6-dev mesa-common-dev
  libgles-dev libegl-dev libgles1 libegl-mesa0 libgl1-mesa-dri libx11-dev xvfb xauth
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
echo "tessera: installing ${missing[*]}" >&2
sudo_cmd=()
[ "$(id -u)" -ne 0 ] && sudo_cmd=(sudo)
"${sudo_cmd[@]}" apt-get update -qq
DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
