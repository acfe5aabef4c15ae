# A clone is the whole project: run as
#   cmake -DROOT=<source dir> -P check_self_contained.cmake
# and it fails, naming each offence, when
# - a relative link of README.md, docs/*.md or models/README.md points at a
#   file that does not exist in the repository, or outside it;
# - a public header or a document refers to ../shared/ or cites an issue
#   number ("issue 6");
# - a scene of apps/scenes or tests/data/conformance reads a file (mesh,
#   texture) outside the repository.
cmake_minimum_required(VERSION 3.22)
if(NOT ROOT)
  message(FATAL_ERROR "usage: cmake -DROOT=<source dir> -P check_self_contained.cmake")
endif()
get_filename_component(ROOT "${ROOT}" ABSOLUTE)
set(problems "")

function(inside_repo path out)
  string(FIND "${path}/" "${ROOT}/" at)
  if(at EQUAL 0)
    set(${out} TRUE PARENT_SCOPE)
  else()
    set(${out} FALSE PARENT_SCOPE)
  endif()
endfunction()

file(GLOB documents ${ROOT}/README.md ${ROOT}/docs/*.md ${ROOT}/models/README.md)
foreach(doc IN LISTS documents)
  file(READ "${doc}" text)
  get_filename_component(dir "${doc}" DIRECTORY)
  # Markdown links "[text](target)"; brackets would confuse CMake's lists.
  string(REPLACE "](" "<link>" text "${text}")
  string(REPLACE "[" "<" text "${text}")
  string(REPLACE "]" ">" text "${text}")
  string(REGEX MATCHALL "<link>[^)# ]+" links "${text}")
  foreach(link IN LISTS links)
    string(SUBSTRING "${link}" 6 -1 target)
    if(target MATCHES "^[a-z]+:")
      continue()  # an absolute URL
    endif()
    get_filename_component(resolved "${dir}/${target}" ABSOLUTE)
    inside_repo("${resolved}" inside)
    if(NOT inside OR NOT EXISTS "${resolved}")
      list(APPEND problems "${doc}: link to ${target}, which is not a file of the repository")
    endif()
  endforeach()
endforeach()

file(GLOB_RECURSE headers ${ROOT}/engine/include/*.h)
foreach(file IN LISTS headers documents)
  # A ';' in a line would split it into list elements: read it as ','.
  file(READ "${file}" text)
  string(REPLACE ";" "," text "${text}")
  string(REGEX MATCHALL "[^\n]*(\\.\\./shared/|[Ii]ssues? [0-9])[^\n]*" lines "${text}")
  foreach(line IN LISTS lines)
    string(STRIP "${line}" line)
    list(APPEND problems "${file}: refers to something outside the project: ${line}")
  endforeach()
endforeach()

file(GLOB scenes ${ROOT}/apps/scenes/*.json ${ROOT}/tests/data/conformance/*.json)
foreach(scene IN LISTS scenes)
  file(READ "${scene}" text)
  get_filename_component(dir "${scene}" DIRECTORY)
  string(REGEX MATCHALL "\"file\": *\"[^\"]+\"" refs "${text}")
  foreach(ref IN LISTS refs)
    string(REGEX REPLACE "\"file\": *\"([^\"]+)\"" "\\1" target "${ref}")
    get_filename_component(resolved "${target}" ABSOLUTE BASE_DIR "${dir}")
    inside_repo("${resolved}" inside)
    if(NOT inside OR NOT EXISTS "${resolved}")
      list(APPEND problems "${scene}: reads ${target}, which is not a file of the repository")
    endif()
  endforeach()
endforeach()

if(problems)
  list(JOIN problems "\n  " report)
  message(FATAL_ERROR "the repository is not self-contained:\n  ${report}")
endif()
message(STATUS "README, docs, public headers and scenes refer only to files of the repository")
