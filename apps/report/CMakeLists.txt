# tessera-report: the accuracy/speed sweep (issue 5). It uses the analytic
# reference and the image metrics of tests/reference, defined once for both.
include(${PROJECT_SOURCE_DIR}/tests/reference/tessera_reference.cmake)
add_executable(tessera-report main.cpp sweep.cpp report_files.cpp plot.cpp tiny_font.cpp)
target_link_libraries(tessera-report PRIVATE tessera_reference tessera_image_io)
target_compile_definitions(tessera-report PRIVATE TESSERA_REPORT_SCENES_DIR="${PROJECT_SOURCE_DIR}/apps/scenes")
tessera_warnings(tessera-report)
