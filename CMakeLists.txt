cmake_minimum_required(VERSION 3.22)
project(tessera VERSION 0.1.0 LANGUAGES CXX)

# Release by default: tessera is a renderer, its users want speed. (Inside a
# parent project, the parent's build type stands.)
if(PROJECT_IS_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Tests, benchmarks and tools are tessera's own: a parent project that adds
# tessera (add_subdirectory, FetchContent) gets only the libraries, and needs
# neither GoogleTest, Google Benchmark nor OSMesa (the oracle's).
option(TESSERA_BUILD_TESTS "Build the GoogleTest suite (needs OSMesa for the oracle tests)" ${PROJECT_IS_TOP_LEVEL})
option(TESSERA_BUILD_ORACLE_TESTS "Build the tests against Mesa's llvmpipe (tests/conformance: needs OSMesa)" ON)
option(TESSERA_BUILD_BENCH "Build the Google Benchmark programs" ${PROJECT_IS_TOP_LEVEL})
option(TESSERA_BUILD_APPS "Build the command-line tools" ${PROJECT_IS_TOP_LEVEL})
option(TESSERA_BUILD_SHARED "Also build shared libraries (libtessera.so, libtessera_scene.so)" ON)
option(TESSERA_WERROR "Treat warnings as errors" OFF)
set(TESSERA_SANITIZE "" CACHE STRING "Sanitizers to build with: '', 'address,undefined' or 'thread'")
set(TESSERA_MODELS_DIR "${CMAKE_CURRENT_SOURCE_DIR}/models" CACHE PATH
    "Folder of the test meshes (bunny, igea, spot, ...): models/ of the repository")
# Build folders configured before the repository carried models/ cached the
# old default, a folder beside the clone: move them to models/.
if(TESSERA_MODELS_DIR STREQUAL "${CMAKE_CURRENT_SOURCE_DIR}/../shared/models")
  set_property(CACHE TESSERA_MODELS_DIR PROPERTY VALUE "${CMAKE_CURRENT_SOURCE_DIR}/models")
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(TesseraWarnings)
include(TesseraIsa)
include(TesseraLibrary)

if(TESSERA_SANITIZE)
  add_compile_options(-fsanitize=${TESSERA_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${TESSERA_SANITIZE})
  # The C test programs (tests/gles_c, tests/programs) link tessera's C++
  # libraries: clang's C driver would leave out the sanitizers' C++ runtime.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    add_link_options("$<$<LINK_LANGUAGE:C>:-fsanitize-link-c++-runtime>" "$<$<LINK_LANGUAGE:C>:-lstdc++>")
  endif()
endif()

find_package(glm REQUIRED)
find_package(TBB REQUIRED)
find_package(Threads REQUIRED)
include(TesseraOpenImageIO)  # the scene loader reads texture images

add_subdirectory(simd)
add_subdirectory(engine)
add_subdirectory(engine/scene)
add_subdirectory(engine/gles1)
add_subdirectory(engine/egl)
include(TesseraInstall)
include(TesseraDocs)

if(TESSERA_BUILD_APPS)
  add_subdirectory(apps)
endif()

if(TESSERA_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(TESSERA_BUILD_BENCH)
  add_subdirectory(bench)
endif()
