# The model-code version follows the model code: cmake/TrackbedModelCodeVersion.cmake run on
# a copy of the listed sources gives the build's version (so it depends on contents, not on
# where the tree is), and a copy in which one constant of the hexahedron element or of the
# probe stress recovery is altered gives another version, hence other cache keys.
#
#   cmake -DSCRIPT=... -DSOURCE_ROOT=... -DSOURCE_LIST=... -DBUILD_VERSION_SOURCE=...
#         -DWORK_DIR=... -P model_code_version_test.cmake
cmake_minimum_required(VERSION 3.22)

include("${SOURCE_LIST}")
file(REMOVE_RECURSE "${WORK_DIR}")

# The version a generated source states on its first line.
function(read_version file out)
  file(STRINGS "${file}" first LIMIT_COUNT 1)
  string(REGEX MATCH "^// model code version ([0-9a-f]+)$" line "${first}")
  set(version "${CMAKE_MATCH_1}")
  string(LENGTH "${version}" length)
  if(NOT line OR NOT length EQUAL 16)
    message(FATAL_ERROR "${file}: first line '${first}' does not state a 16-digit version")
  endif()
  set(${out} "${version}" PARENT_SCOPE)
endfunction()

# Copies the listed sources to WORK_DIR/<name>, replaces `from` by `to` in `path` (if given)
# and returns the version the script computes for the copy.
function(version_of_copy name path from to out)
  set(root "${WORK_DIR}/${name}")
  foreach(source IN LISTS TRACKBED_MODEL_CODE_SOURCES)
    configure_file("${SOURCE_ROOT}/${source}" "${root}/${source}" COPYONLY)
  endforeach()
  if(path)
    file(READ "${root}/${path}" text)
    string(REPLACE "${from}" "${to}" altered "${text}")
    if(altered STREQUAL text)
      message(FATAL_ERROR "${path} no longer contains '${from}': choose another constant here")
    endif()
    file(WRITE "${root}/${path}" "${altered}")
  endif()
  execute_process(COMMAND "${CMAKE_COMMAND}" -DSOURCE_ROOT=${root} -DSOURCE_LIST=${SOURCE_LIST}
                          -DOUTPUT=${root}/model_code_version.cpp -P "${SCRIPT}"
                  RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "the version script failed on ${root}: ${err}")
  endif()
  read_version("${root}/model_code_version.cpp" version)
  set(${out} "${version}" PARENT_SCOPE)
endfunction()

read_version("${BUILD_VERSION_SOURCE}" built)
version_of_copy(unchanged "" "" "" unchanged)
if(NOT unchanged STREQUAL built)
  message(FATAL_ERROR "a copy of the unchanged sources has version ${unchanged}, the build "
                      "${built}: the version depends on more than the files' names and bytes "
                      "(or the build is older than the sources)")
endif()

# A different quadrature (the two-point Gauss abscissa 1/√3 replaced by 1/2).
version_of_copy(element track/hexahedron_element.cpp
                "kGauss = 0.57735026918962576451" "kGauss = 0.5" element)
# A different probe of the neighbouring element in the σzz recovery.
version_of_copy(recovery track/probe_recovery.cpp
                "gap = 1e-6 * (ext.top" "gap = 1e-3 * (ext.top" recovery)
foreach(case element recovery)
  if(${case} STREQUAL built)
    message(FATAL_ERROR "altering the ${case} code left the version at ${built}")
  endif()
endforeach()
if(element STREQUAL recovery)
  message(FATAL_ERROR "two different alterations gave one version ${element}")
endif()
message(STATUS "model code version ${built}; altered element ${element}, "
               "altered recovery ${recovery}")
file(REMOVE_RECURSE "${WORK_DIR}")
