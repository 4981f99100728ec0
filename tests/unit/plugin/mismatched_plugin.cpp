// Test plugin with a hand-written entry point whose API version or build tag is wrong
// (chosen at compile time: TEST_WRONG_API_VERSION or TEST_WRONG_BUILD_TAG). Its register
// function aborts the process, so a host that called it before checking fails the test.
#include "framework/plugin/plugin_api.h"

#include <cstdlib>

namespace {

int abortingRegister(trackbed::Registry*, char*, size_t) { std::abort(); }

} // namespace

extern "C" TRACKBED_PLUGIN_EXPORT const trackbed_plugin_info* trackbed_plugin_entry(void) {
    static const trackbed_plugin_info info = {
#if defined(TEST_WRONG_API_VERSION)
        TRACKBED_PLUGIN_API_VERSION + 41, sizeof(trackbed_plugin_info), TRACKBED_PLUGIN_BUILD_TAG,
        "test-wrong-api",
#elif defined(TEST_WRONG_BUILD_TAG)
        TRACKBED_PLUGIN_API_VERSION, sizeof(trackbed_plugin_info),
        "othercc-1.0;libstdc++-cxx11abi0;simbody-2.0;eigen-3.2.0;asserts", "test-wrong-tag",
#else
#error "define TEST_WRONG_API_VERSION or TEST_WRONG_BUILD_TAG"
#endif
        &abortingRegister};
    return &info;
}
