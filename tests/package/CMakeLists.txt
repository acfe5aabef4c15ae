# The installed package, used the way an embedder uses it: install into a
# prefix of its own, build consumer/ as separate CMake projects with
# find_package(tessera [COMPONENTS ...]) for every exported target, shared and
# static, run them without LD_LIBRARY_PATH; also link through pkg-config and
# check that the shared library exports only the public API.
if(NOT TESSERA_SANITIZE AND TESSERA_BUILD_SHARED)
  add_test(NAME tessera_package_test
    COMMAND ${CMAKE_COMMAND}
      -DBUILD_DIR=${PROJECT_BINARY_DIR}
      -DEXAMPLES_DIR=${PROJECT_SOURCE_DIR}/apps/examples
      -DCONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
      -DSCENES_DIR=${PROJECT_SOURCE_DIR}/apps/scenes
      -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work
      -DCXX=${CMAKE_CXX_COMPILER}
      -P ${CMAKE_CURRENT_SOURCE_DIR}/package_test.cmake)
  set_tests_properties(tessera_package_test PROPERTIES LABELS package TIMEOUT 900)
endif()
