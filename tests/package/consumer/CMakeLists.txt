# An embedder's project against an installed tessera (package_test.cmake):
# find_package(tessera COMPONENTS ${COMPONENTS}) and one program of
# apps/examples per component, linked to tessera::<component> (LINKAGE
# shared) or tessera::<component>_static (LINKAGE static); component egl
# (shared only): egl_consumer.c on tessera::EGL and tessera::GLESv1_CM.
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
  if(component STREQUAL "egl")
    # The standard ABI (shared only): a C program on tessera::EGL and tessera::GLESv1_CM.
    enable_language(C)
    add_executable(consumer-egl ${CMAKE_CURRENT_SOURCE_DIR}/egl_consumer.c)
    target_link_libraries(consumer-egl PRIVATE tessera::EGL tessera::GLESv1_CM)
    continue()
  endif()
  add_executable(consumer-${component} ${EXAMPLES_DIR}/${source_${component}})
  target_link_libraries(consumer-${component} PRIVATE tessera::${component}${suffix})
endforeach()
