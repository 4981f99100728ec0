# trackbed_common: input errors, the UTF-8 check, FNV-1a, the checked TOML reader, the
# writable-folder check and the top-level handler of every program, shared by every library.
trackbed_add_library(trackbed_common
  entry_point.cpp
  fnv1a.cpp
  input_error.cpp
  text_encoding.cpp
  toml_input.cpp
  writable_folder.cpp
  zero_phase_low_pass.cpp)
target_include_directories(trackbed_common SYSTEM PUBLIC ${TOML11_INCLUDE_DIR})
target_link_libraries(trackbed_common PUBLIC Eigen3::Eigen)
