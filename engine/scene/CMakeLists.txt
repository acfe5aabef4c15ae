# The scene loader (tessera-scene/1): JSON, OBJ, PLY, gzip, procedural meshes.
find_package(nlohmann_json REQUIRED)
find_package(tinyobjloader REQUIRED)
find_package(ZLIB REQUIRED)

file(GLOB TESSERA_SCENE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
tessera_library(tessera_scene OUTPUT tessera_scene SOURCES ${TESSERA_SCENE_SOURCES})
tessera_library_include(tessera_scene PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tessera_scene_objects PUBLIC tessera_engine
  PRIVATE $<BUILD_INTERFACE:nlohmann_json::nlohmann_json> tinyobjloader::tinyobjloader ZLIB::ZLIB OpenImageIO::OpenImageIO)
target_link_libraries(tessera_scene PUBLIC tessera_engine
  PRIVATE $<BUILD_INTERFACE:nlohmann_json::nlohmann_json> tinyobjloader::tinyobjloader ZLIB::ZLIB OpenImageIO::OpenImageIO)
if(TARGET tessera_scene_shared)
  target_link_libraries(tessera_scene_shared PUBLIC tessera_engine_shared
    PRIVATE $<BUILD_INTERFACE:nlohmann_json::nlohmann_json> tinyobjloader::tinyobjloader ZLIB::ZLIB OpenImageIO::OpenImageIO)
endif()
add_library(tessera::scene ALIAS tessera_scene)
