// `trackbed check DIR --json` (docs/code-checks.md) on the results sample (CTest fixture
// results_sample: two cases of the study scenario on tests/data/small-track.toml):
//  1. its numbers agree with the case summaries: the computed stress at depth 0 on the
//     centreline, the design stress recomputed here from axle_load_t and speed_kmh, and for
//     every probe line and ratio k a depth at which the summaries' σzz, interpolated linearly
//     between the probes, equals k σ_v with σ_v summed by hand from the track's layers;
//  2. a failed case is listed as not checked;
//  3. bad input exits 2 with one message naming the folder, file or key, and prints nothing
//     else: a missing folder, a folder without summary.json, a listed case without its
//     folder, a case without a probe at depth 0;
//  4. --code runs one family: arema's numbers recomputed here from the summaries, the track's
//     sleeper and ballast and the wagon's wheel; eisenmann's coefficient as the ratio of the two
//     cases' surface stresses and its factor by hand; an unknown name is refused with the list;
//  5. --settlement: the plastic strain at every probe depth of a counted layer is
//     a (σ/σ_s)^m N^b of the summary's σzz, the settlement their trapezoid sum, two traffic
//     shares combine by equivalent cycles; bad settlement
//     inputs exit 2 naming the file and key; the Markdown a report calls has every section.
#include "cli_run.h"

#include "framework/run/code_checks.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;
using trackbed::testing::runCli;

