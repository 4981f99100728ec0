# Plugin host tests. The plugins they load are built here, into a directory of their own
# (not the build tree's plugin directory, so `trackbed list` never sees them).
set(TEST_PLUGIN_DIR "${CMAKE_CURRENT_BINARY_DIR}/test_plugins")
trackbed_add_plugin(test_good SOURCES good_plugin.cpp
  OUTPUT_DIRECTORY "${TEST_PLUGIN_DIR}" NO_INSTALL)
trackbed_add_plugin(test_wrong_api SOURCES mismatched_plugin.cpp
  OUTPUT_DIRECTORY "${TEST_PLUGIN_DIR}" NO_INSTALL)
target_compile_definitions(test_wrong_api PRIVATE TEST_WRONG_API_VERSION)
trackbed_add_plugin(test_wrong_tag SOURCES mismatched_plugin.cpp
  OUTPUT_DIRECTORY "${TEST_PLUGIN_DIR}" NO_INSTALL)
target_compile_definitions(test_wrong_tag PRIVATE TEST_WRONG_BUILD_TAG)
trackbed_add_plugin(test_throwing SOURCES throwing_plugin.cpp
  OUTPUT_DIRECTORY "${TEST_PLUGIN_DIR}" NO_INSTALL)
trackbed_add_plugin(test_no_entry SOURCES no_entry_plugin.cpp
  OUTPUT_DIRECTORY "${TEST_PLUGIN_DIR}" NO_INSTALL)
set(test_plugins test_good test_wrong_api test_wrong_tag test_throwing test_no_entry)

trackbed_add_gtest(test_plugin_host LABEL unit
  SOURCES test_plugin_host.cpp test_registry.cpp
  LIBRARIES trackbed_framework)
target_compile_definitions(test_plugin_host PRIVATE TEST_PLUGIN_DIR="${TEST_PLUGIN_DIR}")
add_dependencies(test_plugin_host ${test_plugins})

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
    -P ${CMAKE_CURRENT_SOURCE_DIR}/out_of_tree_test.cmake)
set_tests_properties(test_plugin_out_of_tree PROPERTIES LABELS unit TIMEOUT 600)
