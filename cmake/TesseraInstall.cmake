# cmake --install: headers, static and shared libraries, the CMake package
# (find_package(tessera CONFIG)) and pkg-config files.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(tessera_install_targets tessera_engine tessera_scene tessera_gles1)
if(TESSERA_BUILD_SHARED)
  set_target_properties(tessera_engine_shared PROPERTIES EXPORT_NAME engine)
  set_target_properties(tessera_scene_shared PROPERTIES EXPORT_NAME scene)
  set_target_properties(tessera_gles1_shared PROPERTIES EXPORT_NAME gles1)
  set_target_properties(tessera_gles1 PROPERTIES EXPORT_NAME gles1_static)
  set_target_properties(tessera_engine PROPERTIES EXPORT_NAME engine_static)
  set_target_properties(tessera_scene PROPERTIES EXPORT_NAME scene_static)
  list(APPEND tessera_install_targets tessera_engine_shared tessera_scene_shared tessera_gles1_shared)
else()
  set_target_properties(tessera_engine PROPERTIES EXPORT_NAME engine)
  set_target_properties(tessera_scene PROPERTIES EXPORT_NAME scene)
  set_target_properties(tessera_gles1 PROPERTIES EXPORT_NAME gles1)
endif()

install(TARGETS ${tessera_install_targets} EXPORT tesseraTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/engine/include/tessera DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${PROJECT_SOURCE_DIR}/docs/scene-format.md ${PROJECT_SOURCE_DIR}/docs/pipeline.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(EXPORT tesseraTargets NAMESPACE tessera:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/tessera)

configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/tesseraConfig.cmake.in
  ${PROJECT_BINARY_DIR}/tesseraConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/tessera)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/tesseraConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/tesseraConfig.cmake ${PROJECT_BINARY_DIR}/tesseraConfigVersion.cmake
  ${PROJECT_SOURCE_DIR}/cmake/TesseraOpenImageIO.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/tessera)

configure_file(${PROJECT_SOURCE_DIR}/cmake/tessera.pc.in ${PROJECT_BINARY_DIR}/tessera.pc @ONLY)
configure_file(${PROJECT_SOURCE_DIR}/cmake/tessera_scene.pc.in ${PROJECT_BINARY_DIR}/tessera_scene.pc @ONLY)
configure_file(${PROJECT_SOURCE_DIR}/cmake/tessera_gles1.pc.in ${PROJECT_BINARY_DIR}/tessera_gles1.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/tessera.pc ${PROJECT_BINARY_DIR}/tessera_scene.pc ${PROJECT_BINARY_DIR}/tessera_gles1.pc
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
