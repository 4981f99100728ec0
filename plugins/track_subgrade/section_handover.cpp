#include "plugins/track_subgrade/section_handover.h"

#include "common/toml_input.h"

namespace trackbed::track_subgrade {

SectionHandover readSectionHandover(const std::string& trackFile, const track::TrackDescription& track) {
    SectionHandover h;
    TomlTable root = TomlTable::parseFile(trackFile);
    std::optional<TomlTable> t = root.optionalTable("fe_section");
    if (!t) return h;
    if (t->has("handover_bays")) {
        const long bays = t->integer("handover_bays", 1, 1000000);
        // Both zones inside the section and apart, so that the middle carries the full FE track.
        const long maxBays = track.sleeperCount() / 2;
        if (bays > maxBays) {
            t->fail("handover_bays", std::to_string(bays),
                    "at most " + std::to_string(maxBays) + " bays: half the section's " +
                        std::to_string(track.sleeperCount()) +
                        " fastener bays (model.length / fastener.spacing), so that the "
                        "hand-over zones at its two ends do not overlap");
        }
        h.bays = static_cast<int>(bays);
    }
    t->finish();
    return h;
}

} // namespace trackbed::track_subgrade
