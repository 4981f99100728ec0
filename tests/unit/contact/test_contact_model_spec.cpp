// The [contact] table of a track description (contact/contact_model_spec.h): its defaults are
// the constants the couplings used before the table existed, every key reaches the spec,
// profile paths are taken from the track file's folder, every bad value is refused naming
// the file, line, key and value, and G follows the chosen source.
#include "contact/contact_model_spec.h"

#include "common/input_error.h"
#include "contact/hertz_contact.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

using namespace trackbed;
using namespace trackbed::contact;

namespace {

const std::string kSource = TRACKBED_SOURCE_DIR;
/// A track file name in tracks/: relative profile paths are taken from its folder.
const std::string kTrackName = kSource + "/tracks/t.toml";

ContactModelSpec readTable(const std::string& body, const std::string& name = kTrackName) {
    TomlTable root = TomlTable::parseString("[contact]\n" + body, name);
    TomlTable t = root.table("contact");
    return readContactModelSpec(t);
}

std::string refusal(const std::string& body) {
    try {
        readTable(body);
    } catch (const InputError& e) {
        return e.what();
    }
    return "accepted";
}

const std::string kProfiles = "geometry = \"profiles\"\n"
                              "wheel_profile = \"../contact/profiles/lm_worn_wheel.csv\"\n"
                              "rail_profile = \"../contact/profiles/chn60_rail.csv\"\n";

} // namespace

// The former constants (track_subgrade_coupling.cpp, wheelset_creep.h before the table):
// compared with == because the default results must be bit-identical, not close.
TEST(ContactModelSpec, DefaultsAreTheFormerConstants) {
    const ContactModelSpec s = readTable("");
    EXPECT_EQ(s.contactConstant, ContactConstantSource::ZhaiWorn);
    EXPECT_EQ(s.youngModulus, 2.06e11);
    EXPECT_EQ(s.poissonRatio, 0.3);
    EXPECT_EQ(s.creepPoissonRatio, 0.25);
    EXPECT_EQ(s.shearModulus, 8.24e10);
    EXPECT_FALSE(s.saturation.enabled);
    EXPECT_EQ(s.creepMinSpeed, 20.0 / 3.6);
    EXPECT_EQ(s.geometry, TreadGeometry::EquivalentCone);
    EXPECT_EQ(s.conicity, 0.05);
    EXPECT_EQ(s.railCrownRadius, 0.30);
    EXPECT_EQ(s.derailmentLateral, 0.03);
    EXPECT_EQ(s.maxLossOfContact, 0.05);
    // A file without the table, and the shipped track that writes the defaults out.
    const ContactModelSpec none = readTrackContactModel(kSource + "/tests/unit/reduction/reduction-test-track.toml");
    EXPECT_EQ(none.conicity, s.conicity);
    EXPECT_EQ(none.creepMinSpeed, s.creepMinSpeed);
    const ContactModelSpec shipped = readTrackContactModel(kSource + "/tracks/heavy-haul.toml");
    EXPECT_EQ(shipped.shearModulus, s.shearModulus);
    EXPECT_EQ(shipped.creepMinSpeed, s.creepMinSpeed);
    EXPECT_EQ(shipped.conicity, s.conicity);
    EXPECT_EQ(shipped.railCrownRadius, s.railCrownRadius);
    EXPECT_EQ(shipped.derailmentLateral, s.derailmentLateral);
    EXPECT_EQ(shipped.maxLossOfContact, s.maxLossOfContact);
    EXPECT_EQ(shipped.contactConstant, s.contactConstant);
}

