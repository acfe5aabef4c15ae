# The scripts of scripts/ that can be checked without building or downloading.
add_test(NAME tessera_deb_src_sources_test
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/deb_src_sources_test.sh ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/deb-src)
set_tests_properties(tessera_deb_src_sources_test PROPERTIES LABELS unit TIMEOUT 60)
