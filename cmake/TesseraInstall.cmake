# cmake --install: headers, static and shared libraries, the CMake package
# (find_package(tessera CONFIG [COMPONENTS ...])) and pkg-config files.
include(TesseraPackage)

if(TESSERA_BUILD_SHARED)
  set_target_properties(tessera_engine_shared PROPERTIES EXPORT_NAME engine)
  set_target_properties(tessera_scene_shared PROPERTIES EXPORT_NAME scene)
  set_target_properties(tessera_gles1_shared PROPERTIES EXPORT_NAME gles1)
  set_target_properties(tessera_gles1 PROPERTIES EXPORT_NAME gles1_static)
  set_target_properties(tessera_engine PROPERTIES EXPORT_NAME engine_static)
  set_target_properties(tessera_scene PROPERTIES EXPORT_NAME scene_static)
else()
  set_target_properties(tessera_engine PROPERTIES EXPORT_NAME engine)
  set_target_properties(tessera_scene PROPERTIES EXPORT_NAME scene)
  set_target_properties(tessera_gles1 PROPERTIES EXPORT_NAME gles1)
endif()
# The libraries of one component: <name> and, if built, <name>_shared.
function(tessera_component_targets out name)
  set(targets ${name})
  if(TARGET ${name}_shared)
    list(APPEND targets ${name}_shared)
  endif()
  set(${out} ${targets} PARENT_SCOPE)
endfunction()

tessera_component_targets(engine_targets tessera_engine)
tessera_component_targets(scene_targets tessera_scene)
tessera_component_targets(gles1_targets tessera_gles1)
tessera_install_component(engine TARGETS ${engine_targets} PACKAGES glm TBB Threads)
# The static scene library links these; the shared one hides them.
tessera_install_component(scene TARGETS ${scene_targets} REQUIRES engine
  PACKAGES tinyobjloader ZLIB OpenImageIO
  MODULES ${PROJECT_SOURCE_DIR}/cmake/TesseraOpenImageIO.cmake)  # the fix for Debian 12's OpenImageIO
tessera_install_component(gles1 TARGETS ${gles1_targets} REQUIRES engine)
# libGLESv1_CM.so.1 and libEGL.so.1 (shared builds): the standard ABI, in the
# private folder lib/tessera/ so that they never shadow the system's GL.
if(TARGET tessera_GLESv1_CM AND TARGET tessera_EGL)
  tessera_install_component(egl TARGETS tessera_GLESv1_CM tessera_EGL REQUIRES engine
    DESTINATION ${CMAKE_INSTALL_LIBDIR}/tessera)
endif()
tessera_install_package()
install(DIRECTORY ${PROJECT_SOURCE_DIR}/engine/include/tessera DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${PROJECT_SOURCE_DIR}/docs/scene-format.md ${PROJECT_SOURCE_DIR}/docs/pipeline.md DESTINATION ${CMAKE_INSTALL_DOCDIR})

configure_file(${PROJECT_SOURCE_DIR}/cmake/tessera.pc.in ${PROJECT_BINARY_DIR}/tessera.pc @ONLY)
configure_file(${PROJECT_SOURCE_DIR}/cmake/tessera_scene.pc.in ${PROJECT_BINARY_DIR}/tessera_scene.pc @ONLY)
configure_file(${PROJECT_SOURCE_DIR}/cmake/tessera_gles1.pc.in ${PROJECT_BINARY_DIR}/tessera_gles1.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/tessera.pc ${PROJECT_BINARY_DIR}/tessera_scene.pc ${PROJECT_BINARY_DIR}/tessera_gles1.pc
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
