# Helpers of cmake/TesseraInstall.cmake: the installed libraries find each
# other wherever the prefix is, and the CMake package has one component per
# library (find_package(tessera COMPONENTS engine) looks only for oneTBB and
# GLM). Call tessera_install_component() once per component, requirements
# first, then tessera_install_package().
include_guard(GLOBAL)
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
set(TESSERA_PACKAGE_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/tessera)

# tessera_install_rpath(<target> <install dir>): the installed <target> (a
# shared library or a program installed in <install dir>, relative to the
# prefix) finds the libraries beside it and those of ${CMAKE_INSTALL_LIBDIR}
# through $ORIGIN run paths: no LD_LIBRARY_PATH, any prefix. An executable's
# run path does not apply to the dependencies of its libraries, so each
# library needs its own.
function(tessera_install_rpath target dir)
  set(rpath "$ORIGIN")
  file(RELATIVE_PATH to_libdir "/prefix/${dir}" "/prefix/${CMAKE_INSTALL_LIBDIR}")
  if(NOT to_libdir STREQUAL "")
    list(APPEND rpath "$ORIGIN/${to_libdir}")
  endif()
  set_property(TARGET ${target} APPEND PROPERTY INSTALL_RPATH "${rpath}")
endfunction()

# tessera_install_component(<name> TARGETS <target>... [REQUIRES <component>...]
#     [PACKAGES <package>...] [MODULES <file>...] [DESTINATION <libdir>])
# Installs the targets (libraries into DESTINATION, default
# ${CMAKE_INSTALL_LIBDIR}) with their own export file, and records for the
# package's config file what loading the component takes: the components it
# REQUIRES (loaded before it), the PACKAGES its targets' usage requirements
# name (find_package(<package>) each), and MODULES, CMake files installed
# beside the config file and included after those packages are found.
function(tessera_install_component name)
  cmake_parse_arguments(C "" "DESTINATION" "TARGETS;REQUIRES;PACKAGES;MODULES" ${ARGN})
  if(NOT C_DESTINATION)
    set(C_DESTINATION ${CMAKE_INSTALL_LIBDIR})
  endif()
  get_property(declared GLOBAL PROPERTY TESSERA_PACKAGE_COMPONENTS)
  foreach(required IN LISTS C_REQUIRES)
    if(NOT required IN_LIST declared)
      message(FATAL_ERROR "tessera_install_component(${name}): declare component ${required} before it")
    endif()
  endforeach()
  foreach(target IN LISTS C_TARGETS)
    get_target_property(type ${target} TYPE)
    if(type STREQUAL "SHARED_LIBRARY")
      tessera_install_rpath(${target} ${C_DESTINATION})
    endif()
  endforeach()
  install(TARGETS ${C_TARGETS} EXPORT tessera_${name}_targets
    ARCHIVE DESTINATION ${C_DESTINATION}
    LIBRARY DESTINATION ${C_DESTINATION}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
    INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(EXPORT tessera_${name}_targets NAMESPACE tessera:: FILE tessera-${name}-targets.cmake
    DESTINATION ${TESSERA_PACKAGE_DESTINATION})
  if(C_MODULES)
    install(FILES ${C_MODULES} DESTINATION ${TESSERA_PACKAGE_DESTINATION})
  endif()
  set(module_names "")
  foreach(module IN LISTS C_MODULES)
    get_filename_component(module_name ${module} NAME)
    list(APPEND module_names ${module_name})
  endforeach()
  set_property(GLOBAL APPEND PROPERTY TESSERA_PACKAGE_COMPONENTS ${name})
  string(CONCAT entry "set(_tessera_${name}_requires \"${C_REQUIRES}\")\n"
    "set(_tessera_${name}_packages \"${C_PACKAGES}\")\n"
    "set(_tessera_${name}_modules \"${module_names}\")\n")
  set_property(GLOBAL APPEND_STRING PROPERTY TESSERA_PACKAGE_COMPONENT_TABLE "${entry}")
endfunction()

# tessera_install_package(): tesseraConfig.cmake (from cmake/tesseraConfig.cmake.in)
# and tesseraConfigVersion.cmake for the components declared so far.
function(tessera_install_package)
  get_property(TESSERA_PACKAGE_COMPONENTS GLOBAL PROPERTY TESSERA_PACKAGE_COMPONENTS)
  get_property(TESSERA_PACKAGE_COMPONENT_TABLE GLOBAL PROPERTY TESSERA_PACKAGE_COMPONENT_TABLE)
  configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/tesseraConfig.cmake.in
    ${PROJECT_BINARY_DIR}/tesseraConfig.cmake INSTALL_DESTINATION ${TESSERA_PACKAGE_DESTINATION})
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/tesseraConfigVersion.cmake
    COMPATIBILITY SameMinorVersion)
  install(FILES ${PROJECT_BINARY_DIR}/tesseraConfig.cmake ${PROJECT_BINARY_DIR}/tesseraConfigVersion.cmake
    DESTINATION ${TESSERA_PACKAGE_DESTINATION})
endfunction()
