# The engine: public API in include/tessera, one folder per pipeline stage in
# src/ (frontend -> vertex -> setup -> binner -> raster -> framebuffer).
file(GLOB_RECURSE TESSERA_ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
file(GLOB_RECURSE TESSERA_ENGINE_ISA_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.isa.cpp)
list(REMOVE_ITEM TESSERA_ENGINE_SOURCES ${TESSERA_ENGINE_ISA_SOURCES})

tessera_isa_objects(tessera_engine_isa ${TESSERA_ENGINE_ISA_SOURCES})

add_library(tessera_engine ${TESSERA_ENGINE_SOURCES})
add_library(tessera::engine ALIAS tessera_engine)
set(TESSERA_ENGINE_USAGE tessera_simd glm::glm TBB::tbb Threads::Threads)
foreach(isa IN LISTS TESSERA_ISAS)
  target_include_directories(tessera_engine_isa_${isa} PRIVATE include src)
  target_link_libraries(tessera_engine_isa_${isa} PRIVATE ${TESSERA_ENGINE_USAGE})
  target_sources(tessera_engine PRIVATE $<TARGET_OBJECTS:tessera_engine_isa_${isa}>)
endforeach()
target_include_directories(tessera_engine
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
  PRIVATE src)
target_link_libraries(tessera_engine PUBLIC glm::glm TBB::tbb PRIVATE tessera_simd Threads::Threads)
tessera_warnings(tessera_engine)

# Internal headers for white-box tests of single stages.
add_library(tessera_engine_internal INTERFACE)
target_include_directories(tessera_engine_internal INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(tessera_engine_internal INTERFACE tessera_engine tessera_simd)
