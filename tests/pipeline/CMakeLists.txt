# End-to-end tests: the public API, determinism, the frame dumper.
tessera_test(tessera_device_test SOURCES device_test.cpp LIBS tessera_engine LABELS threads)
tessera_test(tessera_points_lines_test SOURCES points_lines_test.cpp LIBS tessera_engine)
# Frames in batches (DeviceOptions::bin_budget_bytes): same bytes as one batch.
tessera_test(tessera_batches_test SOURCES batches_test.cpp LIBS tessera_engine LABELS threads)
tessera_test(tessera_determinism_test SOURCES determinism_test.cpp LIBS tessera_scene LABELS threads)
tessera_test(tessera_fog_test SOURCES fog_test.cpp LIBS tessera_engine)
tessera_test(tessera_alpha_scissor_test SOURCES alpha_scissor_test.cpp LIBS tessera_engine LABELS threads)
if(TARGET tessera-dump)
  tessera_test(tessera_dump_cli_test SOURCES dump_cli_test.cpp LIBS tessera_scene)
  target_compile_definitions(tessera_dump_cli_test PRIVATE TESSERA_DUMP_EXE="$<TARGET_FILE:tessera-dump>")
  add_dependencies(tessera_dump_cli_test tessera-dump)
endif()
# DeviceOptions' speed knobs that move pixels: affine interpolation, 4-bit subpixels.
tessera_test(tessera_speed_knobs_test SOURCES speed_knobs_test.cpp LIBS tessera_engine)
tessera_test(tessera_texture_draw_test SOURCES texture_draw_test.cpp LIBS tessera_engine)
# GL ES 1.1's framebuffer stages: viewport, depth range, polygon offset,
# blend factors, color mask, logic op, stencil.
tessera_test(tessera_viewport_test SOURCES viewport_test.cpp LIBS tessera_engine)
tessera_test(tessera_framebuffer_ops_test SOURCES framebuffer_ops_test.cpp LIBS tessera_engine)
