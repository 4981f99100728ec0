# Plugin host tests. The plugins they load are built here, into a directory of their own
# (not the build tree's plugin directory, so `trackbed list` never sees them).
set(TEST_PLUGIN_DIR "${CMAKE_CURRENT_BINARY_DIR}/test_plugins")
trackbed_add_plugin(test_good SOURCES good_plugin.cpp
  OUTPUT_DIRECTORY "${TEST_PLUGIN_DIR}" NO_INSTALL)
# Hand-written entry points: the first generation's, another API version, another build tag.
foreach(mismatch OLD_GENERATION WRONG_API_VERSION WRONG_BUILD_TAG)
  string(TOLOWER "test_${mismatch}" target)
  trackbed_add_plugin(${target} SOURCES mismatched_plugin.cpp
    OUTPUT_DIRECTORY "${TEST_PLUGIN_DIR}" NO_INSTALL)
  target_compile_definitions(${target} PRIVATE TEST_${mismatch})
endforeach()
trackbed_add_plugin(test_throwing SOURCES throwing_plugin.cpp
  OUTPUT_DIRECTORY "${TEST_PLUGIN_DIR}" NO_INSTALL)
trackbed_add_plugin(test_no_entry SOURCES no_entry_plugin.cpp
  OUTPUT_DIRECTORY "${TEST_PLUGIN_DIR}" NO_INSTALL)

# A plugin built against changed API headers: at build time framework/api is copied to
# changed_api/framework/api, one declaration is appended to scenario.h, and the copy gets its
# own api_version.h from the same script as trackbed's (TrackbedApiVersion.cmake). The plugin
# sees the copy first on its include path. Rebuilt whenever an API header changes.
include(TrackbedApiVersion)
set(CHANGED_API_ROOT "${CMAKE_CURRENT_BINARY_DIR}/changed_api")
set(changed_api_dir "${CHANGED_API_ROOT}/framework/api")
file(GLOB api_headers CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/framework/api/*.h")
set(changed_api_headers "")
foreach(header IN LISTS api_headers)
  get_filename_component(name "${header}" NAME)
  list(APPEND changed_api_headers "${changed_api_dir}/${name}")
endforeach()
add_custom_command(OUTPUT ${changed_api_headers}
  COMMAND "${CMAKE_COMMAND}" "-DAPI_DIR=${PROJECT_SOURCE_DIR}/framework/api"
          "-DOUT_DIR=${changed_api_dir}" -DCHANGED=scenario.h
          -P "${CMAKE_CURRENT_SOURCE_DIR}/copy_changed_api.cmake"
  DEPENDS ${api_headers} "${CMAKE_CURRENT_SOURCE_DIR}/copy_changed_api.cmake"
  COMMENT "Copy of framework/api with one declaration added"
  VERBATIM)
trackbed_add_api_version(TARGET test_changed_api_version API_DIR "${changed_api_dir}"
  OUTPUT "${changed_api_dir}/api_version.h" DEPENDS ${changed_api_headers})
trackbed_add_plugin(test_changed_api SOURCES refused_plugin.cpp
  OUTPUT_DIRECTORY "${TEST_PLUGIN_DIR}" NO_INSTALL)
target_compile_definitions(test_changed_api PRIVATE TEST_CHANGED_API)
target_include_directories(test_changed_api BEFORE PRIVATE "${CHANGED_API_ROOT}")
add_dependencies(test_changed_api test_changed_api_version)

# A plugin built with libstdc++'s debug containers: the build tag must tell it apart.
trackbed_add_plugin(test_debug_containers SOURCES refused_plugin.cpp
  OUTPUT_DIRECTORY "${TEST_PLUGIN_DIR}" NO_INSTALL)
target_compile_definitions(test_debug_containers PRIVATE TEST_DEBUG_CONTAINERS _GLIBCXX_DEBUG)

set(test_plugins test_good test_old_generation test_wrong_api_version test_wrong_build_tag test_throwing
  test_no_entry test_changed_api test_debug_containers)

# A plugin that throws each kind of exception from a scenario, a coupling and a factory (the
# boundary test); in a directory of its own so the load-all test above sees only its plugins.
set(BOUNDARY_PLUGIN_DIR "${CMAKE_CURRENT_BINARY_DIR}/boundary_plugins")
trackbed_add_plugin(test_faulty SOURCES faulty_plugin.cpp
  OUTPUT_DIRECTORY "${BOUNDARY_PLUGIN_DIR}" NO_INSTALL)

trackbed_add_gtest(test_plugin_host LABEL unit
  SOURCES test_plugin_host.cpp test_registry.cpp test_plugin_boundary.cpp
  # SimTKsimbody: the boundary test builds a SimTK::State itself.
  LIBRARIES trackbed_framework SimTKsimbody)
target_compile_definitions(test_plugin_host PRIVATE TEST_PLUGIN_DIR="${TEST_PLUGIN_DIR}"
  BOUNDARY_PLUGIN_DIR="${BOUNDARY_PLUGIN_DIR}"
  CHANGED_API_VERSION_HEADER="${changed_api_dir}/api_version.h")
add_dependencies(test_plugin_host ${test_plugins} test_faulty)

# The out-of-tree example, built against an installed trackbed. See out_of_tree_test.cmake.
# It needs the install rules; the top-level CMakeLists.txt includes them too (include_guard
# makes the second include a no-op), this include only makes the test independent of order.
# Label unit: it takes seconds (an install is a copy; the example is one small file, cached by
# ccache) and it is the only check of the installed package, so it runs with every test run.
include(TrackbedInstall)
add_test(NAME test_plugin_out_of_tree
  COMMAND ${CMAKE_COMMAND}
    -DTRACKBED_BINARY_DIR=${PROJECT_BINARY_DIR}
    -DEXAMPLE_SOURCE_DIR=${PROJECT_SOURCE_DIR}/examples/out-of-tree-plugin
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/out_of_tree
    -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
    -DCCACHE_PROGRAM=${CCACHE_PROGRAM}
    -DINSTALL_LIBDIR=${CMAKE_INSTALL_LIBDIR}
    -DSTUDY_REPORT_TEST=$<TARGET_FILE:test_heavy_haul_study_report>
    -P ${CMAKE_CURRENT_SOURCE_DIR}/out_of_tree_test.cmake)
set_tests_properties(test_plugin_out_of_tree PROPERTIES LABELS unit TIMEOUT 600)

# The build's API version matches the API headers as they are now.
add_test(NAME test_plugin_api_version_current
  COMMAND ${CMAKE_COMMAND}
    -DSCRIPT=${PROJECT_SOURCE_DIR}/cmake/write_api_version.cmake
    -DAPI_DIR=${PROJECT_SOURCE_DIR}/framework/api
    -DBUILT_HEADER=${TRACKBED_API_VERSION_HEADER}
    -DTRACKBED_RELEASE=${PROJECT_VERSION}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/api_version_check
    -P ${CMAKE_CURRENT_SOURCE_DIR}/api_version_current_test.cmake)
set_tests_properties(test_plugin_api_version_current PROPERTIES LABELS unit)
