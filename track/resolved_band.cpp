// The resolved band at a probe; see resolved_band.h.
#include "track/resolved_band.h"

#include "common/input_error.h"
#include "track/embankment_mesher.h"
#include "track/mesh_resolution.h"

#include <algorithm>

namespace trackbed::track {

std::string ResolvedBandRule::describe() const {
    return "mesh: " + formatValue(elementsPerWavelength) +
           " linear elements per shear wavelength in every element above the probe "
           "(Kuhlemeyer & Lysmer 1973); reduction: verified up to " +
           formatValue(reductionVerifiedHz) + " Hz (docs/reduction.md)";
}

std::vector<double> resolvedBands(const TrackDescription& track, const std::vector<ProbePoint>& probes,
                                  const ResolvedBandRule& rule) {
    const TrackMesh mesh = buildTrackMesh(track);
    const auto materials = layerMaterials(track);
    std::vector<double> out;
    out.reserve(probes.size());
    for (const auto& p : probes) {
        const double meshBand =
            meshResolvedFrequency(mesh, materials, p.x, p.lateral, -p.depth, rule.elementsPerWavelength);
        out.push_back(std::min(meshBand, rule.reductionVerifiedHz));
    }
    return out;
}

} // namespace trackbed::track
