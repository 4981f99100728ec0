# bench_track_model: DOF, mesh and assembly time and peak memory of a track description.
add_executable(bench_track_model track_model_bench.cpp)
target_link_libraries(bench_track_model PRIVATE trackbed_track nlohmann_json::nlohmann_json
  trackbed_warnings)
target_compile_definitions(bench_track_model PRIVATE TRACKBED_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(bench_track_model PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
