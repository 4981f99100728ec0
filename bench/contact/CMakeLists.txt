# bench_contact: contact evaluations per second (64 wheels, normal + creep) and the time to
# generate a 10 km two-rail irregularity sample at 0.1 m. Run: bench/contact/bench_contact
add_executable(bench_contact bench_contact.cpp)
target_link_libraries(bench_contact PRIVATE trackbed_contact trackbed_warnings)
