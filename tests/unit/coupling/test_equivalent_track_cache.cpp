// The equivalent track's on-disk cache (plugins/track_subgrade/equivalent_track_cache.h): a
// fit written and read back is the same fit to the last bit, a file written for another key
// or cut short is a miss, an unwritable folder writes nothing, and the section's fit with a
// cache folder is made once and then loaded.
#include "plugins/track_subgrade/equivalent_track.h"
#include "plugins/track_subgrade/equivalent_track_cache.h"
#include "plugins/track_subgrade/reduced_model_source.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

using namespace trackbed;
using namespace trackbed::track_subgrade;
namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) {
    const fs::path dir = fs::path(TRACKBED_BINARY_DIR) / "tests/unit/coupling/equivalent-cache" / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

EquivalentTrack sampleFit() {
    EquivalentTrack eq;
    eq.naturalFrequency = {1.0 / 3.0, 2.0 * M_PI * 37.5, 1234.5678901234567};
    eq.dampingRatio = {0.03, 0.06, 0.5};
    eq.compliance = {1e-9 / 7.0, 3.3e-10, 2.0e-11};
    eq.quasiStaticCompliance = 4.0e-10 / 3.0;
    eq.checkLowHz = 0.5;
    eq.checkHighHz = 300.0;
    eq.maxMagnitudeError = 0.0412345;
    eq.maxPhaseError = 0.1 / 7.0;
    eq.sectionStaticCompliance = 5.5e-10 / 3.0;
    return eq;
}

void expectSame(const EquivalentTrack& a, const EquivalentTrack& b) {
    // Written at 17 significant digits: a double reads back exactly (IEEE 754 round trip).
    EXPECT_EQ(a.naturalFrequency, b.naturalFrequency);
    EXPECT_EQ(a.dampingRatio, b.dampingRatio);
    EXPECT_EQ(a.compliance, b.compliance);
    EXPECT_EQ(a.quasiStaticCompliance, b.quasiStaticCompliance);
    EXPECT_EQ(a.checkLowHz, b.checkLowHz);
    EXPECT_EQ(a.checkHighHz, b.checkHighHz);
    EXPECT_EQ(a.maxMagnitudeError, b.maxMagnitudeError);
    EXPECT_EQ(a.maxPhaseError, b.maxPhaseError);
    EXPECT_EQ(a.sectionStaticCompliance, b.sectionStaticCompliance);
}

TEST(EquivalentTrackCache, RoundTripIsExact) {
    const fs::path dir = scratch("round-trip");
    const std::string key = "model abc 0 0.6 1884.9 2690.1";
    const std::string path = equivalentTrackCachePath(dir.string(), key);
    ASSERT_TRUE(saveEquivalentTrack(path, key, sampleFit()));
    const auto back = loadEquivalentTrack(path, key);
    ASSERT_TRUE(back.has_value());
    expectSame(*back, sampleFit());
    // Nothing but the file itself is left behind (the temporary was renamed).
    EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
}

TEST(EquivalentTrackCache, AnotherKeyOrAShortFileIsAMiss) {
    const fs::path dir = scratch("miss");
    const std::string key = "model abc 0 0.6 1884.9 2690.1";
    const std::string path = equivalentTrackCachePath(dir.string(), key);
    ASSERT_TRUE(saveEquivalentTrack(path, key, sampleFit()));
    EXPECT_FALSE(loadEquivalentTrack(path, key + "1").has_value());
    EXPECT_NE(equivalentTrackCachePath(dir.string(), key + "1"), path);
    // Cut the file before its last line: a miss, not a fit with missing values.
    std::ifstream in(path);
    std::stringstream whole;
    whole << in.rdbuf();
    in.close();
    const std::string text = whole.str();
    const std::string cut = text.substr(0, text.rfind("section_static_compliance"));
    std::ofstream(path, std::ios::trunc) << cut;
    EXPECT_FALSE(loadEquivalentTrack(path, key).has_value());
    EXPECT_FALSE(loadEquivalentTrack((dir / "absent.txt").string(), key).has_value());
}

TEST(EquivalentTrackCache, UnwritableFolderWritesNothing) {
    const fs::path dir = scratch("unwritable") / "no-such-folder";
    const std::string key = "k";
    EXPECT_FALSE(saveEquivalentTrack(equivalentTrackCachePath(dir.string(), key), key, sampleFit()));
    EXPECT_FALSE(fs::exists(dir));
}

TEST(EquivalentTrackCache, SectionFitIsMadeOnceThenLoaded) {
    const auto rm = loadOrBuildReducedModel(std::string(TRACKBED_SOURCE_DIR) + "/tests/data/small-track.toml",
                                            {}, std::string(TRACKBED_BINARY_DIR) + "/tests/unit/coupling/cache",
                                            nullptr);
    const fs::path dir = scratch("section");
    const EquivalentTrack fitted = equivalentTrackOfSection(*rm, 0.6, false, 0.0, 0.0, nullptr, dir.string());
    ASSERT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
    const fs::path file = fs::directory_iterator(dir)->path();
    // Overwrite one oscillator's compliance in the file: the second call must return the
    // file's value, which proves it loaded rather than fitted again.
    std::ifstream in(file);
    std::stringstream whole;
    whole << in.rdbuf();
    in.close();
    std::string text = whole.str();
    const size_t at = text.find("\ncompliance ");
    ASSERT_NE(at, std::string::npos);
    const size_t first = text.find(' ', text.find(' ', at + 1) + 1) + 1; // after "compliance N "
    const size_t end = text.find_first_of(" \n", first);
    text.replace(first, end - first, "1.25e-9");
    std::ofstream(file, std::ios::trunc) << text;
    const EquivalentTrack loaded = equivalentTrackOfSection(*rm, 0.6, false, 0.0, 0.0, nullptr, dir.string());
    ASSERT_EQ(loaded.size(), fitted.size());
    EXPECT_EQ(loaded.compliance[0], 1.25e-9);
    EXPECT_EQ(loaded.naturalFrequency, fitted.naturalFrequency);
    // Another input (the damping treatment) is another key: fitted, and a second file.
    (void)equivalentTrackOfSection(*rm, 0.6, true, 0.0, 0.0, nullptr, dir.string());
    EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 2);
}

} // namespace
