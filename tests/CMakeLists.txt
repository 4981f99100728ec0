# Tests: unit/<library>/ (label unit) and validation/ (label validation).
find_package(GTest REQUIRED CONFIG)
include(GoogleTest)

# trackbed_add_gtest(NAME LABEL unit|validation SOURCES ... [LIBRARIES ...] [TIMEOUT s])
function(trackbed_add_gtest NAME)
  cmake_parse_arguments(ARG "" "LABEL;TIMEOUT" "SOURCES;LIBRARIES" ${ARGN})
  if(NOT ARG_LABEL)
    set(ARG_LABEL unit)
  endif()
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 600)
  endif()
  add_executable(${NAME} ${ARG_SOURCES})
  # tests/common: helpers shared by tests of several folders (cli_run.h).
  target_include_directories(${NAME} PRIVATE ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/common)
  target_link_libraries(${NAME} PRIVATE ${ARG_LIBRARIES} GTest::gtest GTest::gtest_main
    trackbed_warnings)
  target_compile_definitions(${NAME} PRIVATE
    TRACKBED_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    TRACKBED_BINARY_DIR="${PROJECT_BINARY_DIR}")
  add_test(NAME ${NAME} COMMAND ${NAME})
  set_tests_properties(${NAME} PROPERTIES LABELS ${ARG_LABEL} TIMEOUT ${ARG_TIMEOUT})
endfunction()

file(GLOB TEST_DIRS LIST_DIRECTORIES true CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/unit/* ${CMAKE_CURRENT_SOURCE_DIR}/validation)
foreach(dir ${TEST_DIRS})
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/robustness/CMakeLists.txt)
  add_subdirectory(robustness)
endif()
# The Python module's tests (pytest, label unit).
add_subdirectory(python)
