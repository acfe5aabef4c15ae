# The engine: public API in include/tessera, one folder per pipeline stage in
# src/ (frontend -> vertex -> setup -> binner -> raster -> framebuffer).
# Beside it: the scene loader (scene/) and the GL ES 1.1 facade (gles1/).
file(GLOB_RECURSE TESSERA_ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
file(GLOB_RECURSE TESSERA_ENGINE_ISA_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.isa.cpp)
list(REMOVE_ITEM TESSERA_ENGINE_SOURCES ${TESSERA_ENGINE_ISA_SOURCES})

tessera_isa_objects(tessera_engine_isa ${TESSERA_ENGINE_ISA_SOURCES})
foreach(isa IN LISTS TESSERA_ISAS)
  target_include_directories(tessera_engine_isa_${isa} PRIVATE include src)
  target_link_libraries(tessera_engine_isa_${isa} PRIVATE tessera_simd glm::glm TBB::tbb)
endforeach()

tessera_library(tessera_engine OUTPUT tessera SOURCES ${TESSERA_ENGINE_SOURCES} ISA_PREFIX tessera_engine_isa)
tessera_library_include(tessera_engine
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
  PRIVATE src)
tessera_library_link(tessera_engine PUBLIC glm::glm TBB::tbb Threads::Threads PRIVATE $<BUILD_INTERFACE:tessera_simd>)
add_library(tessera::engine ALIAS tessera_engine)

# Internal headers for white-box tests of single stages.
add_library(tessera_engine_internal INTERFACE)
target_include_directories(tessera_engine_internal INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(tessera_engine_internal INTERFACE tessera_engine tessera_simd)
