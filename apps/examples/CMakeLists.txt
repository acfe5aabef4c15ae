# Embedding examples. Built in-tree as part of tessera, and also as a separate
# project against an installed tessera (find_package), which is how the
# install test (tests/package) checks the package.
cmake_minimum_required(VERSION 3.22)
project(tessera_examples LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
if(PROJECT_IS_TOP_LEVEL)
  find_package(tessera 0.1 CONFIG REQUIRED)
endif()
add_executable(tessera-example-minimal minimal.cpp)
target_link_libraries(tessera-example-minimal PRIVATE tessera::engine)
add_executable(tessera-example-gles1 gles1_example.cpp)
target_link_libraries(tessera-example-gles1 PRIVATE tessera::gles1)
add_executable(tessera-example-scene scene_example.cpp)
target_link_libraries(tessera-example-scene PRIVATE tessera::scene)
