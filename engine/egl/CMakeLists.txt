# libEGL.so.1: EGL 1.4 over tessera's GL ES 1.1 contexts, beside
# libGLESv1_CM.so.1 in the private folder lib/tessera/ (see
# engine/gles1/CMakeLists.txt). Window surfaces need libX11; without it the
# library is built with pbuffer and surfaceless contexts only.
if(NOT TESSERA_BUILD_SHARED)
  return()
endif()
# Xlib alone: FindX11 also looks for Fontconfig through pkg-config, which a
# parent project that adds tessera may have disabled.
find_path(TESSERA_XLIB_INCLUDE_DIR X11/Xlib.h)
find_library(TESSERA_XLIB_LIBRARY X11)

add_library(tessera_EGL SHARED config.cpp display.cpp state.cpp entry_points.cpp x11_window.cpp)
set_target_properties(tessera_EGL PROPERTIES OUTPUT_NAME EGL VERSION 1.4.0 SOVERSION 1
  LIBRARY_OUTPUT_DIRECTORY ${TESSERA_PRIVATE_LIBDIR} EXPORT_NAME EGL
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
# eglplatform.h: native handles as void* and uintptr_t, Xlib only in x11_window.cpp.
# EGLAPI is empty on Linux (khrplatform.h): exported explicitly, the rest is hidden.
target_compile_definitions(tessera_EGL PRIVATE EGL_NO_X11 TESSERA_VERSION="${PROJECT_VERSION}"
  [[EGLAPI=__attribute__((visibility("default")))]])
target_include_directories(tessera_EGL PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tessera_EGL PUBLIC tessera_GLESv1_CM PRIVATE tessera_engine_shared ${CMAKE_DL_LIBS})
if(TESSERA_XLIB_INCLUDE_DIR AND TESSERA_XLIB_LIBRARY)
  target_compile_definitions(tessera_EGL PRIVATE TESSERA_EGL_X11)
  target_include_directories(tessera_EGL SYSTEM PRIVATE ${TESSERA_XLIB_INCLUDE_DIR})
  target_link_libraries(tessera_EGL PRIVATE ${TESSERA_XLIB_LIBRARY})
endif()
tessera_warnings(tessera_EGL)
add_library(tessera::EGL ALIAS tessera_EGL)

# Installed into lib/tessera/ (cmake/TesseraInstall.cmake: component egl,
# target tessera::EGL) with the pkg-config file tessera-egl.
include(GNUInstallDirs)
configure_file(${PROJECT_SOURCE_DIR}/cmake/tessera-egl.pc.in ${PROJECT_BINARY_DIR}/tessera-egl.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/tessera-egl.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
