#!/usr/bin/env bash
# Builds the benchmarks (Release), runs them and rewrites the performance
# table of README.md (between <!-- perf-table:begin --> and
# <!-- perf-table:end -->). A few minutes on 2 cores.
#   scripts/bench.sh [--no-readme]
# Build folder: $TESSERA_BENCH_BUILD (default build-bench/ in the repo);
# raw results (Google Benchmark JSON) go to its bench-results/ folder.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
readme=1
[ "${1:-}" = "--no-readme" ] && readme=0
"$root/scripts/deps.sh"
dir=${TESSERA_BENCH_BUILD:-$root/build-bench}
out="$dir/bench-results"
threads_list="1,2"

echo "=== tessera bench: building (Release) in $dir ==="
cmake -S "$root" -B "$dir" -DCMAKE_BUILD_TYPE=Release -DTESSERA_BUILD_BENCH=ON -DTESSERA_BUILD_TESTS=OFF \
  -DTESSERA_BUILD_APPS=OFF >/dev/null
cmake --build "$dir" -j"$(nproc)" --target tessera_bench_vertex tessera_bench_setup tessera_bench_fill \
  tessera_bench_frames tessera_bench_vs_llvmpipe
mkdir -p "$out"
rm -f "$out"/*.json*

run() {  # name, program, benchmark flags...
  local name=$1 program=$2
  shift 2
  echo "=== tessera bench: $name ==="
  "$dir/bench/$program" --benchmark_out="$out/$name.json" --benchmark_out_format=json "$@"
}

run vertex tessera_bench_vertex --benchmark_min_time=0.2
run setup tessera_bench_setup --benchmark_min_time=0.3
run fill tessera_bench_fill --benchmark_min_time=0.5
run frames tessera_bench_frames --benchmark_filter='^specialization/'
# One process per thread count (Mesa reads LP_NUM_THREADS once): the program
# re-executes itself and writes vs_llvmpipe.json.threads<N>.
run vs_llvmpipe tessera_bench_vs_llvmpipe --thread-list="$threads_list" --pairs=5
for f in "$out"/vs_llvmpipe.json.threads*; do mv "$f" "$out/vs_llvmpipe.${f##*.json.}.json"; done

echo "=== tessera bench: performance table ==="
if [ $readme -eq 1 ]; then
  python3 "$root/bench/perf_table.py" "$out" "$root/README.md"
else
  (cd "$root" && python3 "$root/bench/perf_table.py" "$out")
fi
