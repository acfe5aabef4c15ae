# Stiff and extreme cases: each test asserts a property (same pixels as an
# exact pre-clip, crack-free coverage, counted drops, finite lit colors), not
# only that nothing crashes.
tessera_test(stiff_clip_test SOURCES eye_plane_test.cpp guard_band_test.cpp depth_range_test.cpp
  degenerate_test.cpp LIBS tessera_engine LABELS threads)
tessera_test(stiff_lighting_test SOURCES lighting_extremes_test.cpp LIBS tessera_scene)
tessera_test(stiff_mesh_files_test SOURCES mesh_files_test.cpp LIBS tessera_scene)
tessera_test(stiff_sizes_test SOURCES extreme_sizes_test.cpp LIBS tessera_engine)
tessera_test(stiff_watertight_test SOURCES watertight_models_test.cpp LIBS tessera_scene)
tessera_test(stiff_points_lines_test SOURCES points_lines_test.cpp LIBS tessera_engine LABELS threads)
