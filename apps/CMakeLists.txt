add_subdirectory(common)
add_subdirectory(dump)
add_subdirectory(examples)
add_subdirectory(report)
