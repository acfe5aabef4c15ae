# End-to-end tests: the public API, determinism, the frame dumper.
tessera_test(tessera_device_test SOURCES device_test.cpp LIBS tessera_engine LABELS threads)
tessera_test(tessera_points_lines_test SOURCES points_lines_test.cpp LIBS tessera_engine)
# Frames in batches (DeviceOptions::bin_budget_bytes): same bytes as one batch.
tessera_test(tessera_batches_test SOURCES batches_test.cpp LIBS tessera_engine LABELS threads)
tessera_test(tessera_determinism_test SOURCES determinism_test.cpp LIBS tessera_scene LABELS threads)
tessera_test(tessera_fog_test SOURCES fog_test.cpp LIBS tessera_engine)
tessera_test(tessera_alpha_scissor_test SOURCES alpha_scissor_test.cpp LIBS tessera_engine LABELS threads)
if(TARGET tessera-dump)
  tessera_test(tessera_dump_cli_test SOURCES dump_cli_test.cpp LIBS tessera_scene OpenImageIO::OpenImageIO)
  target_compile_definitions(tessera_dump_cli_test PRIVATE TESSERA_DUMP_EXE="$<TARGET_FILE:tessera-dump>")
  add_dependencies(tessera_dump_cli_test tessera-dump)
endif()
# DeviceOptions' speed knobs that move pixels: affine interpolation, 4-bit subpixels.
tessera_test(tessera_speed_knobs_test SOURCES speed_knobs_test.cpp LIBS tessera_engine)
tessera_test(tessera_texture_draw_test SOURCES texture_draw_test.cpp LIBS tessera_engine)
# Allocation failures (support/allocation_limit.cpp replaces operator new,
# hence an executable of its own): Device::finish() and GL_OUT_OF_MEMORY.
tessera_test(tessera_out_of_memory_test SOURCES out_of_memory_test.cpp ../support/allocation_limit.cpp
             LIBS tessera_gles1)
# API misuses that must not compile (api_misuse.cpp): each is an object
# library outside `all`, and its test builds it and expects the compiler's
# diagnostic (gcc's and clang's wording). The correct uses build normally.
add_library(tessera_api_uses OBJECT api_misuse.cpp)
target_link_libraries(tessera_api_uses PRIVATE tessera_engine)
tessera_warnings(tessera_api_uses)
set(TESSERA_MISUSE_DIAGNOSTIC_TEMPORARY_FRAME "deleted (member )?function")
set(TESSERA_MISUSE_DIAGNOSTIC_DROPPED_FENCE "nodiscard")
foreach(misuse TEMPORARY_FRAME DROPPED_FENCE)
  string(TOLOWER ${misuse} name)
  set(target tessera_api_misuse_${name})
  add_library(${target} OBJECT EXCLUDE_FROM_ALL api_misuse.cpp)
  target_link_libraries(${target} PRIVATE tessera_engine)
  target_compile_definitions(${target} PRIVATE TESSERA_MISUSE_${misuse})
  target_compile_options(${target} PRIVATE -Werror=unused-result)
  add_test(NAME ${target} COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target ${target})
  # One build of the tree at a time.
  set_tests_properties(${target} PROPERTIES LABELS unit RESOURCE_LOCK tessera_build_tree
    PASS_REGULAR_EXPRESSION "${TESSERA_MISUSE_DIAGNOSTIC_${misuse}}")
endforeach()
# GL ES 1.1's framebuffer stages: viewport, depth range, polygon offset,
# blend factors, color mask, logic op, stencil.
tessera_test(tessera_viewport_test SOURCES viewport_test.cpp LIBS tessera_engine)
tessera_test(tessera_framebuffer_ops_test SOURCES framebuffer_ops_test.cpp LIBS tessera_engine)
