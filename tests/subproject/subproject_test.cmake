# Run by ctest (see CMakeLists.txt). tessera as a subdirectory of a parent
# project (parent/) brings only its libraries: no tests, benchmarks or tools,
# so none of GoogleTest, Google Benchmark, pkg-config or OSMesa is looked for
# (they are disabled here: configure fails if tessera asks for one). Then the
# parent's program, which links tessera::engine, builds and runs.
cmake_minimum_required(VERSION 3.22)  # script mode: policies of the project
function(run step)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${step} failed (${rc}):\n${out}\n${err}")
  endif()
endfunction()

file(REMOVE_RECURSE ${WORK_DIR})
set(build ${WORK_DIR}/build)
file(WRITE ${build}/.cmake/api/v1/query/codemodel-v2 "")  # ask for the target list
set(launcher "")
if(CXX_LAUNCHER)
  set(launcher -DCMAKE_CXX_COMPILER_LAUNCHER=${CXX_LAUNCHER})
endif()
run("configure the parent project" ${CMAKE_COMMAND} -S ${PARENT_DIR} -B ${build}
  -DTESSERA_SOURCE_DIR=${SOURCE_DIR} -DCMAKE_CXX_COMPILER=${CXX} -DCMAKE_BUILD_TYPE=Release ${launcher}
  -DCMAKE_DISABLE_FIND_PACKAGE_GTest=ON -DCMAKE_DISABLE_FIND_PACKAGE_benchmark=ON
  -DCMAKE_DISABLE_FIND_PACKAGE_PkgConfig=ON)

# The targets tessera defined: libraries only.
file(GLOB index ${build}/.cmake/api/v1/reply/index-*.json)
file(READ "${index}" json)
string(JSON codemodel_file GET "${json}" reply codemodel-v2 jsonFile)
file(READ ${build}/.cmake/api/v1/reply/${codemodel_file} json)
string(JSON targets GET "${json}" configurations 0 targets)
string(JSON n LENGTH "${targets}")
math(EXPR last "${n} - 1")
set(names "")
foreach(i RANGE ${last})
  string(JSON name GET "${targets}" ${i} name)
  list(APPEND names ${name})
  if(name MATCHES "test|bench|example|osmesa|gl_replay|reference|image_compare|^tessera-")
    message(FATAL_ERROR "tessera as a subproject defines ${name}: only its libraries were wanted")
  endif()
endforeach()
if(NOT "tessera_engine" IN_LIST names OR NOT "parent_app" IN_LIST names)
  message(FATAL_ERROR "the parent project lacks tessera_engine or parent_app: ${names}")
endif()

run("build the parent's program" ${CMAKE_COMMAND} --build ${build} --target parent_app -j2)
run("run the parent's program" ${build}/parent_app ${WORK_DIR}/parent.ppm)
file(SIZE ${WORK_DIR}/parent.ppm size)
if(size LESS 1000)
  message(FATAL_ERROR "parent_app wrote only ${size} bytes")
endif()
message(STATUS "subproject test passed: ${n} targets, libraries only")
