// Both force plugins are registered: `trackbed list` names track_subgrade and winkler_beam
// among the track couplings; and a probe maximum the coupling does not model (NaN) is
// written to summary.json as null and read back as NaN.
#include "framework/run/case_summary_json.h"

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>

TEST(WinklerBeamPlugin, ListShowsBothCouplings) {
    const std::string out = std::string(TRACKBED_BINARY_DIR) + "/tests/unit/coupling/list.out";
    const std::string cmd = std::string("'") + TRACKBED_CLI + "' list > '" + out + "' 2>&1";
    const int status = std::system(cmd.c_str());
    ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
    std::ifstream in(out);
    std::stringstream text;
    text << in.rdbuf();
    const std::string s = text.str();
    const size_t section = s.find("Track couplings:");
    ASSERT_NE(section, std::string::npos) << s;
    const std::string couplings = s.substr(section, s.find("\n\n", section) - section);
    EXPECT_NE(couplings.find("\n  track_subgrade "), std::string::npos) << couplings;
    EXPECT_NE(couplings.find("\n  winkler_beam "), std::string::npos) << couplings;
}

TEST(WinklerBeamPlugin, UnmodelledMaximaAreNullInTheSummary) {
    trackbed::CaseSummary s;
    s.id = "case";
    s.version = "test";
    trackbed::ProbeResult p;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    p.maxSigmaZZ = nan;
    p.maxAz = nan;
    p.maxAzLowPass = {{100.0, nan}};
    p.maxSettlement = 1.5e-3;
    s.probes.push_back(p);
    // nlohmann::json holds the NaN as a number and writes it as null.
    const std::string text = trackbed::caseSummaryToJson(s).dump();
    const nlohmann::json j = nlohmann::json::parse(text);
    EXPECT_TRUE(j["probes"][0]["max_sigma_zz_kPa"].is_null()) << text;
    EXPECT_TRUE(j["probes"][0]["max_az_m_s2"].is_null()) << text;
    const trackbed::CaseSummary back = trackbed::caseSummaryFromJson(text, "test");
    ASSERT_EQ(back.probes.size(), 1u);
    EXPECT_TRUE(std::isnan(back.probes[0].maxSigmaZZ));
    EXPECT_TRUE(std::isnan(back.probes[0].maxAz));
    EXPECT_TRUE(std::isnan(back.probes[0].maxAzBelow(100.0)));
    EXPECT_DOUBLE_EQ(back.probes[0].maxSettlement, 1.5e-3);
}
