# Scenario plugin `heavy-haul-study` (see heavy_haul_study.cpp and README.md). It links the
# framework and the contact library (the Sato coefficient continuous with the FRA spectrum);
# no track or vehicle library, no Simbody.
trackbed_add_plugin(heavy_haul_study SOURCES heavy_haul_study.cpp study_report.cpp
  LIBRARIES trackbed_contact)
target_compile_definitions(heavy_haul_study PRIVATE STUDY_REFERENCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/reference")