namespace {

const std::string kSample = TRACKBED_RESULTS_SAMPLE;

nlohmann::json readJson(const fs::path& p) {
    std::ifstream in(p);
    std::ostringstream s;
    s << in.rdbuf();
    if (s.str().empty()) ADD_FAILURE() << p << " missing: run `ctest -R results_format_sample` first";
    return nlohmann::json::parse(s.str());
}

void writeJson(const fs::path& p, const nlohmann::json& j) {
    fs::create_directories(p.parent_path());
    std::ofstream(p) << j.dump(2);
}

/// σ_v (kPa) of tests/data/small-track.toml below the formation surface, typed in from the
/// file: bedding surface 0.7 m 2100 kg/m³, underlayer 2.3 m 1900, subgrade body 6 m 1800,
/// foundation 5 m 1900; g = 9.81.
double handSelfWeightKPa(double z) {
    const double h[] = {0.7, 2.3, 6.0, 5.0}, rho[] = {2100, 1900, 1800, 1900};
    double top = 0.0, s = 0.0;
    for (int i = 0; i < 4; ++i) {
        s += rho[i] * 9.81 * std::min(std::max(z - top, 0.0), h[i]);
        top += h[i];
    }
    return s / 1e3;
}

/// The summary's σzz (kPa) along one lateral offset, interpolated linearly at depth z.
// The summary's maximum σzz (or, with `deviator`, its stress_state's maximum σ1 − σ3) at depth
// z of the line at `lateral`, interpolated linearly between the probes.
double profileAt(const nlohmann::json& summary, double lateral, double z, bool deviator = false) {
    std::vector<std::pair<double, double>> pts;
    for (const auto& p : summary["probes"])
        if (p["lateral_m"].get<double>() == lateral)
            pts.emplace_back(p["depth_m"].get<double>(),
                             deviator ? p["stress_state"]["max_deviator_kPa"].get<double>()
                                      : p["max_sigma_zz_kPa"].get<double>());
    std::sort(pts.begin(), pts.end());
    for (size_t i = 1; i < pts.size(); ++i)
        if (z <= pts[i].first) {
            const auto& [z0, s0] = pts[i - 1];
            const auto& [z1, s1] = pts[i];
            return s0 + (s1 - s0) * (z - z0) / (z1 - z0);
        }
    ADD_FAILURE() << "depth " << z << " outside the probes";
    return NAN;
}

TEST(CheckCommand, NumbersAgreeWithTheCaseSummaries) {
    const fs::path dir = fs::path(kSample) / "sweep";
    const auto run = runCli(TRACKBED_CLI, "check '" + dir.string() + "' --json");
    ASSERT_EQ(run.exitCode, 0) << run.output;
    const nlohmann::json r = nlohmann::json::parse(run.output);
    const nlohmann::json sweep = readJson(dir / "summary.json");
    ASSERT_EQ(r["cases"].size(), sweep["cases"].size());
    for (const auto& c : r["cases"]) {
        SCOPED_TRACE(c["id"].get<std::string>());
        ASSERT_EQ(c["status"], "ok");
        const nlohmann::json s = readJson(dir / c["id"].get<std::string>() / "summary.json");
        EXPECT_DOUBLE_EQ(c["subgrade_bed_thickness_m"].get<double>(), 0.7 + 2.3);
        double surface = NAN;
        for (const auto& p : s["probes"])
            if (p["depth_m"] == 0.0 && p["lateral_m"] == 0.0) surface = p["max_sigma_zz_kPa"];
        const auto& d = c["design_stress"];
        // The command turns kPa into Pa and back: a rounding of an ulp or two.
        EXPECT_NEAR(d["computed_max_sigma_zz_kPa"].get<double>(), surface, 1e-12 * surface);
        const double P = s["axle_load_t"].get<double>() * 9.81;
        const double design = 0.26 * P * (1 + 0.004 * s["speed_kmh"].get<double>());
        EXPECT_NEAR(d["design_sigma_d_kPa"].get<double>(), design, 1e-12 * design);
        EXPECT_NEAR(d["ratio_computed_to_design"].get<double>(), surface / design, 1e-12);
        ASSERT_EQ(c["lines"].size(), 2u); // centreline and under the left rail
        for (const auto& line : c["lines"]) {
            const double y = line["lateral_m"].get<double>();
            for (const auto& k : line["bed_depth"]) {
                ASSERT_FALSE(k["below_deepest_probe"].get<bool>());
                const double z = k["depth_m"].get<double>();
                const double ratio = k["ratio"].get<double>();
                // At the reported depth the interpolated stress is k σ_v: both sides are
                // sums of a few products, equal to ~1e-14 kPa; 1e-9 kPa leaves room for the
                // root's rounding (f changes by ~10 kPa per m there, so 1e-9 kPa is 1e-10 m).
                EXPECT_NEAR(profileAt(s, y, z), ratio * handSelfWeightKPa(z), 1e-9);
                // The first crossing: every probe above it is still above k σ_v.
                for (const auto& p : s["probes"]) {
                    if (p["lateral_m"] == y && p["depth_m"].get<double>() < z) {
                        EXPECT_GT(p["max_sigma_zz_kPa"].get<double>(),
                                  ratio * handSelfWeightKPa(p["depth_m"].get<double>()));
                    }
                }
                EXPECT_NEAR(k["margin_m"].get<double>(), 3.0 - z, 1e-12);
                EXPECT_EQ(k["pass"].get<bool>(), z <= 3.0);
            }
        }
    }
}

TEST(CheckCommand, FailedCaseIsNotChecked) {
    const auto run = runCli(TRACKBED_CLI, "check '" + kSample + "/sweep-failed' --json");
    ASSERT_EQ(run.exitCode, 0) << run.output;
    const nlohmann::json r = nlohmann::json::parse(run.output);
    bool sawFailed = false;
    for (const auto& c : r["cases"])
        if (c["status"] == "failed") {
            sawFailed = true;
            EXPECT_FALSE(c.contains("lines"));
            EXPECT_FALSE(c["error"].get<std::string>().empty());
        }
    EXPECT_TRUE(sawFailed);
}

/// Exit 2 and one line of message naming `what`; no table or JSON.
void expectBadInput(const std::string& dir, const std::string& what) {
    const auto run = runCli(TRACKBED_CLI, "check '" + dir + "' --json");
    EXPECT_EQ(run.exitCode, 2) << run.output;
    EXPECT_NE(run.output.find(what), std::string::npos) << run.output;
    EXPECT_EQ(run.output.find('{'), std::string::npos) << run.output;
    EXPECT_EQ(std::count(run.output.begin(), run.output.end(), '\n'), 1) << run.output;
}

TEST(CheckCommand, BadFoldersExitTwoWithOneMessage) {
    const fs::path scratch = fs::path(TRACKBED_BINARY_DIR) / "check-command-scratch";
    fs::remove_all(scratch);
    expectBadInput((scratch / "absent").string(), "RESULTS_DIR = " + (scratch / "absent").string());

    fs::create_directories(scratch / "empty");
    expectBadInput((scratch / "empty").string(), (scratch / "empty" / "summary.json").string());

    // The sweep summary lists a finished case whose folder is not there.
    const nlohmann::json sweep = readJson(fs::path(kSample) / "sweep" / "summary.json");
    writeJson(scratch / "no-case" / "summary.json", sweep);
    const std::string firstId = sweep["cases"][0]["id"];
    expectBadInput((scratch / "no-case").string(),
                   (scratch / "no-case" / firstId / "summary.json").string());

    // A case without its probes at depth 0.
    nlohmann::json one = sweep;
    one["cases"] = nlohmann::json::array({sweep["cases"][0]});
    nlohmann::json s = readJson(fs::path(kSample) / "sweep" / firstId / "summary.json");
    nlohmann::json kept = nlohmann::json::array();
    for (const auto& p : s["probes"])
        if (p["depth_m"] != 0.0) kept.push_back(p);
    s["probes"] = kept;
    writeJson(scratch / "no-surface" / "summary.json", one);
    writeJson(scratch / "no-surface" / firstId / "summary.json", s);
    expectBadInput((scratch / "no-surface").string(), "depth_m 0");
    fs::remove_all(scratch);
}

/// The largest σzz (kPa) at depth 0 over the summary's probes, and the one at lateral y.
double surfaceMax(const nlohmann::json& summary) {
    double m = 0.0;
    for (const auto& p : summary["probes"])
        if (p["depth_m"] == 0.0) m = std::max(m, p["max_sigma_zz_kPa"].get<double>());
    return m;
}
double surfaceAt(const nlohmann::json& summary, double y) {
    for (const auto& p : summary["probes"])
        if (p["depth_m"] == 0.0 && p["lateral_m"].get<double>() == y) return p["max_sigma_zz_kPa"];
    ADD_FAILURE() << "no surface probe at y = " << y;
    return NAN;
}

TEST(CheckCommand, AremaFamilyByHand) {
    const fs::path dir = fs::path(kSample) / "sweep";
    const auto run = runCli(TRACKBED_CLI, "check '" + dir.string() + "' --code arema --json");
    ASSERT_EQ(run.exitCode, 0) << run.output;
    const nlohmann::json r = nlohmann::json::parse(run.output);
    EXPECT_EQ(r["codes"], nlohmann::json::array({"arema"}));
    EXPECT_FALSE(r.contains("alpha_per_kmh"));
    for (const auto& c : r["cases"]) {
        SCOPED_TRACE(c["id"].get<std::string>());
        EXPECT_FALSE(c.contains("design_stress"));
        EXPECT_FALSE(c.contains("eisenmann"));
        const nlohmann::json s = readJson(dir / c["id"].get<std::string>() / "summary.json");
        // By hand in inch-psi-mph: wheel load P (kN), the wagon's 0.84 m wheel = 33.071 in,
        // tests/data/small-track.toml's sleeper 2.6 × 0.32 m on 0.35 m = 13.78 in of ballast.
        const double P = s["axle_load_t"].get<double>() * 9.81 / 2.0;
        const double mph = s["speed_kmh"].get<double>() / 1.609344;
        const double theta = 33.0 * mph / (100.0 * 840.0 / 25.4);
        const double pa = 2.0 * 0.5 * P * (1.0 + theta) / (2.6 * 0.32);
        const double talbot = 16.8 * pa / std::pow(350.0 / 25.4, 1.25);
        const double allowable = 20.0 * 6.894757293168361;
        const auto& a = c["arema"];
        // Products of a few decimals and one power: equal to ~1e-14 relative; 1e-11 leaves
        // room and catches any wrong constant (16.8, 1.25, 33/100, DF, the area).
        EXPECT_NEAR(a["impact_factor"].get<double>(), theta, 1e-11 * (theta + 1e-3));
        EXPECT_NEAR(a["sleeper_ballast_pressure_kPa"].get<double>(), pa, 1e-11 * pa);
        EXPECT_NEAR(a["talbot"]["pressure_kPa"].get<double>(), talbot, 1e-11 * talbot);
        EXPECT_NEAR(a["allowable_kPa"].get<double>(), allowable, 1e-11 * allowable);
        EXPECT_NEAR(a["talbot"]["margin_kPa"].get<double>(), allowable - talbot, 1e-9);
        EXPECT_EQ(a["talbot"]["pass"].get<bool>(), talbot <= allowable);
        const double computed = surfaceMax(s);
        EXPECT_NEAR(a["computed"]["pressure_kPa"].get<double>(), computed, 1e-12 * computed);
        EXPECT_EQ(a["computed"]["pass"].get<bool>(), computed <= allowable);
        EXPECT_NE(a["wheel_diameter_from"].get<std::string>().find("wagon-30t"), std::string::npos);
    }
    // The wheel diameter from the command line replaces the vehicle's: θ ∝ 1/D.
    const auto big = runCli(TRACKBED_CLI, "check '" + dir.string() + "' --code arema --wheel-diameter-mm 1680 --json");
    ASSERT_EQ(big.exitCode, 0) << big.output;
    const nlohmann::json rb = nlohmann::json::parse(big.output);
    for (size_t i = 0; i < r["cases"].size(); ++i)
        EXPECT_NEAR(rb["cases"][i]["arema"]["impact_factor"].get<double>(),
                    r["cases"][i]["arema"]["impact_factor"].get<double>() / 2.0, 1e-14);
}

TEST(CheckCommand, EisenmannFamilyByHand) {
    const fs::path dir = fs::path(kSample) / "sweep";
    for (const auto& [options, phi100] :
         std::vector<std::pair<std::string, double>>{{"", 1.0 + 3 * 0.2 * (1 + 40.0 / 140)},
                                                     {"--track-quality very-good --confidence 68.3", 1.0 + 0.1 * (1 + 40.0 / 140)}}) {
        SCOPED_TRACE(options);
        const auto run = runCli(TRACKBED_CLI, "check '" + dir.string() + "' --code eisenmann --json " + options);
        ASSERT_EQ(run.exitCode, 0) << run.output;
        const nlohmann::json r = nlohmann::json::parse(run.output);
        EXPECT_EQ(r["codes"], nlohmann::json::array({"eisenmann"}));
        const auto& ref = r["cases"][0];
        ASSERT_EQ(ref["id"], "30t_5kmh");
        EXPECT_TRUE(ref["eisenmann"]["is_static_reference"].get<bool>());
        const auto& dyn = r["cases"][1];
        ASSERT_EQ(dyn["id"], "30t_100kmh_seed1");
        const auto& e = dyn["eisenmann"];
        EXPECT_EQ(e["static_reference"], "30t_5kmh");
        EXPECT_NEAR(e["dynamic_factor"].get<double>(), phi100, 1e-13);
        const nlohmann::json s5 = readJson(dir / "30t_5kmh" / "summary.json");
        const nlohmann::json s100 = readJson(dir / "30t_100kmh_seed1" / "summary.json");
        ASSERT_EQ(e["lines"].size(), 2u);
        for (const auto& l : e["lines"]) {
            const double y = l["lateral_m"].get<double>();
            const double k = surfaceAt(s100, y) / surfaceAt(s5, y);
            // A ratio of two numbers read back: equal to an ulp or two.
            EXPECT_NEAR(l["coefficient"].get<double>(), k, 1e-12 * k);
            EXPECT_NEAR(l["margin"].get<double>(), phi100 - k, 1e-12);
            EXPECT_EQ(l["pass"].get<bool>(), k <= phi100);
        }
    }
}

TEST(CheckCommand, UnknownCodeAndOptionsAreRefused) {
    const std::string dir = kSample + "/sweep";
    for (const auto& [args, what] : std::vector<std::pair<std::string, std::string>>{
             {"--code arma", "--code = arma: expected one of tb10001, arema, eisenmann, all"},
             {"--track-quality fair", "--track-quality = fair"},
             {"--confidence 90", "--confidence = 90"},
             {"--distribution-factor 1.5", "--distribution-factor = 1.5"},
             {"--settlement /nonexistent.toml", "--settlement = /nonexistent.toml"}}) {
        const auto run = runCli(TRACKBED_CLI, "check '" + dir + "' --json " + args);
        EXPECT_EQ(run.exitCode, 2) << args << "\n" << run.output;
        EXPECT_NE(run.output.find(what), std::string::npos) << run.output;
        EXPECT_EQ(std::count(run.output.begin(), run.output.end(), '\n'), 1) << run.output;
    }
}

const char* const kSettlement = R"(
[traffic]
mgt_per_year = 60
years = 20
[[traffic.mix]]
axle_load_t = 30
speed_kmh = 100
share = 1.0
[layers.bedding_underlayer]
soil = "CL"
compressive_strength_kPa = 150
[layers.subgrade_body]
soil = "CH"
compressive_strength_kPa = 90
)";

