# Defines tessera_gl_replay, once, for whichever folder needs it first: the
# conformance oracle (tests/conformance) and the llvmpipe benchmark
# (bench/gl_player.cpp), which is built even without the tests. It is Mesa
# through OSMesa: the GL entry point table, the context, the fixed-function
# replay of a Scene's state (gl_replay.h). Not defined when OSMesa or the GL
# headers are missing (the conformance folder requires them itself).
include_guard(GLOBAL)
find_package(PkgConfig)
if(PKG_CONFIG_FOUND)
  pkg_check_modules(TESSERA_GL_REPLAY_OSMESA IMPORTED_TARGET GLOBAL osmesa)
endif()
find_path(TESSERA_GL_REPLAY_GL_INCLUDE_DIR GL/gl.h)
find_path(TESSERA_GL_REPLAY_OSMESA_INCLUDE_DIR GL/osmesa.h)
if(TARGET PkgConfig::TESSERA_GL_REPLAY_OSMESA AND TESSERA_GL_REPLAY_GL_INCLUDE_DIR
   AND TESSERA_GL_REPLAY_OSMESA_INCLUDE_DIR)
  add_library(tessera_gl_replay STATIC ${CMAKE_CURRENT_LIST_DIR}/gl_replay.cpp)
  target_include_directories(tessera_gl_replay PUBLIC ${CMAKE_CURRENT_LIST_DIR}
    ${PROJECT_SOURCE_DIR}/engine/include ${TESSERA_GL_REPLAY_GL_INCLUDE_DIR} ${TESSERA_GL_REPLAY_OSMESA_INCLUDE_DIR})
  target_link_libraries(tessera_gl_replay PUBLIC glm::glm PkgConfig::TESSERA_GL_REPLAY_OSMESA)
  tessera_warnings(tessera_gl_replay)
endif()
