// libFuzzer target: an irregularity spec (TOML table, readIrregularitySpec). An accepted spec
// must pass validateIrregularitySpec; small accepted specs are also sampled (the sample
// must be finite). Anything but InputError escaping is a bug.
#include "common/input_error.h"
#include "common/toml_input.h"
#include "contact/irregularity.h"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        trackbed::TomlTable t = trackbed::TomlTable::parseString(text, "fuzz.toml");
        const auto spec = trackbed::contact::readIrregularitySpec(t);
        trackbed::contact::validateIrregularitySpec(spec, "fuzz");
        // Sampling cost grows with length/dx; keep each input fast (<= 2^14 points).
        if (spec.length / spec.dx <= 16384.0) {
            const trackbed::contact::IrregularitySample sample(spec);
            for (double x : {0.0, 0.37 * spec.length, spec.length, -spec.length})
                for (int rail : {0, 1})
                    if (!std::isfinite(sample.vertical(rail, x)) ||
                        !std::isfinite(sample.lateral(rail, x)))
                        std::abort();
        }
    } catch (const trackbed::InputError&) {
    }
    return 0;
}
