# The scene loader (tessera-scene/1): JSON, OBJ, PLY, gzip, procedural meshes.
find_package(nlohmann_json REQUIRED)
find_package(tinyobjloader REQUIRED)
find_package(ZLIB REQUIRED)

file(GLOB TESSERA_SCENE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(tessera_scene ${TESSERA_SCENE_SOURCES})
add_library(tessera::scene ALIAS tessera_scene)
target_include_directories(tessera_scene PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tessera_scene PUBLIC tessera_engine
  PRIVATE nlohmann_json::nlohmann_json tinyobjloader::tinyobjloader ZLIB::ZLIB)
tessera_warnings(tessera_scene)
