# Small helpers shared by the command-line tools: image writing, argument parsing.
add_library(tessera_app_common STATIC image_io.cpp)
target_include_directories(tessera_app_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tessera_app_common PUBLIC tessera_engine PRIVATE OpenImageIO::OpenImageIO)
tessera_warnings(tessera_app_common)
