# Header-only SIMD lane types: scalar, 4-wide SSE4.1, 8-wide AVX2+FMA, 16-wide AVX-512.
add_library(tessera_simd INTERFACE)
add_library(tessera::simd ALIAS tessera_simd)
target_include_directories(tessera_simd INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
