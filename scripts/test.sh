#!/usr/bin/env bash
# Fresh machine to green tests: installs what is missing, then builds and runs
# the whole suite through ctest in three builds:
#   1. Release (the shipped configuration),
#   2. ASan + UBSan (every test),
#   3. TSan (the threading tests: label "threads").
#   scripts/test.sh [--quick]   --quick: the Release build only.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
quick=0
[ "${1:-}" = "--quick" ] && quick=1
"$root/scripts/deps.sh"
jobs=$(nproc)

build_and_test() {  # name, ctest args, cmake args...
  local name=$1 ctest_args=$2
  shift 2
  local dir="$root/build-tests/$name"
  echo "=== tessera tests: $name ==="
  cmake -S "$root" -B "$dir" -DTESSERA_BUILD_BENCH=ON -DTESSERA_WERROR=ON "$@" >/dev/null
  cmake --build "$dir" -j"$jobs"
  # shellcheck disable=SC2086
  (cd "$dir" && ctest --output-on-failure -j"$jobs" $ctest_args)
}

build_and_test release "" -DCMAKE_BUILD_TYPE=Release
# The API reference builds from the headers (Doxygen).
cmake --build "$root/build-tests/release" --target tessera_docs >/dev/null
test -f "$root/build-tests/release/docs/html/classtessera_1_1Device.html"
echo "tessera: API reference built (build-tests/release/docs/html)"
if [ $quick -eq 0 ]; then
  export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
  export LSAN_OPTIONS=suppressions=$root/tests/lsan.supp:print_suppressions=0
  build_and_test asan-ubsan "" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
    -DTESSERA_SANITIZE=address,undefined -DTESSERA_BUILD_BENCH=OFF
  export TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1
  tbb_tsan=$("$root/scripts/tbb-tsan.sh" "$root/build-tests/tbb-tsan")
  build_and_test tsan "-L threads" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
    -DTESSERA_SANITIZE=thread -DTESSERA_BUILD_BENCH=OFF -DTESSERA_BUILD_APPS=OFF \
    -DTBB_DIR="$tbb_tsan/lib/cmake/TBB" -DCMAKE_BUILD_RPATH="$tbb_tsan/lib"
fi
echo "tessera: all test builds passed"