std::string writeScratch(const std::string& name, const std::string& text) {
    const fs::path dir = fs::path(TRACKBED_BINARY_DIR) / "check-settlement-scratch";
    fs::create_directories(dir);
    std::ofstream(dir / name) << text;
    return (dir / name).string();
}

TEST(CheckCommand, SettlementFromTheSummaries) {
    const fs::path dir = fs::path(kSample) / "sweep";
    const std::string input = writeScratch("good.toml", kSettlement);
    const auto run = runCli(TRACKBED_CLI, "check '" + dir.string() + "' --code tb10001 --settlement '" + input + "' --json");
    ASSERT_EQ(run.exitCode, 0) << run.output;
    const nlohmann::json st = nlohmann::json::parse(run.output)["settlement"];
    const nlohmann::json s = readJson(dir / "30t_100kmh_seed1" / "summary.json");
    // N = 60 MGT × 20 years × 10⁶ / 30 t = 4·10⁷ axle passes.
    ASSERT_EQ(st["mix"].size(), 1u);
    EXPECT_DOUBLE_EQ(st["mix"][0]["axle_passes"].get<double>(), 4e7);
    EXPECT_EQ(st["mix"][0]["cases"], nlohmann::json::array({"30t_100kmh_seed1"}));
    EXPECT_NE(st["deviator_stress"].get<std::string>().find("deviator stress sigma_1 - sigma_3"),
              std::string::npos);
    // small-track.toml: bedding_underlayer 0.7–3.0 m (CL), subgrade_body 3.0–9.0 m (CH).
    struct Soil { double top, bottom, a, b, m, strength; };
    const Soil cl{0.7, 3.0, 1.1, 0.16, 2.0, 150.0}, ch{3.0, 9.0, 1.2, 0.18, 2.4, 90.0};
    ASSERT_EQ(st["lines"].size(), 2u);
    for (const auto& line : st["lines"]) {
        SCOPED_TRACE(line["label"].get<std::string>());
        const double y = line["lateral_m"].get<double>();
        double total = 0.0, previous = NAN, previousDepth = NAN;
        std::string previousLayer;
        size_t atProbes = 0;
        for (const auto& p : line["profile"]) {
            const double z = p["depth_m"].get<double>();
            const std::string layer = p["layer"];
            ASSERT_TRUE(layer == "bedding_underlayer" || layer == "subgrade_body") << layer;
            const Soil& soil = layer == "bedding_underlayer" ? cl : ch;
            EXPECT_GE(z, soil.top);
            EXPECT_LE(z, soil.bottom);
            // A dynamic track_subgrade case: σ_d is the computed deviator σ1 − σ3.
            const double sigma = p["sigma_d_kPa"][0].get<double>();
            EXPECT_NEAR(sigma, profileAt(s, y, z, true), 1e-9 * sigma);
            // Li & Selig with N = 4·10⁷, percent; a few powers: 1e-11 relative.
            const double strain = soil.a * std::pow(sigma / soil.strength, soil.m) * std::pow(4e7, soil.b);
            EXPECT_NEAR(p["strain_percent"].get<double>(), strain, 1e-11 * strain);
            for (const auto& q : s["probes"])
                if (q["lateral_m"].get<double>() == y && q["depth_m"].get<double>() == z) ++atProbes;
            if (layer == previousLayer) total += 0.5 * (previous + strain) / 100.0 * (z - previousDepth);
            previous = strain;
            previousDepth = z;
            previousLayer = layer;
        }
        EXPECT_GT(atProbes, 3u);
        EXPECT_GT(total, 0.0);
        EXPECT_NEAR(line["settlement_mm"].get<double>(), total * 1e3, 1e-9 * total * 1e3);
        EXPECT_EQ(line["settlement_pass"].get<bool>(), total * 1e3 <= 25.0);
        EXPECT_EQ(line["layers"][0]["counted"], false);   // bedding_surface: no soil given
        EXPECT_DOUBLE_EQ(line["layers"][0]["settlement_mm"].get<double>(), 0.0);
    }
}

