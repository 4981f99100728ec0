// The reduced-model cache: a round trip is exact; a missing, truncated, corrupted file, a
// file of another format version or of another hash is refused (the caller rebuilds); the key
// changes with every part of the model's definition, the model-code version included, so an
// entry written by other model code is not reused.
#include "track/reduced_model_cache.h"

#include "track/model_definition.h"
#include "track/model_reduction.h"
#include "small_track_model.h"
#include "../track/track_text.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <unistd.h>

namespace trackbed::track {
namespace {

std::string readAll(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}
void writeAll(const std::string& path, const std::string& bytes) {
    std::ofstream(path, std::ios::binary | std::ios::trunc).write(bytes.data(), bytes.size());
}

class ReducedModelCache : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        testing::SmallTrackSettings s;
        s.length = 3.6;
        s.latticeWidth = 5;
        s.latticeDepth = 2;
        settings_.krylovBlocks = 2;
        const FullModel full = testing::makeSmallTrackModel(s);
        definition_ = full.definition;
        model_ = new ReducedModel(reduceModel(full, settings_));
    }
    static void TearDownTestSuite() { delete model_; }
    void SetUp() override {
        path_ = std::string(TRACKBED_BINARY_DIR) + "/reduced-cache-test-" +
                std::to_string(::getpid()) + ".bin";
        saveReducedModel(*model_, path_);
    }
    void TearDown() override { std::remove(path_.c_str()); }
    static ReducedModel* model_;
    static ReductionSettings settings_;
    static std::string definition_; ///< FullModel::definition of the model
    std::string path_;
};
ReducedModel* ReducedModelCache::model_ = nullptr;
ReductionSettings ReducedModelCache::settings_;
std::string ReducedModelCache::definition_;

TEST_F(ReducedModelCache, RoundTripIsBitExact) {
    CacheMiss why = CacheMiss::malformed;
    const auto loaded = loadReducedModel(path_, model_->hash, &why);
    ASSERT_TRUE(loaded.has_value()) << describe(why);
    EXPECT_EQ(why, CacheMiss::none);
    // Raw doubles are written and read back: equality is exact, no tolerance needed.
    EXPECT_EQ(loaded->omegaSquared, model_->omegaSquared);
    EXPECT_EQ(loaded->dynamicCount, model_->dynamicCount);
    EXPECT_EQ(loaded->damping, model_->damping);
    EXPECT_EQ(loaded->dampingIsDiagonal, model_->dampingIsDiagonal);
    for (int r = 0; r < 2; ++r) {
        EXPECT_EQ(loaded->rails[r].x, model_->rails[r].x);
        EXPECT_EQ(loaded->rails[r].uzRows, model_->rails[r].uzRows);
        EXPECT_EQ(loaded->rails[r].thetaYRows, model_->rails[r].thetaYRows);
        EXPECT_EQ(loaded->rails[r].y, model_->rails[r].y);
    }
    EXPECT_EQ(loaded->probeStressZZRows, model_->probeStressZZRows);
    EXPECT_EQ(loaded->probeDisplacementZRows, model_->probeDisplacementZRows);
    EXPECT_EQ(loaded->quasiStaticRailFlexibility, model_->quasiStaticRailFlexibility);
    EXPECT_EQ(loaded->quasiStaticProbeStressZZ, model_->quasiStaticProbeStressZZ);
    EXPECT_EQ(loaded->probeStressRows, model_->probeStressRows);
    EXPECT_EQ(loaded->probeStrainRows, model_->probeStrainRows);
    EXPECT_EQ(loaded->quasiStaticProbeStress, model_->quasiStaticProbeStress);
    EXPECT_EQ(loaded->quasiStaticProbeStrain, model_->quasiStaticProbeStrain);
    EXPECT_EQ(loaded->probeStressRows.rows(), 6 * static_cast<Eigen::Index>(model_->probes.size()));
    ASSERT_EQ(loaded->probes.size(), model_->probes.size());
    EXPECT_EQ(loaded->probes.back().label, model_->probes.back().label);
    EXPECT_EQ(loaded->method, model_->method);
}

TEST_F(ReducedModelCache, MissingFileIsAMiss) {
    CacheMiss why;
    EXPECT_FALSE(loadReducedModel(path_ + ".absent", model_->hash, &why));
    EXPECT_EQ(why, CacheMiss::missing);
}

TEST_F(ReducedModelCache, AnotherHashIsRefused) {
    CacheMiss why;
    std::string other = model_->hash;
    other[0] = other[0] == '0' ? '1' : '0';
    EXPECT_FALSE(loadReducedModel(path_, other, &why));
    EXPECT_EQ(why, CacheMiss::otherHash);
}

TEST_F(ReducedModelCache, TruncatedFileIsRefused) {
    const std::string bytes = readAll(path_);
    for (size_t keep : {size_t{5}, size_t{30}, bytes.size() / 2, bytes.size() - 1}) {
        writeAll(path_, bytes.substr(0, keep));
        CacheMiss why;
        EXPECT_FALSE(loadReducedModel(path_, model_->hash, &why)) << keep;
        EXPECT_EQ(why, CacheMiss::truncated) << keep;
    }
}

TEST_F(ReducedModelCache, AnotherVersionIsRefused) {
    std::string bytes = readAll(path_);
    bytes[8] = static_cast<char>(bytes[8] + 1); // the u32 version follows the 8-byte magic
    writeAll(path_, bytes);
    CacheMiss why;
    EXPECT_FALSE(loadReducedModel(path_, model_->hash, &why));
    EXPECT_EQ(why, CacheMiss::otherVersion);
}

