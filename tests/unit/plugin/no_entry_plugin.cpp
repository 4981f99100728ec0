// Test library that is a valid shared object but has no trackbed entry point.
extern "C" __attribute__((visibility("default"))) int trackbed_test_not_an_entry(void) {
    return 7;
}
