#!/usr/bin/env bash
# Fresh machine to picture: installs what is missing, builds tessera-dump and
# renders a scene (default: apps/scenes/default.json) to an image.
#   scripts/render.sh [SCENE.json] [OUT.png] [tessera-dump options...]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
scene=${1:-$root/apps/scenes/default.json}
out=${2:-$root/out/default.png}
shift $(( $# > 2 ? 2 : $# ))
"$root/scripts/deps.sh"
cmake -S "$root" -B "$root/build" -DCMAKE_BUILD_TYPE=Release -DTESSERA_BUILD_TESTS=OFF -DTESSERA_BUILD_BENCH=OFF >/dev/null
cmake --build "$root/build" -j"$(nproc)" --target tessera-dump
mkdir -p "$(dirname "$out")"
"$root/build/apps/dump/tessera-dump" "$scene" -o "$out" "$@"
echo "wrote $out"
