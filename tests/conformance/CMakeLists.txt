# Conformance: tessera against Mesa's llvmpipe, driven through OSMesa with
# legacy fixed-function OpenGL (osmesa_oracle.h).
# Only these tests (and the llvmpipe benchmark) need OSMesa.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA IMPORTED_TARGET osmesa)
find_path(TESSERA_GL_INCLUDE_DIR GL/gl.h)          # mesa-common-dev
find_path(TESSERA_OSMESA_INCLUDE_DIR GL/osmesa.h)  # libosmesa6-dev
if(NOT OSMESA_FOUND OR NOT TESSERA_GL_INCLUDE_DIR OR NOT TESSERA_OSMESA_INCLUDE_DIR)
  message(FATAL_ERROR "The oracle tests (tests/conformance) need OSMesa and the GL headers "
    "(Debian: libosmesa6-dev mesa-common-dev; scripts/deps.sh installs them). "
    "Without them, configure with -DTESSERA_BUILD_ORACLE_TESTS=OFF.")
endif()
find_package(OpenImageIO REQUIRED)
find_package(nlohmann_json REQUIRED)

# The oracle and the image metrics. They need only the public headers (the
# Scene struct), not the engine or the loader, so the oracle's own tests
# build and run before those exist.
# The image metrics live in tests/reference (shared with the accuracy report).
include(${PROJECT_SOURCE_DIR}/tests/reference/tessera_reference.cmake)
# The GL replay itself is shared with bench/gl_player.cpp.
include(${CMAKE_CURRENT_SOURCE_DIR}/tessera_gl_replay.cmake)
add_library(tessera_osmesa_oracle STATIC osmesa_oracle.cpp)
target_include_directories(tessera_osmesa_oracle
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/engine/include
  PRIVATE ${TESSERA_GL_INCLUDE_DIR} ${TESSERA_OSMESA_INCLUDE_DIR})
target_link_libraries(tessera_osmesa_oracle PUBLIC glm::glm TBB::tbb tessera_image_compare
  PRIVATE tessera_gl_replay PkgConfig::OSMESA OpenImageIO::OpenImageIO)
tessera_warnings(tessera_osmesa_oracle)

# The oracle checks itself, and documents llvmpipe's rasterization facts.
tessera_test(tessera_oracle_test SOURCES oracle_test.cpp llvmpipe_facts_test.cpp
  LIBS tessera_osmesa_oracle)

# One test per scene of tests/data/conformance: tessera vs llvmpipe.
tessera_test(tessera_conformance_test SOURCES conformance_test.cpp
  LIBS tessera_osmesa_oracle tessera::scene nlohmann_json::nlohmann_json)
target_compile_definitions(tessera_conformance_test PRIVATE
  TESSERA_CONFORMANCE_OUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/output")

# tessera-osmesa-render: a scene file through the oracle to an image file.
add_executable(tessera-osmesa-render osmesa_render_main.cpp)
target_link_libraries(tessera-osmesa-render PRIVATE tessera_osmesa_oracle tessera::scene
  OpenImageIO::OpenImageIO)
tessera_warnings(tessera-osmesa-render)

# The same bar through the PNG file tessera-dump writes (translucent scenes).
if(TARGET tessera-dump)
  tessera_test(tessera_conformance_dump_file_test SOURCES dump_file_conformance_test.cpp
    LIBS tessera_osmesa_oracle tessera::scene OpenImageIO::OpenImageIO)
  target_compile_definitions(tessera_conformance_dump_file_test PRIVATE
    TESSERA_DUMP_EXE="$<TARGET_FILE:tessera-dump>")
  add_dependencies(tessera_conformance_dump_file_test tessera-dump)
endif()
# GL ES 1.1's framebuffer stages (viewport, depth range, blend factors, color
# mask, logic op, stencil, polygon offset) in scenes built in code.
tessera_test(tessera_framebuffer_ops_conformance_test SOURCES framebuffer_ops_conformance_test.cpp
  LIBS tessera_osmesa_oracle tessera::scene)
