# Run by ctest (see CMakeLists.txt). Fails with a message naming the step.
function(run step)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${step} failed (${rc}):\n${out}\n${err}")
  endif()
  set(run_output "${out}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)
run("install" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})

# 1. A separate CMake project finds the package.
run("configure examples" ${CMAKE_COMMAND} -S ${EXAMPLES_DIR} -B ${WORK_DIR}/examples
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_CXX_COMPILER=${CXX} -DCMAKE_BUILD_TYPE=Release)
run("build examples" ${CMAKE_COMMAND} --build ${WORK_DIR}/examples -j2)
foreach(example minimal gles1)
  set(image ${WORK_DIR}/${example}.ppm)
  run("run tessera-example-${example}" ${WORK_DIR}/examples/tessera-example-${example} ${image})
  file(SIZE ${image} size)
  if(size LESS 1000)
    message(FATAL_ERROR "tessera-example-${example} wrote only ${size} bytes")
  endif()
endforeach()

# 2. pkg-config.
find_program(PKG_CONFIG pkg-config REQUIRED)
set(ENV{PKG_CONFIG_PATH} ${prefix}/lib/pkgconfig:${prefix}/lib/x86_64-linux-gnu/pkgconfig)
run("pkg-config" ${PKG_CONFIG} --cflags --libs tessera)
separate_arguments(flags UNIX_COMMAND "${run_output}")
run("compile with pkg-config flags" ${CXX} -std=c++20 ${EXAMPLES_DIR}/minimal.cpp ${flags}
    -Wl,-rpath,${prefix}/lib -o ${WORK_DIR}/minimal-pkgconfig)
run("run the pkg-config build" ${WORK_DIR}/minimal-pkgconfig ${WORK_DIR}/minimal-pkgconfig.ppm)

# 3. Only the public API is exported from the shared library.
file(GLOB shared_libs ${prefix}/lib*/libtessera.so ${prefix}/lib/*/libtessera.so)
list(GET shared_libs 0 lib)
run("nm" nm -D -C --defined-only ${lib})
string(REGEX MATCHALL "[^\n]*tessera::detail[^\n]*" leaked "${run_output}")
if(leaked)
  list(LENGTH leaked n)
  list(GET leaked 0 first)
  message(FATAL_ERROR "libtessera.so exports ${n} internal symbols, e.g. ${first}")
endif()
if(run_output MATCHES " glEnable")
  message(FATAL_ERROR "libtessera.so exports GL entry points: they belong to libtessera_gles1 only")
endif()
if(NOT run_output MATCHES "tessera::Device::submit")
  message(FATAL_ERROR "libtessera.so does not export tessera::Device::submit")
endif()
message(STATUS "package test passed: ${lib}")