TEST(CheckCommand, SettlementOfMixedTrafficByEquivalentCycles) {
    // Half the tonnage at 5 km/h, half at 100 km/h: N = 2·10⁷ each; at every point
    // ε_p = a (1/σ_s)^m [N σ_5^(m/b) + N σ_100^(m/b)]^b (docs/settlement.md, "Mixed traffic").
    std::string text = kSettlement;
    text.replace(text.find("share = 1.0"), 11,
                 "share = 0.5\n[[traffic.mix]]\naxle_load_t = 30\nspeed_kmh = 5\nshare = 0.5");
    const std::string input = writeScratch("mixed.toml", text);
    const fs::path dir = fs::path(kSample) / "sweep";
    const auto run = runCli(TRACKBED_CLI, "check '" + dir.string() + "' --code arema --settlement '" + input + "' --json");
    ASSERT_EQ(run.exitCode, 0) << run.output;
    const nlohmann::json st = nlohmann::json::parse(run.output)["settlement"];
    ASSERT_EQ(st["mix"].size(), 2u);
    // The 5 km/h case is quasi-static (no stress tensor): σzz stands in for both shares.
    EXPECT_NE(st["deviator_stress"].get<std::string>().find("stands in"), std::string::npos);
    EXPECT_DOUBLE_EQ(st["mix"][0]["axle_passes"].get<double>(), 2e7);
    EXPECT_DOUBLE_EQ(st["mix"][1]["axle_passes"].get<double>(), 2e7);
    const nlohmann::json s100 = readJson(dir / "30t_100kmh_seed1" / "summary.json");
    const nlohmann::json s5 = readJson(dir / "30t_5kmh" / "summary.json");
    for (const auto& p : st["lines"][0]["profile"]) {
        const double z = p["depth_m"].get<double>();
        const bool cl = p["layer"] == "bedding_underlayer";
        const double a = cl ? 1.1 : 1.2, b = cl ? 0.16 : 0.18, m = cl ? 2.0 : 2.4, ss = cl ? 150.0 : 90.0;
        const double s1 = profileAt(s100, 0.0, z), s2 = profileAt(s5, 0.0, z);
        EXPECT_NEAR(p["sigma_d_kPa"][0].get<double>(), s1, 1e-9 * s1);
        EXPECT_NEAR(p["sigma_d_kPa"][1].get<double>(), s2, 1e-9 * s2);
        const double strain = a * std::pow((2e7 * std::pow(s1 / ss, m / b) + 2e7 * std::pow(s2 / ss, m / b)), b);
        // Powers of ratios with exponents up to m/b = 15: 1e-10 relative covers their rounding.
        EXPECT_NEAR(p["strain_percent"].get<double>(), strain, 1e-10 * strain) << "z = " << z;
    }
}

