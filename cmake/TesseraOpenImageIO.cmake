# find_package(OpenImageIO) with a fix for Debian 12's package, whose imported
# target lists /usr/include/opencv4 even when OpenCV is not installed (CMake
# then refuses the target). Keep only include folders that exist.
find_package(OpenImageIO CONFIG REQUIRED)
foreach(prop INTERFACE_INCLUDE_DIRECTORIES INTERFACE_SYSTEM_INCLUDE_DIRECTORIES)
  get_target_property(dirs OpenImageIO::OpenImageIO ${prop})
  if(dirs)
    set(kept "")
    foreach(d IN LISTS dirs)
      if(EXISTS "${d}")
        list(APPEND kept "${d}")
      endif()
    endforeach()
    set_target_properties(OpenImageIO::OpenImageIO PROPERTIES ${prop} "${kept}")
  endif()
endforeach()
