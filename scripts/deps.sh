#!/usr/bin/env bash
# Installs the Debian 12 packages tessera builds and tests with, if missing.
set -euo pipefail
packages=(
  build-essential cmake pkg-config clang libclang-rt-14-dev
  libglm-dev libtbb-dev libopenimageio-dev nlohmann-json3-dev libtinyobjloader-dev
  libgtest-dev libbenchmark-dev zlib1g-dev libosmesa6-dev mesa-common-dev doxygen
  openimageio-tools  # libopenimageio-dev's CMake package names its tools: configure fails without them
  libgles-dev  # the Khronos GLES/gl.h and GLES/glext.h that tessera/gles1.h includes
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
