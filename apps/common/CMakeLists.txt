# Helpers shared by the command-line tools: image files (tessera_image_io).
include(${CMAKE_CURRENT_SOURCE_DIR}/tessera_image_io.cmake)
