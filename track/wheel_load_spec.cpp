#include "track/wheel_load_spec.h"

#include "common/input_error.h"

#include <cmath>
#include <cstdlib>

namespace trackbed::track {

namespace {
bool parseNumber(const std::string& s, double& out) {
    if (s.empty()) return false;
    char* end = nullptr;
    out = std::strtod(s.c_str(), &end);
    return end == s.c_str() + s.size() && std::isfinite(out);
}
} // namespace

std::vector<WheelLoad> parseWheelLoads(const std::vector<std::string>& specs,
                                       const std::string& option) {
    std::vector<WheelLoad> loads;
    for (const std::string& spec : specs) {
        const size_t colon = spec.find(':');
        double x = 0, kn = 0;
        if (colon == std::string::npos || !parseNumber(spec.substr(0, colon), x) ||
            !parseNumber(spec.substr(colon + 1), kn) || kn < 0) {
            throw InputError(InputLocation{"command line", 0, option}, "\"" + spec + "\"",
                             "X_M:KN, a position along the track in m and a wheel load >= 0 "
                             "in kN (for example 20.1:147.15)");
        }
        loads.push_back({0, x, kn * 1e3});
        loads.push_back({1, x, kn * 1e3});
    }
    return loads;
}

std::vector<double> parseDepthList(const std::string& text, const std::string& option) {
    std::vector<double> depths;
    size_t start = 0;
    while (start <= text.size()) {
        const size_t comma = text.find(',', start);
        const std::string item =
            text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
        double d = 0;
        if (!parseNumber(item, d) || d < 0) {
            throw InputError(InputLocation{"command line", 0, option}, "\"" + text + "\"",
                             "a comma-separated list of depths >= 0 in m (for example "
                             "0,0.7,3,9)");
        }
        depths.push_back(d);
        if (comma == std::string::npos) break;
        start = comma + 1;
    }
    return depths;
}

} // namespace trackbed::track