TEST(CheckCommand, BadSettlementInputsAreRefused) {
    const std::string dir = kSample + "/sweep";
    std::string text = kSettlement;
    text.replace(text.find("axle_load_t = 30"), 16, "axle_load_t = 25");
    const std::string noCase = writeScratch("no-case.toml", text);
    auto run = runCli(TRACKBED_CLI, "check '" + dir + "' --json --settlement '" + noCase + "'");
    EXPECT_EQ(run.exitCode, 2) << run.output;
    EXPECT_NE(run.output.find(noCase), std::string::npos) << run.output;
    EXPECT_NE(run.output.find("axle_load_t = 25 t at 100 km/h"), std::string::npos) << run.output;
    EXPECT_NE(run.output.find("30 t at 100 km/h"), std::string::npos) << run.output; // what there is
    EXPECT_EQ(std::count(run.output.begin(), run.output.end(), '\n'), 1) << run.output;

    text = kSettlement;
    text.replace(text.find("soil = \"CH\""), 11, "soil = \"SM\"");
    const std::string badSoil = writeScratch("bad-soil.toml", text);
    run = runCli(TRACKBED_CLI, "check '" + dir + "' --json --settlement '" + badSoil + "'");
    EXPECT_EQ(run.exitCode, 2) << run.output;
    EXPECT_NE(run.output.find("layers.subgrade_body.soil = \"SM\""), std::string::npos) << run.output;
    EXPECT_NE(run.output.find("CH"), std::string::npos) << run.output;
}

TEST(CheckCommand, MarkdownForAReportHasEverySection) {
    trackbed::CodeCheckOptions o;
    o.settlementFile = writeScratch("report.toml", kSettlement);
    const nlohmann::json r = trackbed::calcCodeChecks(kSample + "/sweep", o);
    const std::string md = trackbed::codeChecksMarkdown(r);
    for (const char* heading : {"### Design dynamic stress", "### Subgrade-bed depth", "### AREMA",
                                "### Eisenmann", "### Settlement"})
        EXPECT_NE(md.find(heading), std::string::npos) << heading << "\n" << md;
    EXPECT_NE(md.find("| 30t_100kmh_seed1 |"), std::string::npos) << md;
}

} // namespace
