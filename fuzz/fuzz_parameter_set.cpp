// libFuzzer target: scenario parameter values (ParameterSet::set, as --set key=value and
// parameter files give them). Input: "name=value". The specs mirror the heavy-haul study's
// kinds (bounded number, list, integer, string with choices, boolean) plus an unbounded
// integer. A value that set() accepts must read back finite and inside its range.
#include "common/input_error.h"
#include "framework/api/parameters.h"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

namespace {
using T = trackbed::ParameterSpec::Type;
trackbed::ParameterSet makeSet() {
    return trackbed::ParameterSet({
        {"preset", T::String, "full", 0, 0, {"full", "quick"}, "", ""},
        {"speeds", T::NumberList, "5,50", 1, 120, {}, "", ""},
        {"cars", T::Integer, "8", 1, 20, {}, "", ""},
        {"count", T::Integer, "1", -1e308, 1e308, {}, "", ""},
        {"track", T::String, "heavy-haul", 0, 0, {}, "", ""},
        {"irregularity", T::Boolean, "true", 0, 0, {}, "", ""},
        {"sato_A", T::Number, "4.15e-8", 0, 1e-5, {}, "", ""},
        {"time_step", T::Number, "1e-4", 1e-6, 1e-2, {}, "", ""},
    });
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string input(reinterpret_cast<const char*>(data), size);
    const auto eq = input.find('=');
    if (eq == std::string::npos) return 0;
    const std::string name = input.substr(0, eq), text = input.substr(eq + 1);
    trackbed::ParameterSet params = makeSet();
    try {
        params.set(name, text, "fuzz");
    } catch (const trackbed::InputError&) {
        return 0;
    }
    for (const auto& s : params.specs()) {
        if (s.name != name) continue;
        switch (s.type) {
        case T::Number: {
            const double x = params.number(name);
            if (!std::isfinite(x) || x < s.min || x > s.max) std::abort();
            break;
        }
        case T::Integer: {
            // The value read back must be the integer that was accepted.
            const double x = std::strtod(text.c_str(), nullptr);
            const long n = params.integer(name);
            if (static_cast<double>(n) != x || x < s.min || x > s.max) std::abort();
            break;
        }
        case T::NumberList:
            for (double x : params.numbers(name))
                if (!std::isfinite(x) || x < s.min || x > s.max) std::abort();
            if (params.numbers(name).empty()) std::abort();
            break;
        case T::String: (void)params.string(name); break;
        case T::Boolean: (void)params.boolean(name); break;
        }
    }
    return 0;
}
