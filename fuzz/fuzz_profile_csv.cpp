// libFuzzer target: a wheel/rail profile CSV (ProfileCurve::readCsv reads a path, so each
// input is written to a file of this process first). An accepted profile must give finite
// values, slopes and curvatures at its points; otherwise InputError is the only answer.
#include "common/input_error.h"
#include "contact/profile_curve.h"

#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace {
std::string scratchPath() {
    const char* dir = std::getenv("TMPDIR");
    return std::string(dir ? dir : "/tmp") + "/trackbed-fuzz-profile-" + std::to_string(::getpid()) + ".csv";
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const std::string path = scratchPath();
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) return 0;
    std::fwrite(data, 1, size, f);
    std::fclose(f);
    // The first byte picks the column name, so both wheel and rail headers are reached.
    const std::string column = (size > 0 && (data[0] & 1)) ? "z_m" : "dr_m";
    try {
        const auto p = trackbed::contact::ProfileCurve::readCsv(path, column);
        for (double y : p.points()) {
            if (!std::isfinite(p.value(y)) || !std::isfinite(p.slope(y)) ||
                !std::isfinite(p.secondDerivative(y)))
                std::abort();
        }
    } catch (const trackbed::InputError&) {
    }
    return 0;
}
