# tessera_image_io: image files for the tools and the tests (image_io.h,
# OpenImageIO). Defined once, by whichever folder needs it first: apps/
# (tessera-dump, tessera-report) or tests/reference (the conformance
# suite's images), which is also built without the tools.
include_guard(GLOBAL)
add_library(tessera_image_io STATIC ${CMAKE_CURRENT_LIST_DIR}/image_io.cpp)
target_include_directories(tessera_image_io PUBLIC ${CMAKE_CURRENT_LIST_DIR})
target_link_libraries(tessera_image_io PRIVATE OpenImageIO::OpenImageIO)
tessera_warnings(tessera_image_io)
