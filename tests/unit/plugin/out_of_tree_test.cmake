# The out-of-tree example plugin against an installed trackbed, as a user would do it:
#   1. install this build tree into a fresh prefix (cmake --install: copies, no rebuild);
#   2. configure and build examples/out-of-tree-plugin with find_package(trackbed) from there;
#   3. run the installed `trackbed list --json` with TRACKBED_PLUGIN_PATH naming the plugin's
#      build directory, and check the plugin loaded and registered its scenario;
#   4. check that the installed heavy-haul-study plugin reads the study's tables installed
#      beside it (STUDY_REPORT_TEST, with the installed table replaced by made-up values).
# Run by CTest (see CMakeLists.txt); arguments: TRACKBED_BINARY_DIR, EXAMPLE_SOURCE_DIR,
# WORK_DIR, BUILD_TYPE, CCACHE_PROGRAM (may be empty), INSTALL_LIBDIR, STUDY_REPORT_TEST.
cmake_minimum_required(VERSION 3.22)

foreach(required TRACKBED_BINARY_DIR EXAMPLE_SOURCE_DIR WORK_DIR INSTALL_LIBDIR STUDY_REPORT_TEST)
  if(NOT ${required})
    message(FATAL_ERROR "out_of_tree_test.cmake: ${required} not given")
  endif()
endforeach()
if(NOT BUILD_TYPE)
  set(BUILD_TYPE Release)
endif()

function(run_step what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "${what} failed (${status}):\n${out}\n${err}")
  endif()
  set(step_output "${out}" PARENT_SCOPE)
endfunction()

set(prefix "${WORK_DIR}/prefix")
set(build "${WORK_DIR}/build")
file(REMOVE_RECURSE "${prefix}" "${build}")

# 1. Install.
run_step("installing trackbed into ${prefix}"
  "${CMAKE_COMMAND}" --install "${TRACKBED_BINARY_DIR}" --prefix "${prefix}")
if(NOT EXISTS "${prefix}/bin/trackbed")
  message(FATAL_ERROR "the install gave no ${prefix}/bin/trackbed")
endif()

# 2. Configure and build the example against the installed package only.
set(launcher "")
if(CCACHE_PROGRAM)
  set(launcher "-DCMAKE_CXX_COMPILER_LAUNCHER=${CCACHE_PROGRAM}")
endif()
run_step("configuring the example"
  "${CMAKE_COMMAND}" -S "${EXAMPLE_SOURCE_DIR}" -B "${build}"
  "-DCMAKE_BUILD_TYPE=${BUILD_TYPE}" "-DCMAKE_PREFIX_PATH=${prefix}"
  -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF ${launcher})
file(STRINGS "${build}/CMakeCache.txt" found_dir REGEX "^trackbed_DIR:")
if(NOT found_dir MATCHES "${prefix}/")
  message(FATAL_ERROR "the example found trackbed elsewhere than the test prefix: ${found_dir}")
endif()
run_step("building the example" "${CMAKE_COMMAND}" --build "${build}")
set(plugin "${build}/plugins/libtrackbed_speed_ladder.so")
if(NOT EXISTS "${plugin}")
  message(FATAL_ERROR "the example built no ${plugin}")
endif()

# 3. Load it with the installed trackbed.
run_step("trackbed list --json"
  "${CMAKE_COMMAND}" -E env "TRACKBED_PLUGIN_PATH=${build}/plugins"
  "${prefix}/bin/trackbed" list --json)
set(listing "${step_output}")

string(JSON refused_count LENGTH "${listing}" refused_plugins)
if(NOT refused_count EQUAL 0)
  string(JSON refused GET "${listing}" refused_plugins)
  message(FATAL_ERROR "the installed trackbed refused plugins: ${refused}")
endif()
set(loaded_example OFF)
string(JSON plugin_count LENGTH "${listing}" plugins)
if(plugin_count GREATER 0)
  math(EXPR last "${plugin_count} - 1")
  foreach(i RANGE ${last})
    string(JSON file GET "${listing}" plugins ${i} file)
    string(JSON origin GET "${listing}" plugins ${i} origin)
    if(file STREQUAL plugin AND origin STREQUAL "TRACKBED_PLUGIN_PATH")
      set(loaded_example ON)
    elseif(NOT file MATCHES "^${prefix}/")
      message(FATAL_ERROR "the installed trackbed loaded a plugin from outside the prefix "
                          "and TRACKBED_PLUGIN_PATH: ${file}")
    endif()
  endforeach()
endif()
if(NOT loaded_example)
  message(FATAL_ERROR "the installed trackbed did not load ${plugin}:\n${listing}")
endif()

set(found_scenario OFF)
string(JSON scenario_count LENGTH "${listing}" scenarios)
math(EXPR last "${scenario_count} - 1")
foreach(i RANGE ${last})
  string(JSON name GET "${listing}" scenarios ${i} name)
  string(JSON file GET "${listing}" scenarios ${i} file)
  if(name STREQUAL "speed-ladder" AND file STREQUAL plugin)
    set(found_scenario ON)
  endif()
endforeach()
if(NOT found_scenario)
  message(FATAL_ERROR "scenario 'speed-ladder' from ${plugin} is not listed:\n${listing}")
endif()

# The installed trackbed looks in its own prefix, not in the build tree.
string(JSON path_count LENGTH "${listing}" plugin_path)
math(EXPR last "${path_count} - 1")
foreach(i RANGE ${last})
  string(JSON origin GET "${listing}" plugin_path ${i} origin)
  if(origin STREQUAL "build tree")
    message(FATAL_ERROR "the installed trackbed searches the build tree:\n${listing}")
  endif()
endforeach()
message(STATUS "out-of-tree plugin ${plugin} built against ${prefix} and loaded")

# 4. The installed study plugin and its tables. The installed table is replaced by made-up
# values: a plugin reading the source tree's table instead would report the study's.
set(study_tables "${prefix}/${INSTALL_LIBDIR}/trackbed/plugins/heavy-haul-study/reference")
foreach(table depth_profile_30t_100kmh.csv speed_sweep_30t.csv)
  if(NOT EXISTS "${study_tables}/${table}")
    message(FATAL_ERROR "the install gave no ${study_tables}/${table}")
  endif()
endforeach()
file(WRITE "${study_tables}/depth_profile_30t_100kmh.csv"
  "# made up by out_of_tree_test.cmake\n"
  "depth_m,max_vertical_stress_kPa,max_vertical_acceleration_m_s2\n0.00,123.4,5.678\n")
run_step("the installed heavy-haul-study report"
  "${CMAKE_COMMAND}" -E env
  "TRACKBED_TEST_STUDY_PLUGIN_DIR=${prefix}/${INSTALL_LIBDIR}/trackbed/plugins"
  "TRACKBED_TEST_STUDY_REFERENCE=${study_tables}/depth_profile_30t_100kmh.csv"
  "${STUDY_REPORT_TEST}")
message(STATUS "the installed heavy-haul-study plugin reads ${study_tables}")
