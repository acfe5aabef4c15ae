find_package(OpenImageIO REQUIRED)
add_subdirectory(dump)
