# An embedder's project against an installed tessera (package_test.cmake):
# find_package(tessera COMPONENTS ${COMPONENTS}) and one program of
# apps/examples per component, linked to tessera::<component> (LINKAGE
# shared) or tessera::<component>_static (LINKAGE static).
cmake_minimum_required(VERSION 3.22)
project(tessera_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(COMPONENTS engine scene gles1 CACHE STRING "Components to ask find_package for, one program each")
set(LINKAGE shared CACHE STRING "shared or static")
set(EXAMPLES_DIR "" CACHE PATH "tessera's apps/examples")

find_package(tessera 0.1 CONFIG REQUIRED COMPONENTS ${COMPONENTS})
set(suffix "")
if(LINKAGE STREQUAL "static")
  set(suffix _static)
elseif(NOT LINKAGE STREQUAL "shared")
  message(FATAL_ERROR "LINKAGE must be shared or static, not '${LINKAGE}'")
endif()
set(source_engine minimal.cpp)
set(source_scene scene_example.cpp)
set(source_gles1 gles1_example.cpp)
foreach(component IN LISTS COMPONENTS)
  add_executable(consumer-${component} ${EXAMPLES_DIR}/${source_${component}})
  target_link_libraries(consumer-${component} PRIVATE tessera::${component}${suffix})
endforeach()
