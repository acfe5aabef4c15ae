# Defines the libraries of tests/reference, once, for whichever folder needs
# them first: the conformance suite (image metrics), the reference tests and
# tessera-report (apps/report), which is built even without the tests.
#   tessera_image_compare: image metrics between RGBA8 images, and the
#     difference image (written through apps/common's tessera_image_io).
#   tessera_reference: the analytic ray caster of the procedural sphere and
#     torus, and the helpers that render a Scene and time it.
include_guard(GLOBAL)
find_package(OpenImageIO REQUIRED)
set(TESSERA_REFERENCE_DIR ${CMAKE_CURRENT_LIST_DIR})

include(${PROJECT_SOURCE_DIR}/apps/common/tessera_image_io.cmake)
add_library(tessera_image_compare STATIC ${TESSERA_REFERENCE_DIR}/image_compare.cpp)
target_include_directories(tessera_image_compare PUBLIC ${TESSERA_REFERENCE_DIR})
target_link_libraries(tessera_image_compare PUBLIC tessera_image_io)
tessera_warnings(tessera_image_compare)

add_library(tessera_reference STATIC
  ${TESSERA_REFERENCE_DIR}/analytic_reference.cpp
  ${TESSERA_REFERENCE_DIR}/scene_render.cpp)
# ../vertex/reference_vertex.h: the double-precision lighting equation.
target_include_directories(tessera_reference PUBLIC ${TESSERA_REFERENCE_DIR} ${TESSERA_REFERENCE_DIR}/..)
target_link_libraries(tessera_reference PUBLIC tessera_image_compare tessera::scene glm::glm)
tessera_warnings(tessera_reference)