TEST_F(ReducedModelCache, CorruptedPayloadIsRefused) {
    std::string bytes = readAll(path_);
    bytes[bytes.size() / 2] ^= 0x5a;
    writeAll(path_, bytes);
    CacheMiss why;
    EXPECT_FALSE(loadReducedModel(path_, model_->hash, &why));
    EXPECT_EQ(why, CacheMiss::badChecksum);
    writeAll(path_, "not a cache file at all, but long enough to hold a header........");
    EXPECT_FALSE(loadReducedModel(path_, model_->hash, &why));
    EXPECT_EQ(why, CacheMiss::badMagic);
}

TEST_F(ReducedModelCache, KeyIsTheDefinitionOfThisBuildsModelCode) {
    const std::string& version = modelCodeVersion();
    ASSERT_EQ(version.size(), 16u);
    EXPECT_EQ(version.find_first_not_of("0123456789abcdef"), std::string::npos) << version;
    EXPECT_FALSE(modelCodeSources().empty());
    const ReducedModelDefinition d = reducedModelDefinition(definition_, settings_);
    EXPECT_EQ(model_->hash, d.key);
    EXPECT_NE(d.text.find("model_code = " + version + "\n"), std::string::npos) << d.text;
    EXPECT_NE(d.text.find(definition_), std::string::npos);
    EXPECT_NE(d.text.find(settings_.describe()), std::string::npos);
}

// A model cached by one version of the model code is neither found nor accepted by another:
// the key (hence the file name and the hash in the header) carries the version.
TEST_F(ReducedModelCache, EntryWrittenUnderAnotherModelCodeVersionIsNotReused) {
    const auto older = reducedModelDefinition(definition_, settings_, "0123456789abcdef");
    const auto newer = reducedModelDefinition(definition_, settings_, "0123456789abcdee");
    ASSERT_NE(older.key, newer.key);
    const std::string dir = path_ + ".dir";
    std::filesystem::create_directories(dir);
    ReducedModel cached = *model_;
    cached.hash = older.key;
    const std::string olderPath = reducedModelCachePath(dir, older.key);
    saveReducedModel(cached, olderPath);

    CacheMiss why = CacheMiss::malformed;
    EXPECT_TRUE(loadReducedModel(olderPath, older.key, &why)) << describe(why); // same code: reused
    const std::string newerPath = reducedModelCachePath(dir, newer.key);
    EXPECT_FALSE(loadReducedModel(newerPath, newer.key, &why));
    EXPECT_EQ(why, CacheMiss::missing);
    // Even renamed to the newer key's file name, the older entry is refused by its header.
    std::filesystem::rename(olderPath, newerPath);
    EXPECT_FALSE(loadReducedModel(newerPath, newer.key, &why));
    EXPECT_EQ(why, CacheMiss::otherHash);
    std::filesystem::remove_all(dir);
}

// Every part of the definition reaches the key: a track value, a probe, a setting, the code.
TEST(ReducedModelDefinition, KeyChangesWithEveryPart) {
    const TrackDescription track =
        readTrackDescription(std::string(TRACKBED_SOURCE_DIR) + "/tests/data/small-track.toml");
    ProbePoint probe;
    probe.depth = 0.7;
    probe.x = 0.5 * track.modelLength;
    const std::vector<ProbePoint> probes = {probe};
    const ReductionSettings settings;
    const std::string base = reducedModelDefinition(track, probes, settings).key;
    EXPECT_EQ(base, reducedModelDefinition(track, probes, settings).key); // deterministic
    EXPECT_EQ(base, reducedModelDefinition(fullModelDefinition(track, probes), settings).key);

    TrackDescription stiffer = track;
    stiffer.layers.front().material.youngsModulus *= 1.01;
    EXPECT_NE(base, reducedModelDefinition(stiffer, probes, settings).key);
    std::vector<ProbePoint> deeper = probes;
    deeper[0].depth += 0.1;
    EXPECT_NE(base, reducedModelDefinition(track, deeper, settings).key);
    ReductionSettings moreBlocks = settings;
    ++moreBlocks.krylovBlocks;
    EXPECT_NE(base, reducedModelDefinition(track, probes, moreBlocks).key);
    EXPECT_NE(base, reducedModelDefinition(track, probes, settings, "0000000000000000").key);
}

// The tables the couplings read from the same file ([contact], [fe_section]) do not define the
// FE model: whatever their values, or without them, the key (and so the cached model) stays.
TEST(ReducedModelDefinition, ContactAndSectionTablesKeepTheKey) {
    using testing::withValue;
    std::ifstream in(std::string(TRACKBED_SOURCE_DIR) + "/tests/data/small-track.toml");
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    ASSERT_NE(text.find("\n[contact]"), std::string::npos);
    ProbePoint probe;
    probe.depth = 0.7;
    probe.x = 6.0;
    const std::vector<ProbePoint> probes = {probe};
    auto key = [&](const std::string& t) {
        return reducedModelDefinition(parseTrackDescription(t, "t.toml"), probes, ReductionSettings{}).key;
    };
    const std::string base = key(text);
    const std::vector<std::string> variants = {
        withValue(text, "contact", "conicity", "0.2"),
        withValue(text, "contact", "contact_constant", "\"hertz_ellipse\""),
        withValue(text, "contact", "creep_min_speed_kmh", "40"),
        withValue(text, "contact", "derailment_lateral_displacement", "0.02"),
        withValue(text, "contact", "max_loss_of_contact_time", "0.01"),
        withValue(text, "fe_section", "handover_bays", "8"),
        text.substr(0, text.find("\n[contact]") + 1), // neither table
    };
    for (size_t i = 0; i < variants.size(); ++i) EXPECT_EQ(key(variants[i]), base) << "variant " << i;
    // The control: a value of the FE model changes it.
    EXPECT_NE(key(withValue(text, "rail", "area", "9.0e-3")), base);
}

} // namespace
} // namespace trackbed::track
