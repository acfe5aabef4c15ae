# The OpenGL ES 1.1 facade (tessera/gles1.h), its own library so that only
# programs that want gl* entry points get them (an embedder that also links
# a real GL must not see tessera's glEnable).
file(GLOB TESSERA_GLES1_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
tessera_library(tessera_gles1 OUTPUT tessera_gles1 SOURCES ${TESSERA_GLES1_SOURCES})
tessera_library_include(tessera_gles1 PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tessera_gles1_objects PUBLIC tessera_engine)
target_link_libraries(tessera_gles1 PUBLIC tessera_engine)
if(TARGET tessera_gles1_shared)
  target_link_libraries(tessera_gles1_shared PUBLIC tessera_engine_shared)
endif()
add_library(tessera::gles1 ALIAS tessera_gles1)
