# Tests of the simd area. The lane operations run in simd_ops.isa.cpp,
# compiled once per instruction set; the GoogleTest side is baseline code.
tessera_isa_objects(tessera_simd_test_isa simd_ops.isa.cpp)
set(simd_test_isa_objects "")
foreach(isa IN LISTS TESSERA_ISAS)
  target_link_libraries(tessera_simd_test_isa_${isa} PRIVATE tessera_simd)
  list(APPEND simd_test_isa_objects $<TARGET_OBJECTS:tessera_simd_test_isa_${isa}>)
endforeach()

tessera_test(simd_test
  SOURCES simd_ops_test.cpp simd_math_test.cpp simd_double_lane_test.cpp ${simd_test_isa_objects}
  LIBS tessera_simd)
