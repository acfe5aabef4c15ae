# The OpenGL ES 1.1 facade (tessera/gles1.h), its own library so that only
# programs that want gl* entry points get them (an embedder that also links
# a real GL must not see tessera's glEnable).
file(GLOB TESSERA_GLES1_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
tessera_library(tessera_gles1 OUTPUT tessera_gles1 SOURCES ${TESSERA_GLES1_SOURCES})
tessera_library_include(tessera_gles1 PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tessera_gles1_objects PUBLIC tessera_engine)
# The Khronos headers declare gl* with GL_API, which is empty on Linux: with
# hidden visibility nothing would be exported. Exported, as TESSERA_API is.
target_compile_definitions(tessera_gles1_objects PRIVATE [[GL_API=__attribute__((visibility("default")))]])
target_link_libraries(tessera_gles1 PUBLIC tessera_engine)
if(TARGET tessera_gles1_shared)
  target_link_libraries(tessera_gles1_shared PUBLIC tessera_engine_shared)
endif()
add_library(tessera::gles1 ALIAS tessera_gles1)

# libGLESv1_CM.so.1: the same objects under the standard ABI's name, for
# programs written against the Khronos headers (GLES/gl.h). It lives in a
# private folder, lib/tessera/ (build tree and install tree alike), so that it
# never shadows the system's GL: a program gets it by linking it there or by
# LD_LIBRARY_PATH. It finds libtessera.so one folder up ($ORIGIN/..).
set(TESSERA_PRIVATE_LIBDIR ${PROJECT_BINARY_DIR}/lib/tessera CACHE INTERNAL "")
if(TESSERA_BUILD_SHARED)
  add_library(tessera_GLESv1_CM SHARED $<TARGET_OBJECTS:tessera_gles1_objects>)
  set_target_properties(tessera_GLESv1_CM PROPERTIES OUTPUT_NAME GLESv1_CM VERSION 1.1.0 SOVERSION 1
    LIBRARY_OUTPUT_DIRECTORY ${TESSERA_PRIVATE_LIBDIR} EXPORT_NAME GLESv1_CM)
  target_link_libraries(tessera_GLESv1_CM PUBLIC tessera_engine_shared)
  add_library(tessera::GLESv1_CM ALIAS tessera_GLESv1_CM)
  # Installed into lib/tessera/ (cmake/TesseraInstall.cmake: component egl,
  # target tessera::GLESv1_CM) with the pkg-config file tessera-glesv1_cm.
  include(GNUInstallDirs)
  configure_file(${PROJECT_SOURCE_DIR}/cmake/tessera-glesv1_cm.pc.in ${PROJECT_BINARY_DIR}/tessera-glesv1_cm.pc @ONLY)
  install(FILES ${PROJECT_BINARY_DIR}/tessera-glesv1_cm.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
endif()
