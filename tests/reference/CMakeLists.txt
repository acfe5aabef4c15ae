# Ground truth (the analytic ray caster) and the orderings of error that it
# lets us assert: denser tessellation and smooth shading approach it.
include(${CMAKE_CURRENT_SOURCE_DIR}/tessera_reference.cmake)

tessera_test(reference_analytic_test SOURCES analytic_reference_test.cpp accuracy_order_test.cpp
  LIBS tessera_reference)
