# API reference from the public headers and docs/*.md: `cmake --build BUILD --target tessera_docs`
# writes BUILD/docs/html/index.html (Debian's doxygen).
find_package(Doxygen QUIET)
if(DOXYGEN_FOUND)
  set(DOXYGEN_PROJECT_NAME "tessera")
  set(DOXYGEN_PROJECT_BRIEF "SIMD, tile-based, multithreaded software rasterizer of the OpenGL ES 1.1 fixed-function pipeline")
  set(DOXYGEN_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/docs)
  set(DOXYGEN_EXTRACT_ALL YES)
  set(DOXYGEN_JAVADOC_AUTOBRIEF YES)
  set(DOXYGEN_GENERATE_LATEX NO)
  set(DOXYGEN_WARN_AS_ERROR NO)
  set(DOXYGEN_STRIP_FROM_PATH ${PROJECT_SOURCE_DIR}/engine/include)
  set(DOXYGEN_EXCLUDE_SYMBOLS "detail")
  set(DOXYGEN_MACRO_EXPANSION YES)
  set(DOXYGEN_PREDEFINED "TESSERA_API=")
  doxygen_add_docs(tessera_docs ${PROJECT_SOURCE_DIR}/engine/include/tessera
    ${PROJECT_SOURCE_DIR}/docs/scene-format.md ${PROJECT_SOURCE_DIR}/docs/pipeline.md
    COMMENT "tessera API reference (docs/html/index.html)")
endif()
