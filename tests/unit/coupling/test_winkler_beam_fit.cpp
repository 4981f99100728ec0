// The winkler_beam coupling's track: the foundation fitted to the FE model's rail-seat
// stiffness (one static solve of a small test track), kept in the ModelStore and in a cache
// file that is used only for the same definition; the damping's series split against the
// complex stiffness of the elements it stands for.
#include "framework/run/process_model_store.h"
#include "plugins/winkler_beam/foundation_fit.h"
#include "plugins/winkler_beam/winkler_beam_coupling.h"

#include <gtest/gtest.h>

#include <complex>
#include <filesystem>
#include <fstream>
#include <sstream>

using namespace trackbed;
using namespace trackbed::winkler_beam;
namespace fs = std::filesystem;

namespace {
const std::string kTrack = std::string(TRACKBED_SOURCE_DIR) + "/tests/unit/reduction/reduction-test-track.toml";

std::string freshFolder(const std::string& name) {
    const fs::path dir = fs::path(TRACKBED_BINARY_DIR) / "tests/unit/coupling" / name;
    fs::remove_all(dir);
    return dir.string();
}
} // namespace

TEST(WinklerBeamFit, FoundationReproducesTheFeRailSeatStiffness) {
    const track::TrackDescription desc = track::readTrackDescription(kTrack);
    const std::string cache = freshFolder("winkler_fit_cache");
    ProcessModelStore store;
    const RailSeatStiffness first = loadOrCalcRailSeatStiffness(desc, cache, &store);
    EXPECT_NE(first.origin.find("computed"), std::string::npos) << first.origin;
    // 12 m test track, sleepers at (i + ½)·0.6 m: the seats nearest 6 m are 5.7 and 6.3 m.
    EXPECT_DOUBLE_EQ(first.x, 6.3);
    // A rail on 120 kN/mm fasteners every 0.6 m over ballast and soil: tens of kN/mm, softer
    // than the fasteners of two bays (2 × 120 kN/mm) that a rigid ground would leave.
    EXPECT_GT(first.stiffness, 2e7);
    EXPECT_LT(first.stiffness, 2.4e8);
    const WinklerBeamProperties rail = fitWinklerRail(desc, first.stiffness);
    EXPECT_NEAR(rail.pointStiffness(), first.stiffness, 1e-12 * first.stiffness);
    EXPECT_DOUBLE_EQ(rail.bendingStiffness, 2.11e11 * 4.489e-5);
    EXPECT_DOUBLE_EQ(rail.massPerLength, 7791 * 96.26e-4);

    // The same process asks again: from the store, no solve.
    EXPECT_EQ(loadOrCalcRailSeatStiffness(desc, cache, &store).origin, "already computed");
    // Another process: from the file, the same value to the last digit written (17).
    ProcessModelStore other;
    const RailSeatStiffness again = loadOrCalcRailSeatStiffness(desc, cache, &other);
    EXPECT_NE(again.origin.find("cache file"), std::string::npos) << again.origin;
    EXPECT_EQ(again.stiffness, first.stiffness);

    // A file whose definition differs (one value of the track edited) is not used.
    const std::string path = railSeatStiffnessCachePath(desc, cache);
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    std::string edited = text.str();
    const size_t at = edited.find("stiffness_N_m = ");
    ASSERT_NE(at, std::string::npos);
    edited.replace(at, edited.find('\n', at) - at, "stiffness_N_m = 1e9");
    const size_t spacing = edited.find("fastener");
    ASSERT_NE(spacing, std::string::npos);
    edited.insert(spacing, "x");
    std::ofstream(path) << edited;
    const RailSeatStiffness recomputed = loadOrCalcRailSeatStiffness(desc, cache, nullptr);
    EXPECT_NE(recomputed.origin.find("computed"), std::string::npos) << recomputed.origin;
    EXPECT_EQ(recomputed.stiffness, first.stiffness);
}

TEST(WinklerBeamFit, DampingIsTheSeriesElementsAtLowFrequency) {
    // The foundation stands for the pad (k_p, c_p + β k_p) in series with the support
    // (k_s = 1/(1/k − 1/k_p), β k_s); with the rail's α m beside it. Its dashpot must be the
    // imaginary part over ω of their series complex stiffness as ω → 0: at ω = 1e-3 rad/s
    // the next term is (ω c/k)² ≈ 1e-13 relative.
    const track::TrackDescription desc = track::readTrackDescription(kTrack);
    const double K = 9.9e7;
    const WinklerBeamProperties rail = fitWinklerRail(desc, K);
    const SmearedPad pad = smearedPad(desc);
    const double k = rail.foundationStiffness, ks = 1.0 / (1.0 / k - 1.0 / pad.stiffness);
    const double b = desc.damping.beta, omega = 1e-3;
    using C = std::complex<double>;
    const C series = 1.0 / (1.0 / C(pad.stiffness, omega * (pad.damping + b * pad.stiffness)) +
                            1.0 / C(ks, omega * b * ks));
    EXPECT_NEAR(series.real(), k, 1e-9 * k);
    const double expected = series.imag() / omega + desc.damping.alpha * rail.massPerLength;
    EXPECT_NEAR(rail.foundationDamping, expected, 1e-9 * expected);
}

TEST(WinklerBeamFit, FastenerSofterThanTheTrackIsRefused) {
    // A rail-seat stiffness above the smeared fasteners' leaves no support to split off.
    track::TrackDescription desc = track::readTrackDescription(kTrack);
    desc.fastener.stiffnessVertical = 10e6;
    try {
        fitWinklerRail(desc, 9.9e7);
        FAIL() << "accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("fastener.stiffness_vertical"), std::string::npos) << e.what();
    }
}
