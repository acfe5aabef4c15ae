# Tests of the scene area: the tessera-scene/1 loader (JSON, camera, lights,
# objects, OBJ/PLY/gzip files, procedural and inline meshes, normals).
find_package(ZLIB REQUIRED)
tessera_test(tessera_scene_test
  SOURCES
    scene_document_test.cpp
    scene_camera_test.cpp
    scene_lighting_test.cpp
    scene_object_test.cpp
    scene_procedural_test.cpp
    scene_inline_test.cpp
    scene_ply_test.cpp
    scene_obj_test.cpp
    scene_normals_test.cpp
    scene_models_test.cpp
    scene_texture_test.cpp
  LIBS tessera_scene ZLIB::ZLIB OpenImageIO::OpenImageIO)