TEST(ContactModelSpec, EveryKeyReachesTheSpec) {
    const ContactModelSpec s = readTable("contact_constant = \"zhai_conical\"\n"
                                         "youngs_modulus = 2.1e11\npoisson_ratio = 0.28\n"
                                         "creep_poisson_ratio = 0.3\nsaturation = true\nfriction = 0.4\n"
                                         "creep_min_speed_kmh = 36\nconicity = 0.1\n"
                                         "rail_crown_radius = 0.5\n"
                                         "derailment_lateral_displacement = 0.02\n"
                                         "max_loss_of_contact_time = 0.01\n");
    EXPECT_EQ(s.contactConstant, ContactConstantSource::ZhaiConical);
    EXPECT_EQ(s.youngModulus, 2.1e11);
    EXPECT_EQ(s.poissonRatio, 0.28);
    EXPECT_EQ(s.creepPoissonRatio, 0.3);
    // no shear_modulus given: E/(2(1 + ν_creep)) of the values given; relative 1e-15 is round-off
    EXPECT_NEAR(s.shearModulus, 2.1e11 / 2.6, 1e-15 * 2.1e11);
    EXPECT_TRUE(s.saturation.enabled);
    EXPECT_EQ(s.saturation.friction, 0.4);
    EXPECT_NEAR(s.creepMinSpeed, 10.0, 1e-14); // 36 km/h
    EXPECT_EQ(s.conicity, 0.1);
    EXPECT_EQ(s.railCrownRadius, 0.5);
    EXPECT_EQ(s.derailmentLateral, 0.02);
    EXPECT_EQ(s.maxLossOfContact, 0.01);
    EXPECT_EQ(readTable("shear_modulus = 8e10\n").shearModulus, 8e10);
    EXPECT_EQ(readTable("contact_constant = \"hertz_ellipse\"\n").contactConstant,
              ContactConstantSource::HertzEllipse);

    const ContactModelSpec p = readTable(kProfiles + "rail_cant = 0.05\n");
    EXPECT_EQ(p.geometry, TreadGeometry::Profiles);
    ASSERT_TRUE(p.wheelProfile && p.railProfile);
    EXPECT_EQ(p.wheelProfile->name(), kSource + "/tracks/../contact/profiles/lm_worn_wheel.csv");
    EXPECT_EQ(p.railProfile->name(), kSource + "/tracks/../contact/profiles/chn60_rail.csv");
    EXPECT_EQ(p.railCant, 0.05);
    EXPECT_EQ(readTable(kProfiles).railCant, 1.0 / 40.0);
    EXPECT_NE(describeTreadGeometry(p).find("lm_worn_wheel.csv on chn60_rail.csv"), std::string::npos)
        << describeTreadGeometry(p);
}

TEST(ContactModelSpec, EveryBadValueIsRefusedNamingFileLineKeyAndValue) {
    struct Row {
        std::string body;
        std::vector<std::string> fragments;
    };
    const std::string f = kTrackName + ":";
    const std::vector<Row> rows = {
        {"contact_constant = \"zhai\"\n", {f + "2: contact.contact_constant = \"zhai\"", "one of"}},
        {"youngs_modulus = 206\n", {f + "2: contact.youngs_modulus = 206", "[2e+10, 2e+12]"}},
        {"poisson_ratio = 0.5\n", {"contact.poisson_ratio = 0.5", "[0, 0.5)"}},
        {"creep_poisson_ratio = -0.1\n", {"contact.creep_poisson_ratio = -0.1", "[0, 0.5]"}},
        {"shear_modulus = 82.4\n", {"contact.shear_modulus = 82.4", "[1e+10, 1e+12]"}},
        {"saturation = 1\n", {"contact.saturation = 1", "true or false"}},
        {"friction = 0\n", {"contact.friction = 0", "(0, 2]"}},
        {"creep_min_speed_kmh = -5\n", {"contact.creep_min_speed_kmh = -5", "[0, 500]"}},
        {"creep_min_speed_kmh = \"20\"\n", {"contact.creep_min_speed_kmh = \"20\"", "a number"}},
        {"geometry = \"cone\"\n", {"contact.geometry = \"cone\"", "\"equivalent_cone\", \"profiles\""}},
        {"conicity = -0.05\n", {"contact.conicity = -0.05", "[0, 0.5]"}},
        {"rail_crown_radius = 300\n", {"contact.rail_crown_radius = 300", "[0.05, 5]"}},
        {"derailment_lateral_displacement = 0\n", {"contact.derailment_lateral_displacement = 0", "(0, 0.1]"}},
        {"derailment_lateral_displacement = 30\n", {"contact.derailment_lateral_displacement = 30"}},
        {"max_loss_of_contact_time = -1\n", {"contact.max_loss_of_contact_time = -1", "(0, 10]"}},
        {"frction = 0.3\n", {"contact.frction", "(unknown key)"}},
        // Keys of the other geometry are refused, not ignored.
        {"wheel_profile = \"x.csv\"\n", {"contact.wheel_profile", "with geometry = \"equivalent_cone\""}},
        {"rail_cant = 0.025\n", {"contact.rail_cant", "with geometry = \"equivalent_cone\""}},
        {kProfiles + "conicity = 0.05\n", {"contact.conicity", "with geometry = \"profiles\""}},
        {kProfiles + "rail_crown_radius = 0.3\n", {"contact.rail_crown_radius", "with geometry = \"profiles\""}},
        {kProfiles + "rail_cant = 0.2\n", {"contact.rail_cant = 0.2", "[0, 0.1]"}},
        // Profiles: missing, not found (relative to the track's folder), a rail file as wheel.
        {"geometry = \"profiles\"\n", {"contact.wheel_profile = (missing)"}},
        {"geometry = \"profiles\"\nwheel_profile = \"lm_worn_wheel.csv\"\n",
         {"contact.wheel_profile = \"lm_worn_wheel.csv\"", "a readable wheel profile file",
          "relative path is taken from the folder of " + kTrackName}},
        {"geometry = \"profiles\"\nwheel_profile = \"../contact/profiles/chn60_rail.csv\"\n",
         {"chn60_rail.csv:", "header", "y_m,dr_m"}},
    };
    for (size_t i = 0; i < rows.size(); ++i) {
        const std::string m = refusal(rows[i].body);
        for (const auto& piece : rows[i].fragments)
            EXPECT_NE(m.find(piece), std::string::npos) << "row " << i << ": '" << piece << "' not in: " << m;
    }
}

