#!/usr/bin/env bash
# Builds oneTBB with ThreadSanitizer from Debian's own source package (the
# same version as libtbb-dev) into PREFIX, and prints PREFIX.
#
# Why: TSan only sees the synchronization of instrumented code. With Debian's
# uninstrumented libtbb, every hand-off between the task scheduler's threads is
# invisible and TSan reports false races in any parallel_for body.
#   scripts/tbb-tsan.sh PREFIX
set -euo pipefail
prefix=$1
if [ -f "$prefix/lib/cmake/TBB/TBBConfig.cmake" ]; then echo "$prefix"; exit 0; fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/lists/partial"
# deb-src entries for the machine's own apt sources (its mirror, suites, keys).
"$(dirname "$0")/deb-src-sources.sh" "$work/parts"
apt_opts=(-o Dir::Etc::SourceList=/dev/null -o "Dir::Etc::SourceParts=$work/parts" -o "Dir::State::Lists=$work/lists")
apt-get "${apt_opts[@]}" update -qq >&2
version=$(dpkg-query -W -f='${source:Version}' libtbb-dev)
(cd "$work" && apt-get "${apt_opts[@]}" source --download-only "onetbb=$version" >&2)
tar -xf "$work"/onetbb_*.orig.tar.* -C "$work"
src=$(find "$work" -maxdepth 1 -type d -name 'oneTBB-*' | head -n 1)
cmake -S "$src" -B "$work/build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_C_COMPILER=clang -DTBB_SANITIZE=thread -DTBB_TEST=OFF -DTBB_EXAMPLES=OFF -DTBB_STRICT=OFF \
  -DCMAKE_INSTALL_PREFIX="$prefix" >&2
cmake --build "$work/build" -j"$(nproc)" >&2
cmake --install "$work/build" >&2
echo "$prefix"
