# ctest driver of one public program (CMakeLists.txt): runs it under Xvfb on
# Mesa, then the binary under test, with the capture shim, and compares
# their frames.
#   -DXVFB_RUN= -DSHIM= -DFRAMES= -DREFERENCE= -DACTUAL= [-DACTUAL_LIBRARY_PATH=] -DCOMPARE= -DWORK_DIR=
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR}/mesa ${WORK_DIR}/tessera)

function(run_under_xvfb program out_dir)
  execute_process(
    COMMAND ${XVFB_RUN} -a -s "-screen 0 640x480x24"
            ${CMAKE_COMMAND} -E env LD_PRELOAD=${SHIM} CAPTURE_DIR=${out_dir} CAPTURE_FRAMES=${FRAMES} ${ARGN}
            ${program}
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 120)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${program} failed (${rc}):\n${out}\n${err}")
  endif()
  file(WRITE ${out_dir}/stdout.txt "${out}")
endfunction()

# Mesa keeps allocations for the process's life (its drivers are unloaded
# with them): in the ASan build, leak checks are for tessera's runs only.
run_under_xvfb(${REFERENCE} ${WORK_DIR}/mesa LIBGL_ALWAYS_SOFTWARE=1 "ASAN_OPTIONS=$ENV{ASAN_OPTIONS}:detect_leaks=0")
if(ACTUAL_LIBRARY_PATH)
  run_under_xvfb(${ACTUAL} ${WORK_DIR}/tessera LD_LIBRARY_PATH=${ACTUAL_LIBRARY_PATH})
else()
  run_under_xvfb(${ACTUAL} ${WORK_DIR}/tessera)
endif()
file(TOUCH ${WORK_DIR}/mesa/values.txt ${WORK_DIR}/tessera/values.txt)
execute_process(COMMAND ${COMPARE} ${WORK_DIR}/mesa ${WORK_DIR}/tessera RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "tessera's frames differ from Mesa's")
endif()
