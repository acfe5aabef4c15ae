# Tests of the raster area: setup (clipping, culling), binner, tile rasterizer.
tessera_test(raster_coverage_test SOURCES coverage_test.cpp LIBS tessera_engine_internal)
tessera_test(raster_watertight_test SOURCES watertight_test.cpp LIBS tessera_engine_internal)
tessera_test(raster_guard_band_test SOURCES guard_band_test.cpp LIBS tessera_engine_internal)
tessera_test(raster_clip_cull_test SOURCES clip_cull_test.cpp LIBS tessera_engine_internal)
tessera_test(raster_pixel_test SOURCES pixel_test.cpp LIBS tessera_engine_internal)
tessera_test(raster_determinism_test SOURCES determinism_test.cpp LIBS tessera_engine_internal LABELS threads)
tessera_test(raster_hierarchical_test SOURCES hierarchical_test.cpp LIBS tessera_engine_internal)
tessera_test(raster_setup_paths_test SOURCES setup_paths_test.cpp LIBS tessera_engine_internal)
