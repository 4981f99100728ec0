// The [fe_section] table of a track description (plugins/track_subgrade/section_handover.h):
// the default hand-over, a value that reaches the coupling, and the refusals.
#include "plugins/track_subgrade/section_handover.h"

#include "common/input_error.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

using namespace trackbed;
using namespace trackbed::track_subgrade;

namespace {

const std::string kSmallTrack = std::string(TRACKBED_SOURCE_DIR) + "/tests/data/small-track.toml";

/// The small track (20 bays of 0.6 m) without its [fe_section] table, plus `table`.
std::string trackWith(const std::string& name, const std::string& table) {
    std::ifstream in(kSmallTrack);
    std::stringstream s;
    s << in.rdbuf();
    std::string text = s.str();
    text = text.substr(0, text.find("\n[fe_section]") + 1) + table;
    const std::string path = std::string(TRACKBED_BINARY_DIR) + "/" + name;
    std::ofstream(path) << text;
    return path;
}

SectionHandover read(const std::string& path) {
    return readSectionHandover(path, track::readTrackDescription(path));
}

std::string refusal(const std::string& path) {
    try {
        read(path);
    } catch (const InputError& e) {
        return e.what();
    }
    return "accepted";
}

} // namespace

TEST(SectionHandover, DefaultIsFiveBaysAndAValueReachesTheCoupling) {
    EXPECT_EQ(read(trackWith("handover_none.toml", "")).bays, kBlendBays);
    EXPECT_EQ(kBlendBays, 5);
    EXPECT_EQ(read(trackWith("handover_empty.toml", "[fe_section]\n")).bays, kBlendBays);
    EXPECT_EQ(read(kSmallTrack).bays, 5); // the file states the default
    EXPECT_EQ(read(trackWith("handover_8.toml", "[fe_section]\nhandover_bays = 8\n")).bays, 8);
    EXPECT_EQ(read(trackWith("handover_10.toml", "[fe_section]\nhandover_bays = 10\n")).bays, 10);
}

TEST(SectionHandover, BadValuesAreRefusedNamingFileLineKeyAndValue) {
    const std::string over = trackWith("handover_11.toml", "[fe_section]\nhandover_bays = 11\n");
    std::string m = refusal(over);
    EXPECT_NE(m.find(over + ":"), std::string::npos) << m;
    EXPECT_NE(m.find("fe_section.handover_bays = 11"), std::string::npos) << m;
    EXPECT_NE(m.find("at most 10 bays"), std::string::npos) << m;
    m = refusal(trackWith("handover_0.toml", "[fe_section]\nhandover_bays = 0\n"));
    EXPECT_NE(m.find("fe_section.handover_bays = 0"), std::string::npos) << m;
    EXPECT_NE(m.find("an integer in [1,"), std::string::npos) << m;
    m = refusal(trackWith("handover_real.toml", "[fe_section]\nhandover_bays = 4.5\n"));
    EXPECT_NE(m.find("fe_section.handover_bays = 4.5"), std::string::npos) << m;
    EXPECT_NE(m.find("an integer"), std::string::npos) << m;
    m = refusal(trackWith("handover_typo.toml", "[fe_section]\nhandover_bay = 4\n"));
    EXPECT_NE(m.find("fe_section.handover_bay"), std::string::npos) << m;
    EXPECT_NE(m.find("(unknown key)"), std::string::npos) << m;
    // The track reader leaves the table to this reader but still wants a table.
    const std::string scalar = std::string(TRACKBED_BINARY_DIR) + "/handover_scalar.toml";
    {
        std::ifstream in(trackWith("handover_scalar_base.toml", ""));
        std::ofstream out(scalar);
        out << "fe_section = 5\n" << in.rdbuf(); // a root key, before the first table
    }
    m = "accepted";
    try {
        track::readTrackDescription(scalar);
    } catch (const InputError& e) {
        m = e.what();
    }
    EXPECT_NE(m.find("fe_section = 5"), std::string::npos) << m;
    EXPECT_NE(m.find("a table"), std::string::npos) << m;
}
