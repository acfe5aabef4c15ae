# The GL ES 1.1 facade: GL semantics and errors, and byte-identical frames
# against the native API.
tessera_test(tessera_gles1_test SOURCES facade_test.cpp errors_test.cpp texture_test.cpp fog_alpha_scissor_test.cpp
  state_queries_test.cpp drawing_test.cpp random_calls_test.cpp LIBS tessera_gles1 tessera_scene)
