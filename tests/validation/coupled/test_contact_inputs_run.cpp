// The track description's [contact] and [fe_section] keys and heavy-haul-study's run-placement
// keys reach a coupled run (the small test track, one 30 t car, 5 and 100 km/h): each changed
// value shows in summary.json, as what the coupling used and in the results, while the track
// model's hash stays; the safety limits stop a run where they are set. A run is
// deterministic (the same inputs give the same numbers to the bit), so a relative change of
// 1e-6 in a maximum can only come from the changed key.
#include "run_helpers.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

using namespace trackbed::testing;

namespace {

const std::string kSource = TRACKBED_SOURCE_DIR;

std::string smallTrackText() {
    std::ifstream in(kSource + "/tests/data/small-track.toml");
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

/// `text` with the line of `key` (the first line that starts with "key ") replaced.
std::string withLine(std::string text, const std::string& key, const std::string& line) {
    const size_t k = text.find("\n" + key + " ");
    if (k == std::string::npos) throw std::logic_error("no key " + key);
    const size_t eol = text.find('\n', k + 1);
    return text.replace(k + 1, eol - k - 1, line);
}

std::string writeTrack(const std::string& dir, const std::string& name, const std::string& text) {
    const std::string path = dir + "/" + name;
    std::ofstream(path) << text;
    return path;
}

const nlohmann::json& caseOf(const nlohmann::json& sweep, const std::string& id) {
    for (const auto& c : sweep["cases"])
        if (c["id"] == id) return c;
    throw std::logic_error("no case " + id);
}

double largest(const nlohmann::json& c, const std::string& key) {
    double m = 0.0;
    for (const auto& p : c["probes"])
        if (p[key].is_number()) m = std::max(m, p[key].get<double>());
    return m;
}

bool changed(double a, double b) { return std::abs(a - b) > 1e-6 * std::max(std::abs(a), std::abs(b)); }

const std::vector<std::string> kCases = {"cars=1", "axle_loads=30", "speeds=100"};
const char* const kDynamic = "30t_100kmh_seed1";
const char* const kStatic = "30t_5kmh";

} // namespace

TEST(ContactInputsRun, ChangedKeysShowInTheSummaryAndKeepTheModelHash) {
    const std::string dir = workDir("contact_inputs", true);
    ASSERT_EQ(runStudy(dir + "/default", kCases), 0);
    const nlohmann::json a = readJson(dir + "/default/summary.json");

    // Hertz-ellipse G on wheel and rail profiles (relative to the track file's folder: here
    // absolute), a 3-bay hand-over; a longer lead, shorter trail, coarser quasi-static step.
    std::string b = smallTrackText();
    b = withLine(b, "contact_constant", "contact_constant = \"hertz_ellipse\"");
    b = withLine(b, "geometry", "geometry = \"profiles\"\nwheel_profile = \"" + kSource +
                                    "/contact/profiles/lm_worn_wheel.csv\"\nrail_profile = \"" + kSource +
                                    "/contact/profiles/chn60_rail.csv\"");
    b = withLine(b, "conicity", "");
    b = withLine(b, "rail_crown_radius", "");
    b = withLine(b, "handover_bays", "handover_bays = 3");
    std::vector<std::string> sets = kCases;
    sets.insert(sets.end(), {"track=" + writeTrack(dir, "b.toml", b), "lead_distance_irregular=25",
                             "trail_distance=8", "quasi_static_step=0.1"});
    ASSERT_EQ(runStudy(dir + "/changed", sets), 0);
    const nlohmann::json c = readJson(dir + "/changed/summary.json");

    // Creep off up to 150 km/h.
    sets = kCases;
    sets.push_back("track=" + writeTrack(dir, "c.toml",
                                         withLine(smallTrackText(), "creep_min_speed_kmh", "creep_min_speed_kmh = 150")));
    ASSERT_EQ(runStudy(dir + "/no-creep", sets), 0);
    const nlohmann::json n = readJson(dir + "/no-creep/summary.json");

    const auto& aDyn = caseOf(a, kDynamic);
    const auto& cDyn = caseOf(c, kDynamic);
    const auto& nDyn = caseOf(n, kDynamic);
    // What the coupling used.
    EXPECT_EQ(aDyn["track_model"]["contact_constant"], "Zhai, worn tread");
    EXPECT_EQ(cDyn["track_model"]["contact_constant"], "Hertz ellipse of the centred wheelset");
    EXPECT_EQ(aDyn["track_model"]["creep_geometry"], "equivalent cone, conicity 0.05, rail crown radius 0.3 m");
    EXPECT_NE(cDyn["track_model"]["creep_geometry"].get<std::string>().find("profiles lm_worn_wheel.csv on chn60_rail.csv"),
              std::string::npos) << cDyn["track_model"];
    EXPECT_DOUBLE_EQ(aDyn["track_model"]["blend_length_m"].get<double>(), 3.0);
    EXPECT_DOUBLE_EQ(cDyn["track_model"]["blend_length_m"].get<double>(), 1.8);
    EXPECT_EQ(aDyn["track_model"]["creep"], "Kalker linear");
    EXPECT_EQ(nDyn["track_model"]["creep"], "off");
    EXPECT_DOUBLE_EQ(nDyn["track_model"]["creep_min_speed_kmh"].get<double>(), 150.0);
    EXPECT_DOUBLE_EQ(aDyn["front_axle_x0_m"].get<double>(), -20.0);
    EXPECT_DOUBLE_EQ(cDyn["front_axle_x0_m"].get<double>(), -25.0);
    // The run ends 8 m instead of 12 m past the farthest probe but starts 5 m earlier: 1 m
    // more at 100 km/h (0.036 s; 1e-9 s is the sum's round-off).
    EXPECT_NEAR(cDyn["simulated_time_s"].get<double>() - aDyn["simulated_time_s"].get<double>(), 1.0 / (100 / 3.6), 1e-9);
    const auto& aStatic = caseOf(a, kStatic);
    const auto& cStatic = caseOf(c, kStatic);
    EXPECT_NE(cStatic["method"].get<std::string>().find("0.1 m steps"), std::string::npos) << cStatic["method"];
    // Half as many positions over a travel 1 m shorter (trail 8 m; the quasi-static lead is
    // lead_distance, unchanged): ±1 for the rounding of each count.
    EXPECT_NEAR(cStatic["steps"].get<double>(), (aStatic["steps"].get<double>() * 0.05 - 4.0) / 0.1, 1.0);

    // In the results: the changed keys move the dynamic maxima (creep off alone: +7 % in the
    // largest acceleration when measured), the model does not change.
    EXPECT_TRUE(changed(largest(aDyn, "max_az_m_s2"), largest(cDyn, "max_az_m_s2")));
    EXPECT_TRUE(changed(largest(aDyn, "max_az_m_s2"), largest(nDyn, "max_az_m_s2")));
    EXPECT_EQ(aDyn["track_model_hash"], cDyn["track_model_hash"]);
    EXPECT_EQ(aDyn["track_model_hash"], nDyn["track_model_hash"]);
}

// derailment_lateral_displacement and max_loss_of_contact_time are what check() stops at.
TEST(ContactInputsRun, SafetyLimitsStopTheRunWhereTheyAreSet) {
    const std::string dir = workDir("contact_limits", true);
    // On the class-6 track the wheelsets move laterally by about a micrometre within 0.05 s:
    // a 1 µm limit stops the dynamic case, naming the key and the limit.
    std::vector<std::string> sets = kCases;
    sets.push_back("track=" + writeTrack(dir, "derail.toml",
                                         withLine(smallTrackText(), "derailment_lateral_displacement",
                                                  "derailment_lateral_displacement = 1e-6")));
    EXPECT_EQ(runStudy(dir + "/derail", sets), 1);
    const nlohmann::json derail = readJson(dir + "/derail/summary.json");
    const auto& d = caseOf(derail, kDynamic);
    EXPECT_EQ(d["status"], "failed");
    EXPECT_NE(d["error"].get<std::string>().find("derailment_lateral_displacement = 0.001 mm"), std::string::npos)
        << d["error"];

    // On a class-1 track with the largest Sato roughness a wheel leaves the rail now and then.
    // With a 0.1 ms limit the run stops at the first such loss; with the default 50 ms at a
    // later one: the same trajectory up to the first stop, so at least 50 ms earlier.
    auto stopTime = [&](const std::string& name, const std::string& limit) {
        std::vector<std::string> s = kCases;
        s.insert(s.end(), {"fra_class=1", "sato_A=1e-5"});
        s.push_back("track=" + writeTrack(dir, name + ".toml",
                                          withLine(smallTrackText(), "max_loss_of_contact_time",
                                                   "max_loss_of_contact_time = " + limit)));
        runStudy(dir + "/" + name, s);
        const nlohmann::json sweep = readJson(dir + "/" + name + "/summary.json");
        const auto& c = caseOf(sweep, kDynamic);
        if (c["status"] == "ok") return 1e9; // never stopped
        const std::string m = c["error"];
        EXPECT_NE(m.find("lost contact for more than " + limit + " s ([contact] max_loss_of_contact_time)"),
                  std::string::npos) << m;
        std::smatch t;
        EXPECT_TRUE(std::regex_search(m, t, std::regex("at t = ([0-9.e+-]+) s"))) << m;
        return t.size() > 1 ? std::stod(t[1]) : -1.0;
    };
    const double brief = stopTime("loss-short", "0.0001");
    const double standard = stopTime("loss-default", "0.05");
    EXPECT_GT(brief, 0.0);
    EXPECT_LT(brief, 1e9) << "the 0.1 ms limit never stopped the run";
    EXPECT_LE(brief, standard - 0.05 + 0.0001);
}
