trackbed_add_gtest(test_framework_parameters LABEL unit SOURCES test_parameters.cpp test_case_output.cpp
  LIBRARIES trackbed_framework)
