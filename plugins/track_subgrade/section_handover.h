// The hand-over at each end of the FE section, read from the [fe_section] table of the track
// description (tracks/*.toml): over how many fastener bays a wheel's load passes between the
// equivalent track and the FE track (coupled_track.h). It does not change the FE model, so
// it is not part of the reduced model's definition (track/model_definition.h).
#pragma once

#include "plugins/track_subgrade/coupled_track.h"
#include "track/track_description.h"

#include <string>

namespace trackbed::track_subgrade {

struct SectionHandover {
    int bays = kBlendBays; ///< whole fastener bays at each end of the section
};

/// Key (optional): handover_bays, an integer from 1 to half the section's bays (the two
/// zones must not overlap). `track` is the description read from the same file.
SectionHandover readSectionHandover(const std::string& trackFile, const track::TrackDescription& track);

} // namespace trackbed::track_subgrade
