# Google Benchmark programs (throughput; never timing assertions).
# scripts/bench.sh builds them all, runs them and rewrites README's
# performance table.
find_package(benchmark REQUIRED)

function(tessera_bench name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE tessera_scene benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE
    TESSERA_SCENES_DIR="${PROJECT_SOURCE_DIR}/apps/scenes" TESSERA_MODELS_DIR="${TESSERA_MODELS_DIR}")
  tessera_warnings(${name})
endfunction()

# End-to-end frames (example and standard scenes, per ISA; specialized vs generic kernels).
tessera_bench(tessera_bench_frames frame_bench.cpp)
# Fill rate through the public API.
tessera_bench(tessera_bench_fill fill_bench.cpp)
# Vertex shading and setup/binning through the internal stage APIs.
tessera_bench(tessera_bench_vertex vertex_bench.cpp)
target_link_libraries(tessera_bench_vertex PRIVATE tessera_engine_internal)
tessera_bench(tessera_bench_setup setup_bench.cpp)
target_link_libraries(tessera_bench_setup PRIVATE tessera_engine_internal)
# Its vertices, grid and chunked setup are the raster tests' (tests/support, header-only).
target_include_directories(tessera_bench_setup PRIVATE ${PROJECT_SOURCE_DIR}/tests)

# tessera and Mesa's llvmpipe (OSMesa) on the same scenes and thread counts.
# The GL state replay is the conformance oracle's library (defined here too
# when the tests are not built).
include(${PROJECT_SOURCE_DIR}/tests/conformance/tessera_gl_replay.cmake)
if(TARGET tessera_gl_replay)
  tessera_bench(tessera_bench_vs_llvmpipe llvmpipe_compare.cpp gl_player.cpp)
  target_link_libraries(tessera_bench_vs_llvmpipe PRIVATE tessera_gl_replay)
else()
  message(STATUS "OSMesa not found: tessera_bench_vs_llvmpipe is not built")
endif()
