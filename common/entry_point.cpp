#include "common/entry_point.h"

#include "common/input_error.h"

#include <cstdio>
#include <exception>

namespace trackbed {

int runEntryPoint(const char* program, const std::function<int()>& body) {
    try {
        return body();
    } catch (const InputError& e) {
        std::fprintf(stderr, "%s: %s\n", program, e.what());
        return 2;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "%s: error: %s\n", program, e.what());
        return 1;
    } catch (...) {
        std::fprintf(stderr, "%s: error: an exception that is not a std::exception\n", program);
        return 1;
    }
}

} // namespace trackbed
