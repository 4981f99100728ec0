// Reading and checking track descriptions: the heavy-haul file reproduces Table 2 of the
// study; every kind of bad input is refused with a message naming file, key and value.
#include "track/track_description.h"

#include "common/input_error.h"
#include "track_text.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace trackbed::track;
using trackbed::InputError;
using trackbed::track::testing::heavyHaulText;
using trackbed::track::testing::withRenamedKey;
using trackbed::track::testing::withValue;

TEST(TrackDescription, HeavyHaulReproducesTable2) {
    const TrackDescription d =
        readTrackDescription(std::string(TRACKBED_SOURCE_DIR) + "/tracks/heavy-haul.toml");
    // Exact decimal inputs: compared to 1e-12 relative (parsing round-off only).
    auto near = [](double a, double b) { return std::fabs(a - b) <= 1e-12 * std::fabs(b); };
    EXPECT_TRUE(near(d.rail.material.youngsModulus, 2.11e11));
    EXPECT_TRUE(near(d.rail.area, 96.26e-4));
    EXPECT_TRUE(near(d.fastener.stiffnessVertical, 120e6));
    EXPECT_TRUE(near(d.fastener.torsionalStiffness, 1e13));
    ASSERT_EQ(d.layers.size(), 4u);
    EXPECT_EQ(d.layers[0].name, "ballast");
    EXPECT_TRUE(near(d.layers[0].thickness, 0.35));
    EXPECT_TRUE(near(d.layers[1].topWidth, 8.10));
    EXPECT_TRUE(near(d.layers[3].thickness, 6.0));
    // Bedding underlayer's top width continues the bedding surface's slope: 8.1 + 2·1.5·0.7.
    EXPECT_TRUE(near(d.layers[2].topWidth, 10.2));
    EXPECT_EQ(d.sleeperCount(), 67);
    EXPECT_TRUE(near(d.baseLevel(), -14.0));
    // Rayleigh from ζ = 0.05 at 2 and 80 Hz: ζ(ω) = α/(2ω) + βω/2 must give back 0.05.
    for (double f : {2.0, 80.0}) {
        const double w = 2 * M_PI * f;
        EXPECT_NEAR(d.damping.alpha / (2 * w) + d.damping.beta * w / 2, 0.05, 1e-12);
    }
}

namespace {
// Expects an InputError whose message contains every fragment.
void expectRefused(const std::string& text, std::initializer_list<const char*> fragments) {
    try {
        parseTrackDescription(text, "bad.toml");
        ADD_FAILURE() << "accepted a bad description";
    } catch (const InputError& e) {
        const std::string m = e.what();
        for (const char* f : fragments) EXPECT_NE(m.find(f), std::string::npos) << m;
    }
}
} // namespace

TEST(TrackDescription, RefusesNegativeThickness) {
    expectRefused(withValue(heavyHaulText(), "layers.bedding_surface", "thickness", "-0.7"),
                  {"bad.toml:", "layers.bedding_surface.thickness", "-0.7", "> 0"});
}

TEST(TrackDescription, RefusesNonPositiveModulus) {
    expectRefused(withValue(heavyHaulText(), "layers.ballast", "youngs_modulus", "0"),
                  {"layers.ballast.youngs_modulus", "> 0"});
}

TEST(TrackDescription, RefusesPoissonRatioOfOneHalf) {
    expectRefused(withValue(heavyHaulText(), "layers.subgrade_body", "poisson_ratio", "0.5"),
                  {"layers.subgrade_body.poisson_ratio", "0.5", "[0, 0.5)"});
}

TEST(TrackDescription, RefusesCrossingSlopes) {
    // Ballast bottom width 3.6 + 2·1.75·0.35 = 4.825 m: a 4.5 m bedding top is inside it.
    expectRefused(withValue(heavyHaulText(), "layers.bedding_surface", "top_width", "4.5"),
                  {"layers.bedding_surface.top_width", "4.5", "slopes cross"});
}

TEST(TrackDescription, RefusesMeshSizeLargerThanALayer) {
    expectRefused(withValue(heavyHaulText(), "mesh", "size_under_track", "0.5"),
                  {"mesh.size_under_track", "0.5", "ballast"});
}

TEST(TrackDescription, RefusesMisspeltKey) {
    // growth is optional, so a misspelling is not caught as "missing" but as unknown.
    expectRefused(withRenamedKey(heavyHaulText(), "mesh", "growth", "grwoth"),
                  {"bad.toml:", "mesh.grwoth", "unknown key", "check its spelling"});
}

TEST(TrackDescription, RefusesLengthThatIsNotWholeBays) {
    expectRefused(withValue(heavyHaulText(), "model", "length", "40.0"),
                  {"model.length", "40", "whole number"});
}

TEST(TrackDescription, RefusesFoundationNarrowerThanEmbankment) {
    expectRefused(withValue(heavyHaulText(), "foundation", "width", "30"),
                  {"foundation.width", "30", "35.1"});
}

namespace {
// The heavy-haul text with its [damping] table's three lines replaced by `lines`.
std::string withDamping(const std::string& lines) {
    std::string t = heavyHaulText();
    const size_t a = t.find("frequency_low = 2.0");
    const size_t b = t.find("damping_ratio = 0.05");
    if (a == std::string::npos || b == std::string::npos) throw std::runtime_error("no [damping] lines");
    return t.replace(a, t.find('\n', b) - a, lines);
}
} // namespace

TEST(TrackDescription, ConstantRatioDampingReplacesRayleigh) {
    const TrackDescription d =
        parseTrackDescription(withDamping("form = \"constant_ratio\"\ndamping_ratio = 0.04"), "c.toml");
    EXPECT_EQ(d.damping.constantRatio, 0.04);
    EXPECT_EQ(d.damping.alpha, 0.0);
    EXPECT_EQ(d.damping.beta, 0.0);
    // The form is part of the model's definition (a different model, a different cache key).
    const TrackDescription rayleigh = parseTrackDescription(heavyHaulText(), "r.toml");
    EXPECT_NE(definitionText(d), definitionText(rayleigh));
    // form = "rayleigh" spelled out is the default form.
    const TrackDescription spelled = parseTrackDescription(
        withDamping("form = \"rayleigh\"\nfrequency_low = 2.0\nfrequency_high = 80.0\ndamping_ratio = 0.05"),
        "s.toml");
    EXPECT_EQ(definitionText(spelled), definitionText(rayleigh));
}

TEST(TrackDescription, RefusesBadDampingForms) {
    expectRefused(withDamping("form = \"hysteretic\"\ndamping_ratio = 0.04"),
                  {"damping.form", "hysteretic", "constant_ratio"});
    expectRefused(withDamping("form = \"constant_ratio\"\ndamping_ratio = 0.04\nfrequency_low = 2.0"),
                  {"damping.frequency_low", "only damping_ratio"});
    expectRefused(withDamping("form = \"constant_ratio\"\ndamping_ratio = 0.0"),
                  {"damping.damping_ratio", "0", "> 0"});
    expectRefused(withDamping("form = \"constant_ratio\""), {"damping.damping_ratio"});
}
