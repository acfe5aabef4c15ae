# Tests of the vertex area: the kernels of every instruction set against an
# independent double-precision evaluation of pipeline.md sections 1 and 2.
tessera_test(vertex_test
  SOURCES vertex_kernel_test.cpp vertex_edge_test.cpp vertex_variant_test.cpp lighting_double_test.cpp
  LIBS tessera_engine_internal)
