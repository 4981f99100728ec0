// Cache safety through the coupled run (label validation). The reduced-model cache file of a
// run (OUT/cache/reduced-<hash>.bin) is truncated, relabelled as another format version, or
// replaced by the cache of another track; each time the next run detects it, rebuilds it
// (the file is then loadable again), and gives the same results as with a good cache.
#include "robustness_support.h"

#include "track/reduced_model_cache.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdint>
#include <cstring>

using namespace trackbed::robustness;
namespace fs = std::filesystem;

namespace {

// The only cache file in `cache`, and the hash in its name.
std::pair<std::string, std::string> cacheFile(const std::string& cache) {
    std::vector<std::string> found;
    if (fs::exists(cache))
        for (const auto& e : fs::directory_iterator(cache))
            if (e.path().extension() == ".bin") found.push_back(e.path().string());
    if (found.size() != 1) return {"", ""};
    const std::string name = fs::path(found[0]).stem().string(); // reduced-<hash>
    return {found[0], name.substr(std::strlen("reduced-"))};
}

nlohmann::json casesOf(const std::string& out) {
    const std::string text = readText(out + "/summary.json");
    if (text.empty()) return {};
    return nlohmann::json::parse(text)["cases"];
}

} // namespace

TEST(CacheSafetyRun, BadCacheFilesAreRebuiltNeverUsed) {
    const std::string dir = scratchDir("cache_run");
    const std::string cache = dir + "/cache";
    // The quasi-static reference case alone: it uses the reduced model's static part.
    const std::string sweep = "--set speeds=5 --jobs 1 --cache '" + cache + "'";
    const Outcome first = runTrackbed(tinyRunArgs(dir + "/good", sweep), dir + "/good.err");
    ASSERT_EQ(first.exitCode, 0) << first.err;
    const auto [path, hash] = cacheFile(cache);
    ASSERT_FALSE(path.empty()) << "the run wrote no single cache file in " << cache;
    ASSERT_TRUE(trackbed::track::loadReducedModel(path, hash).has_value());
    const std::string goodBytes = readText(path);
    const nlohmann::json expected = casesOf(dir + "/good");

    // Another track's model (other inputs): a stiffer fastener, same mesh.
    const std::string otherTrack = dir + "/other-track.toml";
    {
        std::string t = readText(std::string(TRACKBED_SOURCE_DIR) + "/tests/data/small-track.toml");
        const auto at = t.find("stiffness_vertical = 120e6");
        ASSERT_NE(at, std::string::npos);
        writeText(otherTrack, t.replace(at, 26, "stiffness_vertical = 150e6"));
    }
    const std::string otherCache = dir + "/other-cache";
    const Outcome other = runTrackbed(
        tinyRunArgs(dir + "/other", "--set speeds=5 --jobs 1 --cache '" + otherCache + "' --set track='" +
                                        otherTrack + "'"),
        dir + "/other.err");
    ASSERT_EQ(other.exitCode, 0) << other.err;
    const auto [otherPath, otherHash] = cacheFile(otherCache);
    ASSERT_FALSE(otherPath.empty());
    ASSERT_NE(otherHash, hash);

    struct Damage {
        std::string tag, bytes;
    };
    std::string otherVersion = goodBytes;
    const std::uint32_t version = 2; // the header's u32 after the 8-byte magic
    std::memcpy(&otherVersion[8], &version, sizeof version);
    const std::vector<Damage> damages = {
        {"truncated", goodBytes.substr(0, goodBytes.size() / 2)},
        {"other_version", otherVersion},
        {"other_inputs", readText(otherPath)},
        {"empty", ""},
    };
    for (const Damage& d : damages) {
        writeText(path, d.bytes);
        trackbed::track::CacheMiss why = trackbed::track::CacheMiss::none;
        ASSERT_FALSE(trackbed::track::loadReducedModel(path, hash, &why).has_value()) << d.tag;
        const Outcome o = runTrackbed(tinyRunArgs(dir + "/" + d.tag, sweep), dir + "/" + d.tag + ".err");
        ASSERT_EQ(o.exitCode, 0) << d.tag << ": " << o.err;
        // Rebuilt: a loadable file of the right model again, and the results are those of
        // the good cache (a used bad file would have failed or changed them).
        EXPECT_TRUE(trackbed::track::loadReducedModel(path, hash).has_value()) << d.tag << ": not rebuilt";
        auto cases = casesOf(dir + "/" + d.tag);
        ASSERT_EQ(cases.size(), 1u) << d.tag;
        EXPECT_EQ(cases, expected) << d.tag;
    }
}
