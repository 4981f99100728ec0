trackbed_add_gtest(test_coupling_wheel_load_solver LABEL unit SOURCES test_wheel_load_solver.cpp
  LIBRARIES trackbed_track_subgrade_core)
trackbed_add_gtest(test_coupling_reduced_model_source LABEL unit SOURCES test_reduced_model_source.cpp
  LIBRARIES trackbed_track_subgrade_core)
trackbed_add_gtest(test_coupling_section_handover LABEL unit SOURCES test_section_handover.cpp
  LIBRARIES trackbed_track_subgrade_core)
trackbed_add_gtest(test_coupling_wheelset_creep LABEL unit SOURCES test_wheelset_creep.cpp
  LIBRARIES trackbed_track_subgrade_core)
trackbed_add_gtest(test_coupling_nonnegative_least_squares LABEL unit SOURCES test_nonnegative_least_squares.cpp
  LIBRARIES trackbed_track_subgrade_core)
# Builds the small test track's reduced model once (about 15 s of one core).
trackbed_add_gtest(test_coupling_equivalent_track LABEL unit SOURCES test_equivalent_track.cpp
  LIBRARIES trackbed_track_subgrade_core)
# winkler_beam: closed forms, Simbody dynamics, the fitted track, registration.
trackbed_add_gtest(test_coupling_winkler_beam LABEL unit SOURCES test_winkler_beam_closed_forms.cpp
  test_winkler_beam_dynamics.cpp test_winkler_beam_fit.cpp LIBRARIES trackbed_winkler_beam_core)
trackbed_add_gtest(test_coupling_winkler_beam_listed LABEL unit SOURCES test_winkler_beam_listed.cpp
  LIBRARIES trackbed_framework)
target_compile_definitions(test_coupling_winkler_beam_listed PRIVATE TRACKBED_CLI="$<TARGET_FILE:trackbed>")
add_dependencies(test_coupling_winkler_beam_listed trackbed winkler_beam track_subgrade)
