add_executable(tessera-dump main.cpp)
target_link_libraries(tessera-dump PRIVATE tessera_scene tessera_image_io)
tessera_warnings(tessera-dump)
