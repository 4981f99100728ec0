// Loader checks: the shipped files load with the study's Table 1 figures, and broken files
// are refused with a message naming the file, the element and the problem.
#include "vehicles/static_loads.h"
#include "vehicles/vehicle_description.h"
#include "vehicles/consist.h"
#include "vehicles/urdf_expansion.h"
#include "common/input_error.h"
#include "vehicle_files.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>

namespace tv = trackbed::vehicles;
using tv::testing::removeBlock;
using tv::testing::replaceFirst;

namespace {

struct TableRow {
    double axleSpacing, bogieCentres, length, weightPerMetre;
};
// The study's Table 1, docs/reference/study-model.md §3 (the last row is weight per metre in kN/m).
const std::map<std::string, TableRow> kTable1 = {
    {"wagon-23t", {1.83, 9.21, 13.976, 64.51}},
    {"wagon-25t", {1.83, 8.20, 12.000, 81.67}},
    {"wagon-27t", {1.86, 9.21, 13.976, 75.73}},
    {"wagon-30t", {1.86, 9.926, 13.650, 86.15}},
};

// The shipped 25 t wagon as one self-contained document (its shared parts inserted; printed
// by TinyXML, so empty elements end in " />"): broken variants of it are parsed from text.
std::string wagon25() { return tv::expandVehicleFile(std::string(TRACKBED_SOURCE_DIR) + "/vehicles/wagon-25t.urdf").text; }

// Expects parseVehicle to throw an InputError whose message contains every fragment.
void expectRefused(const std::string& text, const std::vector<std::string>& fragments) {
    try {
        tv::parseVehicle(text, "broken.urdf");
        FAIL() << "accepted a broken description";
    } catch (const trackbed::InputError& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find("broken.urdf"), std::string::npos) << message;
        for (const auto& f : fragments) EXPECT_NE(message.find(f), std::string::npos) << "'" << f << "' not in: " << message;
    }
}

} // namespace

TEST(VehicleDescription, ShippedWagonsCarryTable1GeometryAndExactAxleLoad) {
    for (const auto& [name, row] : kTable1) {
        const auto v = tv::loadVehicle(std::string(TRACKBED_SOURCE_DIR) + "/vehicles/" + name + ".urdf");
        EXPECT_EQ(v.name, name);
        // Positions are written to the millimetre or better: 1e-9 m is exact for these.
        EXPECT_NEAR(v.bodies[3].designPosition[0] - v.bodies[4].designPosition[0], row.axleSpacing, 1e-9);
        EXPECT_NEAR(v.bodies[1].designPosition[0] - v.bodies[2].designPosition[0], row.bogieCentres, 1e-9);
        EXPECT_NEAR(v.length, row.length, 1e-9);
        // Total mass is 4 × axle load exactly (masses are written to 0.1 kg; sums of such are
        // exact to 1e-6 kg in double).
        EXPECT_NEAR(v.totalMass(), 4000.0 * v.axleLoadTonnes, 1e-6);
        // Table 1's row is rounded and its authors' g is not stated: 0.3 % covers 9.80–9.81
        // and the rounding (the 23 t row differs by 0.1 %).
        const double weightPerMetre = v.totalMass() * tv::kStandardGravity / v.length / 1000.0;
        EXPECT_NEAR(weightPerMetre, row.weightPerMetre, 0.003 * row.weightPerMetre) << name;
    }
}

TEST(VehicleDescription, LocomotiveIsAMotorCarWithItsOwnParameters) {
    const auto v = tv::loadVehicle(std::string(TRACKBED_SOURCE_DIR) + "/vehicles/locomotive-hxd1-like.urdf");
    EXPECT_EQ(v.type, tv::VehicleType::Motor);
    EXPECT_EQ(v.wheelsets[0].profile, "JM3");
    EXPECT_DOUBLE_EQ(v.wheelsets[0].radius, 0.625);
    EXPECT_EQ(v.suspensions.size(), 12u);
}

