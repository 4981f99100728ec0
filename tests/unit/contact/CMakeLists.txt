trackbed_add_gtest(test_contact_hertz LABEL unit SOURCES test_hertz_contact.cpp test_hertz_ellipse.cpp
  LIBRARIES trackbed_contact)
trackbed_add_gtest(test_contact_kalker_creep LABEL unit SOURCES test_kalker_creep.cpp
  LIBRARIES trackbed_contact)
trackbed_add_gtest(test_contact_irregularity LABEL unit SOURCES test_irregularity.cpp
  LIBRARIES trackbed_contact)
trackbed_add_gtest(test_contact_discrete_defects LABEL unit SOURCES test_discrete_defects.cpp
  LIBRARIES trackbed_contact)
