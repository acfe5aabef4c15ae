# libFuzzer targets (clang only): the scene loader on arbitrary JSON bytes,
# and the OBJ and PLY readers on arbitrary file bytes. They compile their own
# copy of engine/scene with coverage instrumentation (-fsanitize=fuzzer-no-link)
# so that libFuzzer sees the parsers' branches. Each ctest test fuzzes for a
# bounded time, starting from the committed corpus in tests/data/fuzz/<target>/
# (new inputs go to the build folder, never into the source tree).
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang" OR TESSERA_SANITIZE MATCHES "thread")
  return()
endif()
find_package(nlohmann_json REQUIRED)
find_package(tinyobjloader REQUIRED)
find_package(ZLIB REQUIRED)
# Texture files (engine/scene/texture_file.cpp): OpenImageIO::OpenImageIO is
# defined by cmake/TesseraOpenImageIO.cmake.

set(TESSERA_FUZZ_SECONDS 15 CACHE STRING "Seconds each fuzz test runs in ctest")
# address,undefined unless the whole build already has them (CI's ASan build).
set(fuzz_flags -fsanitize=fuzzer-no-link)
if(NOT TESSERA_SANITIZE MATCHES "address")
  list(APPEND fuzz_flags -fsanitize=address,undefined -fno-omit-frame-pointer)
endif()

file(GLOB scene_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/engine/scene/*.cpp)
add_library(tessera_fuzz_scene STATIC ${scene_sources})
target_compile_options(tessera_fuzz_scene PRIVATE ${fuzz_flags})
target_include_directories(tessera_fuzz_scene PUBLIC ${PROJECT_SOURCE_DIR}/engine/scene)
target_link_libraries(tessera_fuzz_scene PUBLIC tessera_engine nlohmann_json::nlohmann_json
  tinyobjloader::tinyobjloader ZLIB::ZLIB OpenImageIO::OpenImageIO)

function(tessera_fuzzer name corpus)
  add_executable(${name} ${ARGN})
  target_compile_options(${name} PRIVATE ${fuzz_flags})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer ${fuzz_flags})
  target_link_libraries(${name} PRIVATE tessera_fuzz_scene)
  tessera_warnings(${name})
  set(work ${CMAKE_CURRENT_BINARY_DIR}/corpus_${name})
  file(MAKE_DIRECTORY ${work})
  add_test(NAME ${name} COMMAND ${name} -max_total_time=${TESSERA_FUZZ_SECONDS} -timeout=10
    -rss_limit_mb=2560 -print_final_stats=1 -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/crash_${name}_
    ${work} ${PROJECT_SOURCE_DIR}/tests/data/fuzz/${corpus})
  set_tests_properties(${name} PROPERTIES LABELS fuzz TIMEOUT 300)
endfunction()

tessera_fuzzer(fuzz_scene_loader scene fuzz_scene_loader.cpp)
tessera_fuzzer(fuzz_obj_reader obj fuzz_mesh_readers.cpp)
target_compile_definitions(fuzz_obj_reader PRIVATE FUZZ_OBJ)
tessera_fuzzer(fuzz_ply_reader ply fuzz_mesh_readers.cpp)
target_compile_definitions(fuzz_ply_reader PRIVATE FUZZ_PLY)

# EGL call sequences (engine/egl/ compiled in with coverage, over the static
# GL ES facade).
if(TARGET tessera_EGL)
  find_package(X11)
  file(GLOB egl_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/engine/egl/*.cpp)
  add_executable(fuzz_egl fuzz_egl.cpp ${egl_sources})
  target_compile_options(fuzz_egl PRIVATE ${fuzz_flags})
  target_link_options(fuzz_egl PRIVATE -fsanitize=fuzzer ${fuzz_flags})
  target_compile_definitions(fuzz_egl PRIVATE EGL_NO_X11 TESSERA_VERSION="${PROJECT_VERSION}")
  target_include_directories(fuzz_egl PRIVATE ${PROJECT_SOURCE_DIR}/engine/egl)
  target_link_libraries(fuzz_egl PRIVATE tessera_gles1 ${CMAKE_DL_LIBS})
  if(X11_FOUND)
    target_compile_definitions(fuzz_egl PRIVATE TESSERA_EGL_X11)
    target_link_libraries(fuzz_egl PRIVATE X11::X11)
  endif()
  tessera_warnings(fuzz_egl)
  set(work ${CMAKE_CURRENT_BINARY_DIR}/corpus_fuzz_egl)
  file(MAKE_DIRECTORY ${work})
  add_test(NAME fuzz_egl COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY $<TARGET_FILE:fuzz_egl>
    -max_total_time=${TESSERA_FUZZ_SECONDS} -timeout=10 -rss_limit_mb=2560 -print_final_stats=1
    -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/crash_fuzz_egl_ ${work})
  set_tests_properties(fuzz_egl PROPERTIES LABELS fuzz TIMEOUT 300)
endif()
