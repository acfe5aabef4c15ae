find_package(GTest REQUIRED)
include(GoogleTest)

# tessera_test(<name> SOURCES ... [LIBS ...] [LABELS ...]): one GoogleTest
# executable, its tests registered with ctest. Label "threads" marks the tests
# that exercise concurrency: CI runs those under ThreadSanitizer too. Tests
# find the meshes (models/) and the repo's scenes through these definitions.
function(tessera_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  # The ThreadSanitizer build runs only the threading tests: build only those.
  if(TESSERA_SANITIZE STREQUAL "thread" AND NOT "threads" IN_LIST T_LABELS)
    return()
  endif()
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE
    TESSERA_MODELS_DIR="${TESSERA_MODELS_DIR}"
    TESSERA_SCENES_DIR="${PROJECT_SOURCE_DIR}/apps/scenes"
    TESSERA_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
  tessera_warnings(${name})
  set(labels ${T_LABELS})
  if(NOT labels)
    set(labels unit)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 LABELS "${labels}")
endfunction()

# The ThreadSanitizer build has only the folders with tests labeled threads.
if(TESSERA_SANITIZE STREQUAL "thread")
  add_subdirectory(raster)
  add_subdirectory(pipeline)
  add_subdirectory(stiff)
  return()
endif()

add_subdirectory(simd)
add_subdirectory(vertex)
add_subdirectory(raster)
add_subdirectory(texture)
add_subdirectory(scene)
add_subdirectory(pipeline)
if(TESSERA_BUILD_ORACLE_TESTS)
  add_subdirectory(conformance)
endif()
add_subdirectory(package)
add_subdirectory(scripts)
add_subdirectory(subproject)
add_subdirectory(gles1)
add_subdirectory(gles_c)
add_subdirectory(programs)
add_subdirectory(reference)
add_subdirectory(stiff)
add_subdirectory(fuzz)
add_subdirectory(docs)
