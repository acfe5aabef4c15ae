# tessera embedded in a parent project (add_subdirectory): libraries only.
# It builds the engine once more, in its own folder.
if(NOT TESSERA_SANITIZE)
  add_test(NAME tessera_subproject_test
    COMMAND ${CMAKE_COMMAND}
      -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
      -DPARENT_DIR=${CMAKE_CURRENT_SOURCE_DIR}/parent
      -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work
      -DCXX=${CMAKE_CXX_COMPILER}
      -DCXX_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}
      -P ${CMAKE_CURRENT_SOURCE_DIR}/subproject_test.cmake)
  set_tests_properties(tessera_subproject_test PROPERTIES LABELS package TIMEOUT 3600)
endif()