TEST(VehicleDescription, StaticWheelLoadsAreHalfTheAxleLoad) {
    for (const auto& file : tv::testing::shippedVehicleFiles()) {
        const auto v = tv::loadVehicle(file);
        const auto loads = tv::calcStaticLoads(v);
        const double expected = v.axleLoadTonnes * 1000.0 * tv::kStandardGravity / 2.0;
        for (const auto& w : loads.wheelLoad)
            for (double p : w) EXPECT_NEAR(p, expected, 1e-3 * expected) << file; // 0.1 %: docs/reference/acceptance-bounds.md §4.1
        double preloadSecondary = 0;
        for (size_t e = 0; e < v.suspensions.size(); ++e)
            if (v.suspensions[e].stage == tv::SuspensionStage::Secondary) preloadSecondary += loads.suspensionPreload[e];
        // The secondary stage carries exactly the car body (round-off only: 1e-9 relative).
        EXPECT_NEAR(preloadSecondary, v.bodies[0].mass * tv::kStandardGravity, 1e-9 * preloadSecondary);
    }
}

TEST(VehicleDescription, RefusesMissingInertial) {
    std::string text = wagon25();
    const auto at = text.find("<link name=\"bogie_front\">");
    const auto a = text.find("<inertial>", at), b = text.find("</inertial>", at);
    text.erase(a, b + 11 - a);
    expectRefused(text, {"bogie_front", "<inertial>", "missing"});
}

TEST(VehicleDescription, RefusesNegativeMass) {
    expectRefused(replaceFirst(wagon25(), "<mass value=\"1516\" />", "<mass value=\"-1516\" />"),
                  {"bogie_front", "<mass>", "-1516", "positive mass"});
}

TEST(VehicleDescription, RefusesNonPositiveDefiniteInertia) {
    expectRefused(replaceFirst(wagon25(), "ixx=\"1124\"", "ixx=\"-5\""), {"bogie_front", "<inertia>", "positive definite"});
    // Positive definite but no real body has it (triangle inequality violated).
    expectRefused(replaceFirst(wagon25(), "izz=\"1474\"", "izz=\"9000\""), {"bogie_front", "<inertia>", "triangle"});
}

TEST(VehicleDescription, RefusesBadJointType) {
    expectRefused(replaceFirst(wagon25(), "type=\"floating\"", "type=\"revolute\""),
                  {"car_body_joint", "type", "revolute", "floating"});
    expectRefused(replaceFirst(wagon25(), "type=\"floating\"", "type=\"flaoting\""), {"car_body_joint", "flaoting"});
}

TEST(VehicleDescription, RefusesMisspeltRailTag) {
    expectRefused(replaceFirst(wagon25(), "<rail:suspension stage=\"secondary\"", "<rail:suspenson stage=\"secondary\""),
                  {"<rail:suspenson>", "unknown element", "rail:suspension"});
    expectRefused(replaceFirst(wagon25(), " kz=\"1.7e+07\"", " kzz=\"1.7e+07\""), {"<rail:suspension>", "kzz", "no such attribute"});
    expectRefused(replaceFirst(wagon25(), "<rail:wheelset link=\"wheelset_2\" radius", "<rail:wheelset link=\"wheelset_2\" radus"),
                  {"radus", "no such attribute"});
}

TEST(VehicleDescription, RefusesMissingRailTag) {
    expectRefused(removeBlock(wagon25(), "<rail:vehicle ", "/>"), {"<robot>", "rail:vehicle"});
    expectRefused(removeBlock(wagon25(), "<rail:wheelset link=\"wheelset_3\"", "/>"), {"3 <rail:wheelset>", "exactly 4"});
    expectRefused(replaceFirst(wagon25(), " cz=\"3000\" />", " />"), {"<rail:suspension>", "cz", "missing"});
}

