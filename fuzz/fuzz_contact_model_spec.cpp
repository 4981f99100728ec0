// libFuzzer target: the [contact] table of a track description (TOML) parsed from arbitrary
// text. The reader must either return a spec whose values lie in their documented ranges, or
// throw InputError; any other exception, crash, hang or sanitizer report is a bug.
#include "common/input_error.h"
#include "contact/contact_model_spec.h"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        trackbed::TomlTable root = trackbed::TomlTable::parseString(text, "fuzz.toml");
        auto table = root.optionalTable("contact");
        if (!table) return 0;
        const trackbed::contact::ContactModelSpec s = trackbed::contact::readContactModelSpec(*table);
        // What the couplings rely on once the reader accepted a table (contact_model_spec.h).
        const bool profiles = s.geometry == trackbed::contact::TreadGeometry::Profiles;
        if (!(s.youngModulus > 0) || !(s.shearModulus > 0) || !(s.poissonRatio >= 0 && s.poissonRatio < 0.5) ||
            !(s.creepMinSpeed >= 0) || !std::isfinite(s.creepMinSpeed) || !(s.conicity >= 0 && s.conicity <= 0.5) ||
            !(s.railCrownRadius > 0) || !(s.derailmentLateral > 0) || !(s.maxLossOfContact > 0) ||
            !(s.saturation.friction > 0) || profiles != (s.wheelProfile && s.railProfile))
            std::abort();
    } catch (const trackbed::InputError&) {
        // the expected answer to bad input
    }
    return 0;
}
