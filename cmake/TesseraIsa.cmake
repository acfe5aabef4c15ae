# One source, compiled once per instruction set, each copy in its own
# namespace (tessera::detail::isa_scalar / isa_sse4 / isa_avx2 / isa_avx512), chosen at
# run time by each stage's dispatcher from the device's SimdLevel (e.g.
# select_draw_triangles in engine/src/raster/raster_kernels.cpp; the copies
# are declared through TESSERA_FOR_EACH_ISA of engine/src/core/isa.h).
# Files named *.isa.cpp are compiled this way.
set(TESSERA_ISAS scalar sse4 avx2 avx512)
set(TESSERA_ISA_FLAGS_scalar "")
set(TESSERA_ISA_FLAGS_sse4 -msse4.1 -msse4.2 -mpopcnt)
set(TESSERA_ISA_FLAGS_avx2 -mavx2 -mfma -mbmi -mbmi2 -mf16c -mpopcnt -mlzcnt)
# AVX-512 as on Skylake-SP and Zen 4 and later: F, VL, BW, DQ, CD.
set(TESSERA_ISA_FLAGS_avx512 ${TESSERA_ISA_FLAGS_avx2} -mavx512f -mavx512vl -mavx512bw -mavx512dq -mavx512cd)
set(TESSERA_ISA_LEVEL_scalar 1)
set(TESSERA_ISA_LEVEL_sse4 2)
set(TESSERA_ISA_LEVEL_avx2 3)
set(TESSERA_ISA_LEVEL_avx512 4)

# tessera_isa_objects(<prefix> <sources>...): object libraries <prefix>_<isa>.
function(tessera_isa_objects prefix)
  foreach(isa IN LISTS TESSERA_ISAS)
    set(lib ${prefix}_${isa})
    add_library(${lib} OBJECT ${ARGN})
    # No implicit FMA contraction: a kernel's results must not depend on
    # what the compiler fused (SIMD levels agree bit for bit where the
    # arithmetic is the same; explicit fma() calls stay fused).
    target_compile_options(${lib} PRIVATE ${TESSERA_ISA_FLAGS_${isa}} -ffp-contract=off)
    target_compile_definitions(${lib} PRIVATE TESSERA_ISA_NS=isa_${isa} TESSERA_ISA_LEVEL=${TESSERA_ISA_LEVEL_${isa}})
    tessera_warnings(${lib})
  endforeach()
endfunction()
