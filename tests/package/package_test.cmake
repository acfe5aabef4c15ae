# Run by ctest (see CMakeLists.txt). Fails with a message naming the step.
# Installs into a prefix of its own (not a system folder) and checks it the
# way embedders use it: CMake consumers of every exported target, shared and
# static, run without LD_LIBRARY_PATH; components that need only what they
# use; pkg-config; the exported symbols.
cmake_minimum_required(VERSION 3.22)  # script mode: policies of the project
function(run step)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${step} failed (${rc}):\n${out}\n${err}")
  endif()
  set(run_output "${out}" PARENT_SCOPE)
endfunction()
# A program as a user starts it: no LD_LIBRARY_PATH to find tessera's libraries.
function(run_program step)
  run("${step}" ${CMAKE_COMMAND} -E env --unset=LD_LIBRARY_PATH ${ARGN})
  set(run_output "${run_output}" PARENT_SCOPE)
endfunction()
function(configure_consumer dir)  # dir, cmake -D arguments...
  execute_process(COMMAND ${CMAKE_COMMAND} -S ${CONSUMER_DIR} -B ${dir}
      -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_CXX_COMPILER=${CXX} -DCMAKE_BUILD_TYPE=Release
      -DEXAMPLES_DIR=${EXAMPLES_DIR} ${ARGN}
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  set(configure_rc ${rc} PARENT_SCOPE)
  set(configure_output "${out}${err}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/opt/tessera)
run("install" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})

# 1. The installed libraries find each other by themselves (an executable's
#    run path does not serve its libraries' dependencies): the dynamic
#    loader resolves each one's dependencies from its own $ORIGIN run path,
#    with no build-tree or absolute folder that would work only here.
file(GLOB_RECURSE installed_libs ${prefix}/*.so)  # also any private folder of libraries
if(NOT installed_libs)
  message(FATAL_ERROR "no shared library installed under ${prefix}")
endif()
foreach(lib IN LISTS installed_libs)
  run_program("ldd ${lib}" ldd ${lib})
  if(run_output MATCHES "([^\n\t ]+) => not found")
    message(FATAL_ERROR "${lib} does not find ${CMAKE_MATCH_1} (no LD_LIBRARY_PATH):\n${run_output}")
  endif()
  run("readelf ${lib}" readelf -d ${lib})
  if(run_output MATCHES "\\(RUNPATH\\)[^\n]*\\[([^]\n]*)\\]")
    string(REPLACE ":" ";" entries "${CMAKE_MATCH_1}")
    foreach(entry IN LISTS entries)
      if(NOT entry MATCHES "^\\$ORIGIN")
        message(FATAL_ERROR "${lib}: run path entry ${entry} is not relative to $ORIGIN")
      endif()
    endforeach()
  endif()
endforeach()

# 2. Every exported target, shared and static, in a consumer of its own
#    (consumer/CMakeLists.txt names each component's program; these are
#    their arguments before the output image).
set(args_engine "")
set(args_scene ${SCENES_DIR}/default.json)
set(args_gles1 "")
set(args_egl "")
foreach(linkage shared static)
  set(components engine scene gles1)
  if(linkage STREQUAL "shared")
    list(APPEND components egl)  # libEGL.so.1 and libGLESv1_CM.so.1 are shared only
  endif()
  set(dir ${WORK_DIR}/consumer-${linkage})
  string(REPLACE ";" "\\;" components_arg "${components}")  # one argument through ARGN
  configure_consumer(${dir} -DLINKAGE=${linkage} "-DCOMPONENTS=${components_arg}")
  if(NOT configure_rc EQUAL 0)
    message(FATAL_ERROR "configure the ${linkage} consumer failed:\n${configure_output}")
  endif()
  run("build the ${linkage} consumer" ${CMAKE_COMMAND} --build ${dir} -j2)
  foreach(component IN LISTS components)
    set(image ${dir}/${component}.ppm)
    run_program("run the ${linkage} consumer of tessera::${component}"
      ${dir}/consumer-${component} ${args_${component}} ${image})
    file(SIZE ${image} size)
    if(size LESS 1000)
      message(FATAL_ERROR "the ${linkage} consumer of tessera::${component} wrote only ${size} bytes")
    endif()
  endforeach()
endforeach()

# 3. Components: engine alone needs neither the scene loader's packages nor
#    OpenImageIO; scene without OpenImageIO is refused, naming it; an unknown
#    component is refused, naming it.
set(without_scene_packages -DCMAKE_DISABLE_FIND_PACKAGE_tinyobjloader=ON
  -DCMAKE_DISABLE_FIND_PACKAGE_ZLIB=ON -DCMAKE_DISABLE_FIND_PACKAGE_OpenImageIO=ON)
configure_consumer(${WORK_DIR}/engine-only -DCOMPONENTS=engine ${without_scene_packages})
if(NOT configure_rc EQUAL 0)
  message(FATAL_ERROR "find_package(tessera COMPONENTS engine) needs more than oneTBB and GLM:\n${configure_output}")
endif()
run("build the engine-only consumer" ${CMAKE_COMMAND} --build ${WORK_DIR}/engine-only)
run_program("run the engine-only consumer" ${WORK_DIR}/engine-only/consumer-engine ${WORK_DIR}/engine-only.ppm)
configure_consumer(${WORK_DIR}/scene-without-oiio -DCOMPONENTS=scene -DCMAKE_DISABLE_FIND_PACKAGE_OpenImageIO=ON)
if(configure_rc EQUAL 0 OR NOT configure_output MATCHES "component scene[^\n]*OpenImageIO")
  message(FATAL_ERROR "find_package(tessera COMPONENTS scene) without OpenImageIO: "
    "expected an error naming it, got (${configure_rc}):\n${configure_output}")
endif()
configure_consumer(${WORK_DIR}/unknown-component -DCOMPONENTS=raytracer)
if(configure_rc EQUAL 0 OR NOT configure_output MATCHES "no component 'raytracer'")
  message(FATAL_ERROR "find_package(tessera COMPONENTS raytracer): expected an error naming it, "
    "got (${configure_rc}):\n${configure_output}")
endif()

# 4. pkg-config.
find_program(PKG_CONFIG pkg-config REQUIRED)
set(ENV{PKG_CONFIG_PATH} ${prefix}/lib/pkgconfig:${prefix}/lib/x86_64-linux-gnu/pkgconfig)
run("pkg-config" ${PKG_CONFIG} --cflags --libs tessera)
separate_arguments(flags UNIX_COMMAND "${run_output}")
run("compile with pkg-config flags" ${CXX} -std=c++20 ${EXAMPLES_DIR}/minimal.cpp ${flags}
    -Wl,-rpath,${prefix}/lib -o ${WORK_DIR}/minimal-pkgconfig)
run_program("run the pkg-config build" ${WORK_DIR}/minimal-pkgconfig ${WORK_DIR}/minimal-pkgconfig.ppm)

# 5. Only the public API is exported from the shared library.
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
message(STATUS "package test passed: ${prefix}")
