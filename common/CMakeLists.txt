# trackbed_common: input errors, the UTF-8 check, FNV-1a, the checked TOML reader, the
# writable-folder check and the top-level handler of every program, shared by every library.
add_library(trackbed_common STATIC
  entry_point.cpp
  fnv1a.cpp
  input_error.cpp
  text_encoding.cpp
  toml_input.cpp
  writable_folder.cpp
  zero_phase_low_pass.cpp)
target_include_directories(trackbed_common PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/trackbed>)
target_include_directories(trackbed_common SYSTEM PUBLIC ${TOML11_INCLUDE_DIR})
target_link_libraries(trackbed_common PUBLIC Eigen3::Eigen)
target_compile_options(trackbed_common PRIVATE -Wall -Wextra)
