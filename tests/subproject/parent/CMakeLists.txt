# A parent project that embeds tessera from its source tree, as with
# add_subdirectory or FetchContent, and uses the engine.
cmake_minimum_required(VERSION 3.22)
project(tessera_parent LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(TESSERA_SOURCE_DIR "" CACHE PATH "tessera's source tree")
add_subdirectory(${TESSERA_SOURCE_DIR} tessera)
add_executable(parent_app ${TESSERA_SOURCE_DIR}/apps/examples/minimal.cpp)
target_link_libraries(parent_app PRIVATE tessera::engine)
