# trackbed-bench: the coupled-run benchmarks, which `trackbed bench …` runs. It is built into
# the same folder as `trackbed` and installed beside it, because that is where `trackbed`
# looks for it (framework/cli/bench_command.cpp).
file(GLOB COUPLED_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(trackbed-bench ${COUPLED_BENCH_SOURCES})
target_include_directories(trackbed-bench SYSTEM PRIVATE ${CLI11_INCLUDE_DIR})
target_link_libraries(trackbed-bench PRIVATE trackbed_framework trackbed_warnings)
set_target_properties(trackbed-bench PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin" # trackbed's (framework/CMakeLists.txt)
  INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
install(TARGETS trackbed-bench RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
# montecarlo runs `mpirun -n R trackbed run …`: the launcher CMake found (framework/CMakeLists.txt).
if(TRACKBED_HAVE_MPI)
  target_compile_definitions(trackbed-bench PRIVATE TRACKBED_MPIEXEC="${MPIEXEC_EXECUTABLE}")
endif()
