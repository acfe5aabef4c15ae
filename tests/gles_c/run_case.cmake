# ctest driver of one C harness test (README.md): runs the Mesa-linked
# binary on Mesa (the reference), then the binary under test, and compares.
#   -DREFERENCE=<binary linked against the system's libEGL/libGLESv1_CM>
#   -DACTUAL=<binary to compare> [-DACTUAL_LIBRARY_PATH=<dir for LD_LIBRARY_PATH>]
#   -DCOMPARE=<gles_c_compare> -DWORK_DIR=<scratch folder>
#   [-DXVFB_RUN=<xvfb-run>: the test opens X windows; each run gets its own Xvfb]
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR}/mesa ${WORK_DIR}/tessera)

# Mesa: llvmpipe; no window system, or Xvfb.
set(wrapper)
set(platform EGL_PLATFORM=surfaceless)
if(XVFB_RUN)
  set(wrapper ${XVFB_RUN} -a -s "-screen 0 640x480x24")
  set(platform EGL_PLATFORM=x11)
endif()
# Mesa keeps allocations for the process's life (its drivers are unloaded
# with them): in the ASan build, leak checks are for tessera's runs only.
execute_process(COMMAND ${wrapper} ${CMAKE_COMMAND} -E env ${platform} LIBGL_ALWAYS_SOFTWARE=1
                        "ASAN_OPTIONS=$ENV{ASAN_OPTIONS}:detect_leaks=0"
                        ${REFERENCE} ${WORK_DIR}/mesa RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the reference run on Mesa failed (${rc})")
endif()

set(env)
if(ACTUAL_LIBRARY_PATH)
  set(env LD_LIBRARY_PATH=${ACTUAL_LIBRARY_PATH})
endif()
execute_process(COMMAND ${wrapper} ${CMAKE_COMMAND} -E env ${env} ${ACTUAL} ${WORK_DIR}/tessera RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the run on tessera failed (${rc})")
endif()

execute_process(COMMAND ${COMPARE} ${WORK_DIR}/mesa ${WORK_DIR}/tessera RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "tessera's results differ from Mesa's")
endif()
