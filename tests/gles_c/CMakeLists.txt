# The C harness (README.md): each test program, written once in C against
# the Khronos headers, is built against the system's libEGL/libGLESv1_CM
# (Mesa) and against tessera's, and compared: tessera-linked against Mesa,
# and the Mesa-linked binary run on tessera through LD_LIBRARY_PATH.
if(NOT TARGET tessera_EGL)
  return()
endif()
find_package(PkgConfig REQUIRED)
pkg_check_modules(SYSTEM_GLES IMPORTED_TARGET GLOBAL egl glesv1_cm)
if(NOT SYSTEM_GLES_FOUND)
  message(STATUS "tests/gles_c: no system libEGL/libGLESv1_CM (libegl-dev, libgles-dev): skipped")
  return()
endif()
enable_language(C)
find_package(Threads REQUIRED)
find_package(X11)
find_program(XVFB_RUN xvfb-run)

add_executable(gles_c_compare compare.cpp)
tessera_warnings(gles_c_compare)

add_library(gles_c_harness_mesa STATIC harness.c)
target_link_libraries(gles_c_harness_mesa PUBLIC PkgConfig::SYSTEM_GLES)
add_library(gles_c_harness_tessera STATIC harness.c)
target_link_libraries(gles_c_harness_tessera PUBLIC tessera_EGL tessera_GLESv1_CM)
foreach(harness gles_c_harness_mesa gles_c_harness_tessera)
  target_include_directories(${harness} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${harness} PUBLIC Threads::Threads m)
  tessera_warnings(${harness})
endforeach()

# gles_c_test(<name> [X11]): <name>.c as <name>_mesa and <name>_tessera, and
# the ctest cases gles_c.<name> (tessera-linked) and gles_c.<name>.dropin.
# X11: the test opens windows; it runs under xvfb-run, Mesa on its X11 platform.
function(gles_c_test name)
  cmake_parse_arguments(T "X11" "" "" ${ARGN})
  if(T_X11 AND (NOT X11_FOUND OR NOT XVFB_RUN))
    return()
  endif()
  foreach(impl mesa tessera)
    add_executable(${name}_${impl} ${name}.c)
    target_link_libraries(${name}_${impl} PRIVATE gles_c_harness_${impl})
    if(T_X11)
      target_link_libraries(${name}_${impl} PRIVATE X11::X11)
    endif()
    tessera_warnings(${name}_${impl})
  endforeach()
  set(common -DREFERENCE=$<TARGET_FILE:${name}_mesa> -DCOMPARE=$<TARGET_FILE:gles_c_compare>)
  if(T_X11)
    list(APPEND common -DXVFB_RUN=${XVFB_RUN})
  endif()
  add_test(NAME gles_c.${name}
    COMMAND ${CMAKE_COMMAND} ${common} -DACTUAL=$<TARGET_FILE:${name}_tessera>
            -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/runs/${name} -P ${CMAKE_CURRENT_SOURCE_DIR}/run_case.cmake)
  add_test(NAME gles_c.${name}.dropin
    COMMAND ${CMAKE_COMMAND} ${common} -DACTUAL=$<TARGET_FILE:${name}_mesa>
            -DACTUAL_LIBRARY_PATH=${TESSERA_PRIVATE_LIBDIR}
            -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/runs/${name}.dropin -P ${CMAKE_CURRENT_SOURCE_DIR}/run_case.cmake)
  set_tests_properties(gles_c.${name} gles_c.${name}.dropin PROPERTIES LABELS "gles_c" TIMEOUT 300)
endfunction()

gles_c_test(egl_configs)
gles_c_test(egl_surfaces_contexts)
gles_c_test(egl_threads)
gles_c_test(gl_frames)
gles_c_test(egl_x11_window X11)

# Tests of tessera's own choices, run on tessera only.
add_executable(egl_tessera_values egl_tessera_values.c)
target_link_libraries(egl_tessera_values PRIVATE gles_c_harness_tessera)
tessera_warnings(egl_tessera_values)
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/runs/egl_tessera_values)
add_test(NAME gles_c.egl_tessera_values
  COMMAND egl_tessera_values ${CMAKE_CURRENT_BINARY_DIR}/runs/egl_tessera_values)
set_tests_properties(gles_c.egl_tessera_values PROPERTIES LABELS "gles_c" TIMEOUT 120)
gles_c_test(gl_common_profile)
gles_c_test(gl_stencil)
