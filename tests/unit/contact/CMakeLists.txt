trackbed_add_gtest(test_contact_hertz LABEL unit SOURCES test_hertz_contact.cpp test_hertz_ellipse.cpp
  LIBRARIES trackbed_contact)
trackbed_add_gtest(test_contact_kalker_creep LABEL unit SOURCES test_kalker_creep.cpp
  LIBRARIES trackbed_contact)
trackbed_add_gtest(test_contact_irregularity LABEL unit SOURCES test_irregularity.cpp test_sato_continuity.cpp
  LIBRARIES trackbed_contact)
trackbed_add_gtest(test_contact_band_pass LABEL unit SOURCES test_band_pass.cpp
  LIBRARIES trackbed_contact)
trackbed_add_gtest(test_contact_discrete_defects LABEL unit SOURCES test_discrete_defects.cpp
  LIBRARIES trackbed_contact)

# Bad input to `trackbed irregularity`: each case must exit with code 2 and name the problem.
if(TARGET trackbed)
  set(_out ${CMAKE_CURRENT_BINARY_DIR}/refused_irregularity.csv)
  set(_cases
    "unknown_class|--class,7,--length,100,--dx,0.1,--seed,1|--class"
    "lambda_order|--class,6,--lambda-min,50,--lambda-max,20,--length,100,--dx,0.1,--seed,1|--lambda-max"
    "negative_sato|--class,6,--sato,-1e-8,--length,100,--dx,0.05,--seed,1|--sato"
    "dx_above_nyquist|--class,6,--length,100,--dx,0.6,--seed,1|Nyquist")
  foreach(_case ${_cases})
    string(REPLACE "|" ";" _parts "${_case}")
    list(GET _parts 0 _name)
    list(GET _parts 1 _args)
    list(GET _parts 2 _text)
    add_test(NAME test_contact_cli_${_name}
      COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:trackbed>
        "-DARGS=irregularity,${_args},--out,${_out}"
        -DEXPECT_RC=2 -DEXPECT_TEXT=${_text} -DMUST_NOT_EXIST=${_out}
        -P ${CMAKE_CURRENT_SOURCE_DIR}/check_exit_code.cmake)
    set_tests_properties(test_contact_cli_${_name} PROPERTIES LABELS unit TIMEOUT 60)
  endforeach()
endif()
trackbed_add_gtest(test_contact_geometry LABEL unit SOURCES test_contact_geometry.cpp
  LIBRARIES trackbed_contact)
trackbed_add_gtest(test_contact_model_spec LABEL unit SOURCES test_contact_model_spec.cpp
  LIBRARIES trackbed_contact)
