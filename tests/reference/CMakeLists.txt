# Ground truth (the analytic ray caster) and the orderings of error that it
# lets us assert: denser tessellation and smooth shading approach it.
include(${CMAKE_CURRENT_SOURCE_DIR}/tessera_reference.cmake)

tessera_test(reference_analytic_test SOURCES analytic_reference_test.cpp accuracy_order_test.cpp
  LIBS tessera_reference)
# The double-precision reference pipeline and the fast-math knobs against it.
tessera_test(reference_precise_test SOURCES precise_reference_test.cpp LIBS tessera_reference)

# Per-pixel Phong shading: against the analytic shapes, Gouraud, stiff input.
tessera_test(reference_phong_test SOURCES phong_test.cpp LIBS tessera_reference)

# tessera-report --quick end to end (only where the tools are built).
if(TARGET tessera-report)
  find_package(OpenImageIO REQUIRED)
  tessera_test(reference_report_cli_test SOURCES report_cli_test.cpp LIBS OpenImageIO::OpenImageIO)
  target_compile_definitions(reference_report_cli_test PRIVATE TESSERA_REPORT_EXE="$<TARGET_FILE:tessera-report>")
  add_dependencies(reference_report_cli_test tessera-report)
endif()
