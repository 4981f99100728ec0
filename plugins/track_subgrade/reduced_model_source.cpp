#include "plugins/track_subgrade/reduced_model_source.h"

#include "track/assembly.h"
#include "track/model_reduction.h"
#include "track/track_description.h"

#include <map>
#include <mutex>

namespace trackbed::track_subgrade {

namespace {
// Models already loaded in this process, by hash: parallel cases on one track share one.
std::mutex gMutex;
std::map<std::string, std::shared_ptr<const track::ReducedModel>> gLoaded;
} // namespace

std::shared_ptr<const track::ReducedModel> loadOrBuildReducedModel(
    const std::string& trackFile, const std::vector<ProbeSpec>& probes, const std::string& cacheDir) {
    const track::TrackDescription desc = track::readTrackDescription(trackFile);
    std::vector<track::ProbePoint> points;
    for (const auto& p : probes) {
        track::ProbePoint q;
        q.depth = p.depth;
        q.lateral = p.lateral;
        q.x = p.x < 0 ? 0.5 * desc.modelLength : p.x;
        q.label = p.label;
        points.push_back(q);
    }
    (void)cacheDir;
    std::lock_guard<std::mutex> lock(gMutex);
    const track::FullModel full = track::buildFullModel(desc, points);
    const track::ReductionSettings settings;
    const std::string hash = track::reductionHash(full, settings);
    auto it = gLoaded.find(hash);
    if (it != gLoaded.end()) return it->second;
    auto model = std::make_shared<const track::ReducedModel>(track::reduceModel(full, settings));
    gLoaded[hash] = model;
    return model;
}

} // namespace trackbed::track_subgrade
