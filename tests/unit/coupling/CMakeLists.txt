trackbed_add_gtest(test_coupling_wheel_load_solver LABEL unit SOURCES test_wheel_load_solver.cpp
  LIBRARIES trackbed_track_subgrade_core)
trackbed_add_gtest(test_coupling_reduced_model_source LABEL unit SOURCES test_reduced_model_source.cpp
  LIBRARIES trackbed_track_subgrade_core)
trackbed_add_gtest(test_coupling_nonnegative_least_squares LABEL unit SOURCES test_nonnegative_least_squares.cpp
  LIBRARIES trackbed_track_subgrade_core)
# Builds the small test track's reduced model once (about 15 s of one core).
trackbed_add_gtest(test_coupling_equivalent_track LABEL unit SOURCES test_equivalent_track.cpp
  LIBRARIES trackbed_track_subgrade_core)
