# bench_vehicles: right-hand-side evaluations per second and simulated seconds per wall second
# of 1 and 8 cars on the wheel stand-in, fourth-order RungeKuttaMerson at a fixed
# 1e-4 s step and error-controlled (accuracy 1e-6). Run: bench/vehicles/bench_vehicles [VEHICLE.urdf]
add_executable(bench_vehicles bench_vehicles.cpp)
target_link_libraries(bench_vehicles PRIVATE trackbed_vehicles trackbed_warnings)
target_compile_definitions(bench_vehicles PRIVATE TRACKBED_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# Simbody code compiled as Debian's Simbody was (see vehicles/CMakeLists.txt).
target_compile_options(bench_vehicles PRIVATE -UNDEBUG)
