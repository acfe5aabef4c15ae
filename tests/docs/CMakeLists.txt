# The repository is the whole project: its documents link, and its scenes
# read, only files it holds (check_self_contained.cmake).
add_test(NAME tessera_docs_self_contained
  COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_self_contained.cmake)
set_tests_properties(tessera_docs_self_contained PROPERTIES LABELS unit)
