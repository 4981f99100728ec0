// libFuzzer target: a track description (TOML) parsed from arbitrary text. The reader must
// either return a description whose cross-checked values hold, or throw InputError; any
// other exception, crash, hang or sanitizer report is a bug.
#include "common/input_error.h"
#include "track/track_description.h"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        const auto d = trackbed::track::parseTrackDescription(text, "fuzz.toml");
        // What the mesher relies on once the reader accepted a file (track_description.h).
        if (d.layers.size() != 4 || !(d.fastener.spacing > 0) || d.sleeperCount() < 4 ||
            !(d.mesh.sizeFar >= d.mesh.sizeUnderTrack) || !(d.mesh.heightUnderTrack > 0) ||
            !(d.mesh.heightMax >= d.mesh.heightUnderTrack && d.mesh.heightMax <= d.mesh.sizeFar) ||
            d.mesh.subdivision[0] < 1 || d.mesh.subdivision[1] < 1 || d.mesh.subdivision[2] < 1 ||
            !std::isfinite(d.damping.alpha) ||
            !std::isfinite(d.damping.beta) || !std::isfinite(d.baseLevel()))
            std::abort();
        (void)trackbed::track::definitionText(d);
    } catch (const trackbed::InputError&) {
        // the expected answer to bad input
    }
    return 0;
}
