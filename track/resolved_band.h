// The resolved band at a probe: the frequency up to which both the mesh and the reduced
// model are verified there (docs/track.md "Resolved band", docs/reduction.md "Verified band").
// Every probe result carries it; results above it are reported as unresolved.
//
// Frame: track frame (x along the track, y left, z up); a probe's depth is measured down from
// the top of the bedding surface (z = 0). Frequencies in Hz.
#pragma once

#include "track/full_model.h"
#include "track/track_description.h"

#include <string>
#include <vector>

namespace trackbed::track {

struct ResolvedBandRule {
    /// Linear elements per shear wavelength for a resolved wave: Kuhlemeyer & Lysmer (1973,
    /// J. Soil Mech. Found. Div. ASCE 99(SM5), 421–427) recommend 8 to 10.
    double elementsPerWavelength = 8.0;
    /// Upper limit of the band in which the reduced model is verified against full order at
    /// every probe depth under broadband wheel forces (docs/reduction.md, "Dashpot
    /// directions"; test_reduction_broadband_default_track: within 10 % of full order in each
    /// of 1–5, 5–10, 10–20 Hz, measured within 6 %). 20 Hz: at 20–30 Hz the bedding surface's
    /// acceleration is 11 % and its σzz 14 % high on the centreline.
    double reductionVerifiedHz = 20.0;

    /// One sentence saying how the band is decided (summary.json resolved_band_basis).
    std::string describe() const;
};

/// Per probe: min(the mesh's resolved frequency on the vertical through it
/// (track/mesh_resolution.h), rule.reductionVerifiedHz).
std::vector<double> resolvedBands(const TrackDescription& track, const std::vector<ProbePoint>& probes,
                                  const ResolvedBandRule& rule = {});

} // namespace trackbed::track
