// Canonical definition of a reduced model and its cache key; see model_definition.h.
// modelCodeVersion() and modelCodeSources() are defined in the generated
// <build>/track/generated/model_code_version.cpp.
#include "track/model_definition.h"

#include "common/fnv1a.h"

#include <sstream>

namespace trackbed::track {

std::string fullModelDefinition(const TrackDescription& track,
                                const std::vector<ProbePoint>& probes) {
    std::ostringstream def;
    def.precision(17);
    def << definitionText(track) << "probes = " << probes.size() << "\n";
    for (const auto& p : probes)
        def << "probe = " << p.depth << " " << p.lateral << " " << p.x << "\n";
    return def.str();
}

ReducedModelDefinition reducedModelDefinition(const std::string& fullDefinition,
                                              const ReductionSettings& settings,
                                              const std::string& codeVersion) {
    ReducedModelDefinition d;
    d.text = "trackbed reduced model definition v1\nmodel_code = " + codeVersion +
             "\n--full model--\n" + fullDefinition + "\n--reduction--\n" + settings.describe();
    d.key = Fnv1a64().add(d.text).hex();
    return d;
}

ReducedModelDefinition reducedModelDefinition(const TrackDescription& track,
                                              const std::vector<ProbePoint>& probes,
                                              const ReductionSettings& settings,
                                              const std::string& codeVersion) {
    return reducedModelDefinition(fullModelDefinition(track, probes), settings, codeVersion);
}

} // namespace trackbed::track
