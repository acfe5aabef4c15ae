# tessera_library(<name> OUTPUT <file name> SOURCES ... [ISA_PREFIX <prefix>]):
# compiles the sources once (OBJECT library <name>_objects, hidden symbol
# visibility: only TESSERA_API names are exported) and makes from the same
# objects a static library <name> and, with TESSERA_BUILD_SHARED, a shared
# library <name>_shared; both are called lib<file name>. ISA_PREFIX adds the
# per-instruction-set object libraries of tessera_isa_objects().
function(tessera_library name)
  cmake_parse_arguments(L "" "OUTPUT;ISA_PREFIX" "SOURCES" ${ARGN})
  add_library(${name}_objects OBJECT ${L_SOURCES})
  set_target_properties(${name}_objects PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  target_compile_definitions(${name}_objects PRIVATE TESSERA_BUILDING_LIBRARY)
  tessera_warnings(${name}_objects)
  set(objects $<TARGET_OBJECTS:${name}_objects>)
  if(L_ISA_PREFIX)
    foreach(isa IN LISTS TESSERA_ISAS)
      set_target_properties(${L_ISA_PREFIX}_${isa} PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
      list(APPEND objects $<TARGET_OBJECTS:${L_ISA_PREFIX}_${isa}>)
    endforeach()
  endif()
  add_library(${name} STATIC ${objects})
  set_target_properties(${name} PROPERTIES OUTPUT_NAME ${L_OUTPUT})
  if(TESSERA_BUILD_SHARED)
    add_library(${name}_shared SHARED ${objects})
    set_target_properties(${name}_shared PROPERTIES OUTPUT_NAME ${L_OUTPUT}
      VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
  endif()
endfunction()

# tessera_library_link(<name> <target_link_libraries arguments>...): the same
# usage requirements on the objects and on both libraries.
function(tessera_library_link name)
  target_link_libraries(${name}_objects ${ARGN})
  target_link_libraries(${name} ${ARGN})
  if(TARGET ${name}_shared)
    target_link_libraries(${name}_shared ${ARGN})
  endif()
endfunction()

function(tessera_library_include name)
  target_include_directories(${name}_objects ${ARGN})
  target_include_directories(${name} ${ARGN})
  if(TARGET ${name}_shared)
    target_include_directories(${name}_shared ${ARGN})
  endif()
endfunction()
