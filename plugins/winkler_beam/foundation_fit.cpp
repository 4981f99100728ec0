#include "plugins/winkler_beam/foundation_fit.h"

#include "common/fnv1a.h"
#include "common/input_error.h"
#include "framework/api/output_files.h"
#include "track/assembly.h"
#include "track/model_definition.h"
#include "track/static_response.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

namespace trackbed::winkler_beam {

namespace {

/// First line of a cache file; the number changes whenever the way K is computed does.
const char* const kCacheHeader = "trackbed winkler_beam rail-seat stiffness, format 1";

/// What defines K: the model code's version, the full-order model's definition (no probes)
/// and the load case (track/model_definition.h).
std::string stiffnessDefinition(const track::TrackDescription& track) {
    return "model_code = " + track::modelCodeVersion() + "\n" + track::fullModelDefinition(track, {}) +
           "load case = equal static loads on both rails at the rail seat nearest mid-length\n";
}

std::string readWhole(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return {};
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

/// K from a cache file holding exactly `definition`; 0 if there is none.
double readCachedStiffness(const std::string& path, const std::string& definition) {
    const std::string text = readWhole(path);
    std::istringstream in(text);
    std::string header, valueLine;
    if (!std::getline(in, header) || header != kCacheHeader) return 0.0;
    if (!std::getline(in, valueLine)) return 0.0;
    const std::string key = "stiffness_N_m = ";
    if (valueLine.compare(0, key.size(), key) != 0) return 0.0;
    const size_t bodyStart = header.size() + 1 + valueLine.size() + 1;
    if (bodyStart > text.size() || text.compare(bodyStart, std::string::npos, definition) != 0) return 0.0;
    char* end = nullptr;
    const double k = std::strtod(valueLine.c_str() + key.size(), &end);
    return end && *end == '\0' && std::isfinite(k) && k > 0 ? k : 0.0;
}

RailSeatStiffness computeOrRead(const track::TrackDescription& track, const std::string& cacheDir) {
    RailSeatStiffness out;
    out.x = railSeatNearMidLength(track);
    const std::string definition = stiffnessDefinition(track);
    std::string path;
    if (!cacheDir.empty()) {
        path = railSeatStiffnessCachePath(track, cacheDir);
        out.stiffness = readCachedStiffness(path, definition);
        if (out.stiffness > 0) {
            out.origin = "cache file " + path;
            return out;
        }
    }
    const auto start = std::chrono::steady_clock::now();
    out.stiffness = calcRailSeatStiffness(track);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    char how[64];
    std::snprintf(how, sizeof how, "computed in %.1f s (full-order static solve)", seconds);
    out.origin = how;
    if (!path.empty()) {
        std::filesystem::create_directories(cacheDir);
        char value[40];
        std::snprintf(value, sizeof value, "%.17g", out.stiffness);
        writeFileAtomically(path, std::string(kCacheHeader) + "\nstiffness_N_m = " + value + "\n" + definition);
    }
    return out;
}

} // namespace

double railSeatNearMidLength(const track::TrackDescription& track) {
    const double s = track.fastener.spacing;
    const int last = std::max(0, track.sleeperCount() - 1);
    const int i = std::clamp(static_cast<int>(std::lround(0.5 * track.modelLength / s - 0.5)), 0, last);
    return (i + 0.5) * s;
}

double calcRailSeatStiffness(const track::TrackDescription& track) {
    const track::FullModel model = track::buildFullModel(track, {});
    const double x = railSeatNearMidLength(track);
    // Linear model: the size of the load only scales the deflection.
    const double load = 1e5;
    const Eigen::VectorXd u =
        track::solveStatic(model, track::wheelLoadVector(model, {{0, x, load}, {1, x, load}}));
    const double w = -track::railVerticalDisplacement(model, 0, x, u); // downward
    if (!(w > 0)) {
        throw NumericalError("the rail of " + track.sourceFile + " does not deflect downward under a " +
                             "downward load at x = " + std::to_string(x) + " m");
    }
    return load / w;
}

std::string railSeatStiffnessCachePath(const track::TrackDescription& track, const std::string& cacheDir) {
    // The hash only names the file: the file holds the definition in full and is used only on
    // an exact match.
    const std::string name = "winkler-rail-seat-" + hex16(fnv1a64(stiffnessDefinition(track))) + ".txt";
    return (std::filesystem::path(cacheDir) / name).string();
}

RailSeatStiffness loadOrCalcRailSeatStiffness(const track::TrackDescription& track,
                                              const std::string& cacheDir, ModelStore* store) {
    if (store == nullptr) return computeOrRead(track, cacheDir);
    bool made = false;
    auto value = std::static_pointer_cast<const RailSeatStiffness>(store->getOrMake(
        "winkler_beam/rail_seat_stiffness\n" + stiffnessDefinition(track), [&]() -> std::shared_ptr<const void> {
            made = true;
            return std::make_shared<const RailSeatStiffness>(computeOrRead(track, cacheDir));
        }));
    RailSeatStiffness out = *value;
    if (!made) out.origin = "already computed";
    return out;
}

SmearedPad smearedPad(const track::TrackDescription& track) {
    return {track.fastener.stiffnessVertical / track.fastener.spacing,
            track.fastener.dampingVertical / track.fastener.spacing};
}

WinklerBeamProperties fitWinklerRail(const track::TrackDescription& track, double railSeatStiffness) {
    WinklerBeamProperties p;
    p.bendingStiffness = track.rail.material.youngsModulus * track.rail.secondMomentVertical;
    p.massPerLength = track.rail.material.density * track.rail.area;
    p.foundationStiffness = foundationStiffnessFor(railSeatStiffness, p.bendingStiffness);
    const SmearedPad pad = smearedPad(track);
    if (!(p.foundationStiffness < pad.stiffness)) {
        std::ostringstream expected;
        expected << "a fastener stiffer than the whole track: the rail-seat stiffness " << railSeatStiffness
                 << " N/m fits a foundation of " << p.foundationStiffness
                 << " N/m², not below the fasteners smeared over their spacing (the winkler_beam "
                    "coupling splits the foundation into pad and support)";
        throw InputError(InputLocation{track.sourceFile, 0, "fastener.stiffness_vertical"},
                         formatValue(track.fastener.stiffnessVertical), expected.str());
    }
    // Foundation = pad (k_p, c_p + β_R k_p) in series with the support (k_s, β_R k_s), 1/k =
    // 1/k_p + 1/k_s; compliances add in series, and to first order in ω the series damping is
    // c = k² Σ c_i/k_i² = c_p (k/k_p)² + β_R k; the rail's mass-proportional Rayleigh term α m
    // acts on its absolute velocity, like the foundation's dashpot (docs/winkler-beam.md).
    const double ratio = p.foundationStiffness / pad.stiffness;
    // The constant-ratio form: ζ of the beam-on-foundation's own resonance, c = 2 ζ √(k m).
    const double material = track.damping.constantRatio > 0.0
                                ? 2.0 * track.damping.constantRatio *
                                      std::sqrt(p.foundationStiffness * p.massPerLength)
                                : track.damping.alpha * p.massPerLength +
                                      track.damping.beta * p.foundationStiffness;
    p.foundationDamping = material + pad.damping * ratio * ratio;
    return p;
}

} // namespace trackbed::winkler_beam
