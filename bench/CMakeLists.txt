# Google Benchmark programs (throughput; never timing assertions).
find_package(benchmark REQUIRED)
add_executable(tessera_bench_frames frame_bench.cpp)
target_link_libraries(tessera_bench_frames PRIVATE tessera_scene benchmark::benchmark)
target_compile_definitions(tessera_bench_frames PRIVATE
  TESSERA_SCENES_DIR="${PROJECT_SOURCE_DIR}/apps/scenes" TESSERA_MODELS_DIR="${TESSERA_MODELS_DIR}")
tessera_warnings(tessera_bench_frames)
