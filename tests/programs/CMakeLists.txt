# Public GL ES 1.x programs, built from their own sources with no edits
# (mesa-demos/README.md), against the system's libraries (Mesa) and against
# tessera's, and run under Xvfb: their windows' frames are compared (the
# capture shim reads each frame back from the X server after eglSwapBuffers).
if(NOT TARGET tessera_EGL OR NOT TARGET gles_c_compare)
  return()
endif()
enable_language(C)
find_package(X11)
find_program(XVFB_RUN xvfb-run)
if(NOT X11_FOUND OR NOT XVFB_RUN)
  message(STATUS "tests/programs: needs libX11 and xvfb-run: skipped")
  return()
endif()

add_library(capture_shim MODULE capture_shim.c)
target_link_libraries(capture_shim PRIVATE X11::X11 ${CMAKE_DL_LIBS})
tessera_warnings(capture_shim)

set(demos ${CMAKE_CURRENT_SOURCE_DIR}/mesa-demos)
foreach(impl mesa tessera)
  add_library(eglut_${impl} STATIC ${demos}/eglut/eglut.c ${demos}/eglut/wsi/wsi.c ${demos}/eglut/wsi/x11.c)
  target_compile_definitions(eglut_${impl} PRIVATE X11_SUPPORT)
  target_include_directories(eglut_${impl} PUBLIC ${demos}/eglut)
  target_link_libraries(eglut_${impl} PUBLIC X11::X11 m)
endforeach()
target_link_libraries(eglut_mesa PUBLIC PkgConfig::SYSTEM_GLES)
target_link_libraries(eglut_tessera PUBLIC tessera_EGL tessera_GLESv1_CM)

# mesa_demo(<name> FRAMES <n> [XLIB]): opengles1/<name>.c as
# demo_<name>_mesa and demo_<name>_tessera; ctest cases demo.<name> and
# demo.<name>.dropin compare the first n frames with Mesa's (FRAMES 0: the
# program ends by itself; both runs must succeed). XLIB: the program uses
# Xlib directly instead of eglut.
function(mesa_demo name)
  cmake_parse_arguments(D "XLIB" "FRAMES" "" ${ARGN})
  foreach(impl mesa tessera)
    add_executable(demo_${name}_${impl} ${demos}/opengles1/${name}.c)
    if(D_XLIB)
      target_link_libraries(demo_${name}_${impl} PRIVATE X11::X11 m)
    else()
      target_link_libraries(demo_${name}_${impl} PRIVATE eglut_${impl})
    endif()
  endforeach()
  if(D_XLIB)
    target_link_libraries(demo_${name}_mesa PRIVATE PkgConfig::SYSTEM_GLES)
    target_link_libraries(demo_${name}_tessera PRIVATE tessera_EGL tessera_GLESv1_CM)
  endif()
  set(common -DXVFB_RUN=${XVFB_RUN} -DSHIM=$<TARGET_FILE:capture_shim> -DFRAMES=${D_FRAMES}
      -DREFERENCE=$<TARGET_FILE:demo_${name}_mesa> -DCOMPARE=$<TARGET_FILE:gles_c_compare>)
  add_test(NAME demo.${name}
    COMMAND ${CMAKE_COMMAND} ${common} -DACTUAL=$<TARGET_FILE:demo_${name}_tessera>
            -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/runs/${name} -P ${CMAKE_CURRENT_SOURCE_DIR}/run_program.cmake)
  add_test(NAME demo.${name}.dropin
    COMMAND ${CMAKE_COMMAND} ${common} -DACTUAL=$<TARGET_FILE:demo_${name}_mesa>
            -DACTUAL_LIBRARY_PATH=${TESSERA_PRIVATE_LIBDIR}
            -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/runs/${name}.dropin -P ${CMAKE_CURRENT_SOURCE_DIR}/run_program.cmake)
  set_tests_properties(demo.${name} demo.${name}.dropin PROPERTIES LABELS "programs" TIMEOUT 300)
endfunction()

mesa_demo(clear FRAMES 1)
mesa_demo(tri FRAMES 1)
mesa_demo(torus FRAMES 4)
mesa_demo(gears FRAMES 4)
mesa_demo(drawtex FRAMES 1)
mesa_demo(es1_info FRAMES 0 XLIB)
mesa_demo(two_win FRAMES 2 XLIB)

# Not tested yet:
# - pbuffer.c: its window frame (a lit torus with specular highlights) is
#   15% of pixels off (tessera's specular term differs from Mesa's; the same
#   difference as tests/gles_c/gl_frames.c's sphere without its specular);
# - bindtex.c and render_tex.c: eglBindTexImage (no config binds to textures);
# - msaa.c: multisampled configs; texture_from_pixmap.c: pixmap surfaces;
#   eglfbdev.c: a Linux framebuffer device.
