find_package(OpenImageIO REQUIRED)
add_subdirectory(common)
add_subdirectory(dump)