TEST(VehicleDescription, RefusesInconsistentDeclaredFigures) {
    expectRefused(replaceFirst(wagon25(), "axle_load_t=\"25\"", "axle_load_t=\"27\""), {"axle_load_t", "total"});
    expectRefused(replaceFirst(wagon25(), "bogie_centre_distance=\"8.2\"", "bogie_centre_distance=\"8.3\""),
                  {"bogie_centre_distance"});
}

TEST(VehicleDescription, RefusesUnreadableFile) {
    EXPECT_THROW(tv::loadVehicle("/nonexistent/wagon.urdf"), trackbed::InputError);
}

TEST(Consist, DefaultTrainSpacesCarsByTheirLength) {
    const auto v = tv::loadVehicle(std::string(TRACKBED_SOURCE_DIR) + "/vehicles/wagon-30t.urdf");
    const auto train = tv::uniformConsist(v);
    ASSERT_EQ(train.cars.size(), 8u);
    const auto x = train.carCentreOffsets();
    for (size_t i = 1; i < x.size(); ++i) EXPECT_NEAR(x[i - 1] - x[i], 13.65, 1e-9);
}

TEST(Consist, ReadsATomlFileAndRejectsUnknownKeys) {
    const auto dir = std::filesystem::temp_directory_path() / "trackbed_consist_test";
    std::filesystem::create_directories(dir);
    const std::string vehicles = std::string(TRACKBED_SOURCE_DIR) + "/vehicles/";
    {
        std::ofstream f(dir / "good.toml");
        f << "[[car]]\nvehicle = \"" << vehicles << "locomotive-hxd1-like.urdf\"\ngap_behind = 0.5\n"
          << "[[car]]\nvehicle = \"" << vehicles << "wagon-25t.urdf\"\ncount = 3\n";
    }
    const auto c = tv::loadConsist((dir / "good.toml").string());
    ASSERT_EQ(c.cars.size(), 4u);
    EXPECT_EQ(c.cars[0].vehicle->type, tv::VehicleType::Motor);
    EXPECT_NEAR(c.carCentreOffsets()[1], -(0.5 * (17.6 + 12.0) + 0.5), 1e-9);
    {
        std::ofstream f(dir / "bad.toml");
        f << "[[car]]\nvehicle = \"" << vehicles << "wagon-25t.urdf\"\ncuont = 3\n";
    }
    EXPECT_THROW(tv::loadConsist((dir / "bad.toml").string()), trackbed::InputError);
}

// The XML parser would read past the end of a truncated UTF-8 sequence (fuzz finding:
// fuzz/regressions/fuzz_vehicle_urdf): the text is checked before it is parsed.
TEST(VehicleDescription, RefusesTextThatIsNotUtf8) {
    const std::string text = wagon25();
    // A lead byte with nothing after it at the very end.
    expectRefused(text + "\xd9", {"byte 0xD9", "UTF-8"});
    // A stray continuation byte on line 3, column 2 of a comment.
    const size_t line3 = text.find('\n', text.find('\n') + 1) + 1;
    std::string bad = text;
    bad.insert(line3 + 1, "\x80");
    expectRefused(bad, {"broken.urdf:3", "column 2", "byte 0x80"});
    // An overlong encoding of '/' and a NUL byte.
    expectRefused(replaceFirst(text, "<robot", "<robot \xc0\xaf"), {"byte 0xC0"});
    expectRefused(replaceFirst(text, "<robot", std::string("<robot \0", 8)), {"byte 0x00", "NUL"});
}

TEST(VehicleDescription, AcceptsUtf8InComments) {
    // Two-, three- and four-byte sequences (é, €, 𝜎) in a comment are ordinary text.
    const std::string text = replaceFirst(wagon25(), "<robot", "<!-- \xc3\xa9 \xe2\x82\xac \xf0\x9d\x9c\x8e -->\n<robot");
    EXPECT_NO_THROW(tv::parseVehicle(text, "commented.urdf"));
}
