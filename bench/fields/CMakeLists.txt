# bench_field_snapshot: the cost of one field snapshot (docs/fields.md) on a cached reduced
# model with field rows: reconstruction and writing the .vtu, apart.
add_executable(bench_field_snapshot field_snapshot_bench.cpp)
target_link_libraries(bench_field_snapshot PRIVATE trackbed_framework trackbed_track
  nlohmann_json::nlohmann_json trackbed_warnings)
set_target_properties(bench_field_snapshot PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
