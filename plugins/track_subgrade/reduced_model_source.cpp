#include "plugins/track_subgrade/reduced_model_source.h"

#include "track/assembly.h"
#include "track/field_set.h"
#include "track/model_definition.h"
#include "track/reduced_model_cache.h"

#include <chrono>
#include <filesystem>
#include <sstream>

namespace trackbed::track_subgrade {

std::vector<track::ProbePoint> placeProbes(const track::TrackDescription& desc,
                                           const std::vector<ProbeSpec>& probes) {
    std::vector<track::ProbePoint> points;
    for (const auto& p : probes) {
        track::ProbePoint q;
        q.depth = p.depth;
        q.lateral = p.lateral;
        q.x = p.x < 0 ? 0.5 * desc.modelLength : p.x;
        q.label = p.label;
        points.push_back(q);
    }
    return points;
}

track::ReductionSettings couplingReductionSettings(bool fields) {
    track::ReductionSettings settings;
    settings.fields.enabled = fields;
    return settings;
}

namespace {

std::shared_ptr<const track::ReducedModel> loadOrBuild(const track::TrackDescription& desc,
                                                       const std::vector<track::ProbePoint>& points,
                                                       const track::ReductionSettings& settings,
                                                       const std::string& hash,
                                                       const std::string& cacheDir,
                                                       ReducedModelOrigin* origin,
                                                       const track::ReductionProgress& progress) {
    std::string path;
    track::CacheMiss miss = track::CacheMiss::missing;
    if (!cacheDir.empty()) {
        path = track::reducedModelCachePath(cacheDir, hash);
        if (auto cached = track::loadReducedModel(path, hash, &miss)) {
            if (origin) *origin = {path, "cache hit"};
            return std::make_shared<const track::ReducedModel>(std::move(*cached));
        }
    }
    const auto start = std::chrono::steady_clock::now();
    if (progress) progress("assembling the FE model", 0.0);
    const track::FullModel full = track::buildFullModelWithFields(desc, points, settings.fields);
    auto model = std::make_shared<const track::ReducedModel>(track::reduceModel(full, settings, nullptr, progress));
    if (!cacheDir.empty()) {
        std::filesystem::create_directories(cacheDir);
        track::saveReducedModel(*model, path);
    }
    if (origin) {
        const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        std::ostringstream how;
        how << "built in " << s << " s (cache: " << track::describe(miss) << ")";
        *origin = {path, how.str()};
    }
    return model;
}

} // namespace

std::shared_ptr<const track::ReducedModel> loadOrBuildReducedModel(
    const std::string& trackFile, const std::vector<ProbeSpec>& probes, const std::string& cacheDir,
    ModelStore* store, ReducedModelOrigin* origin, const track::ReductionProgress& progress,
    bool fields) {
    const track::TrackDescription desc = track::readTrackDescription(trackFile);
    const std::vector<track::ProbePoint> points = placeProbes(desc, probes);
    const track::ReductionSettings settings = couplingReductionSettings(fields);
    const std::string hash = track::reducedModelDefinition(desc, points, settings).key;

    if (store == nullptr) return loadOrBuild(desc, points, settings, hash, cacheDir, origin, progress);
    // Parallel cases on one track share one model; the first to ask loads or builds it.
    bool made = false;
    auto model = std::static_pointer_cast<const track::ReducedModel>(
        store->getOrMake("track_subgrade/reduced/" + hash, [&]() -> std::shared_ptr<const void> {
            made = true;
            return loadOrBuild(desc, points, settings, hash, cacheDir, origin, progress);
        }));
    if (!made && origin) *origin = {"", "already loaded"};
    return model;
}

} // namespace trackbed::track_subgrade