TEST(ContactModelSpec, ContactConstantFollowsItsSource) {
    const double r = 0.42;
    const ContactModelSpec worn = readTable("");
    const ContactCurvatures cone = equivalentConeCurvatures(worn, r);
    EXPECT_EQ(contactConstantOf(worn, r, cone), zhaiContactConstant(r, TreadType::Worn));
    EXPECT_EQ(contactConstantOf(readTable("contact_constant = \"zhai_conical\"\n"), r, cone),
              zhaiContactConstant(r, TreadType::Conical));
    // A cylinder (conicity 0) of 0.42 m on an R300 crown, E = 2.06e11, ν = 0.3: G = 4.975e-8
    // (docs/reference/contact-tables.md §1.4, four digits: 2e-4 relative).
    const ContactModelSpec cylinder = readTable("contact_constant = \"hertz_ellipse\"\nconicity = 0\n");
    EXPECT_NEAR(contactConstantOf(cylinder, r, equivalentConeCurvatures(cylinder, r)), 4.975e-8, 2e-4 * 4.975e-8);
    // The R500 crown of the same table: 4.574e-8.
    const ContactModelSpec r500 =
        readTable("contact_constant = \"hertz_ellipse\"\nconicity = 0\nrail_crown_radius = 0.5\n");
    EXPECT_NEAR(contactConstantOf(r500, r, equivalentConeCurvatures(r500, r)), 4.574e-8, 2e-4 * 4.574e-8);
}

// The centred wheelset's curvatures from profiles: a 1:20 cone on the R300 crown of the
// 60 kg/m rail has a straight generator and the crown's curvature, as the equivalent cone.
TEST(ContactModelSpec, CentredCurvaturesFromProfiles) {
    const ContactModelSpec s = readTable("geometry = \"profiles\"\n"
                                         "wheel_profile = \"../contact/profiles/conical_1_20_wheel.csv\"\n"
                                         "rail_profile = \"../contact/profiles/chn60_rail.csv\"\n");
    const ContactCurvatures k = centredCurvatures(s, 0.42, 0.7465, 0.7525);
    // Tolerances as tests/unit/contact/test_contact_geometry.cpp: 1e-3 1/m on the straight
    // cone, the spline's 1 % on the crown arc; the rolling radius moves by the cone's
    // 0.05 × (contact offset, a few mm): 1e-3 relative.
    EXPECT_NEAR(k.wheelLateral, 0.0, 1e-3);
    EXPECT_NEAR(k.railLateral, 1 / 0.3, 0.01 / 0.3);
    EXPECT_NEAR(k.wheelRolling, std::cos(std::atan(0.05)) / 0.42, 1e-3 / 0.42);
    EXPECT_EQ(k.railRolling, 0.0);
}
