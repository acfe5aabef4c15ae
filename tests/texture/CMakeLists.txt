# Textures: the mip chain of tessera::Texture, and the sampler and texture
# environment of the tile kernels against a double-precision reference.
tessera_test(texture_mip_test SOURCES mip_chain_test.cpp LIBS tessera_engine_internal)
tessera_test(texture_sampling_test SOURCES sampling_test.cpp LIBS tessera_engine_internal)
