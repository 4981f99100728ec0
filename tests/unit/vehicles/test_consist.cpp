// Consists: the consist file reader (a locomotive ahead of wagons, vehicle files relative to
// the consist file, every bad entry refused with its file, line, key and value) and the static
// wheels of a consist (rail, distance behind the leading wheelset, load) against hand
// calculations from the URDF values.
#include "vehicles/consist.h"
#include "vehicles/static_loads.h"
#include "vehicles/urdf_expansion.h"
#include "common/input_error.h"
#include "vehicle_files.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;
namespace tv = trackbed::vehicles;
using tv::testing::readFile;
using tv::testing::replaceFirst;

namespace {

const std::string kVehicles = std::string(TRACKBED_SOURCE_DIR) + "/vehicles/";
constexpr double g = tv::kStandardGravity;

std::shared_ptr<const tv::VehicleDescription> shared(const tv::VehicleDescription& v) {
    return std::make_shared<const tv::VehicleDescription>(v);
}

class Scratch {
public:
    explicit Scratch(const std::string& name) : dir_(fs::temp_directory_path() / ("trackbed_consist_" + name)) {
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    ~Scratch() { fs::remove_all(dir_); }
    std::string write(const std::string& name, const std::string& text) const {
        const fs::path p = dir_ / name;
        fs::create_directories(p.parent_path());
        std::ofstream(p) << text;
        return p.string();
    }

private:
    fs::path dir_;
};

void expectRefused(const std::string& consist, const std::vector<std::string>& fragments) {
    try {
        tv::loadConsist(consist);
        ADD_FAILURE() << consist << ": accepted";
    } catch (const trackbed::InputError& e) {
        const std::string m = e.what();
        for (const auto& f : fragments) EXPECT_NE(m.find(f), std::string::npos) << "'" << f << "' not in: " << m;
    }
}

} // namespace

TEST(Consist, ExampleFileIsALocomotiveAheadOfFourWagons) {
    const auto c = tv::loadConsist(kVehicles + "consists/loco-plus-wagons-30t.toml");
    ASSERT_EQ(c.cars.size(), 6u);
    for (int i = 0; i < 2; ++i) {
        EXPECT_EQ(c.cars[i].vehicle->type, tv::VehicleType::Motor);
        EXPECT_EQ(c.cars[i].vehicle->name, "locomotive-hxd1-like");
    }
    for (int i = 2; i < 6; ++i) {
        EXPECT_EQ(c.cars[i].vehicle->type, tv::VehicleType::Trailer);
        EXPECT_EQ(c.cars[i].vehicle->name, "wagon-30t");
    }
    // Each file is read once and shared by its cars.
    EXPECT_EQ(c.cars[0].vehicle, c.cars[1].vehicle);
    EXPECT_EQ(c.cars[2].vehicle, c.cars[5].vehicle);
    // Centres (length_i + length_i+1) / 2 apart: 17.6 m sections, 13.65 m wagons (1e-9 m: sums
    // of a few exactly written lengths).
    const std::vector<double> expected = {0, -17.6, -33.225, -46.875, -60.525, -74.175};
    const auto x = c.carCentreOffsets();
    for (size_t i = 0; i < x.size(); ++i) EXPECT_NEAR(x[i], expected[i], 1e-9) << i;
}

TEST(Consist, VehicleFilesAreRelativeToTheConsistFile) {
    Scratch s("relative");
    s.write("v/wagon.urdf", readFile(std::string(TRACKBED_SOURCE_DIR) + "/tests/data/vehicles-legacy/wagon-25t.urdf"));
    const std::string file = s.write("a/train.toml", "[[car]]\nvehicle = \"../v/wagon.urdf\"\ncount = 3\ngap_behind = 0.5\n");
    const auto c = tv::loadConsist(file);
    ASSERT_EQ(c.cars.size(), 3u);
    EXPECT_EQ(c.cars[2].vehicle->name, "wagon-25t");
    EXPECT_NEAR(c.carCentreOffsets()[2], -2 * (12.0 + 0.5), 1e-9);
}

// One car, the shipped 30 t wagon: wheelsets at x = 5.893, 4.033, -4.033, -5.893 m (its
// joint origins), so 0, 1.86, 9.926, 11.786 m behind the first; by statics from the top, each
// wheel carries (wheelset + (bogie + car body / 2) / 2) / 2 of the masses (1145, 1516, 112388 kg).
TEST(StaticWheels, OneCarByHand) {
    const auto v = tv::loadVehicle(kVehicles + "wagon-30t.urdf");
    const auto wheels = tv::calcStaticWheels(tv::uniformConsist(v, 1));
    ASSERT_EQ(wheels.size(), 8u);
    const double distance[4] = {0.0, 5.893 - 4.033, 5.893 + 4.033, 5.893 + 5.893};
    const double load = (1145 + (1516 + 112388 / 2.0) / 2) / 2 * g;
    for (int i = 0; i < 8; ++i) {
        const auto& w = wheels[i];
        EXPECT_EQ(w.car, 0);
        EXPECT_EQ(w.wheelset, i / 2);
        EXPECT_EQ(w.rail, i % 2);
        EXPECT_NEAR(w.distanceBehindLead, distance[i / 2], 1e-12); // round-off of one subtraction
        EXPECT_NEAR(w.load, load, 1e-9 * load);                    // round-off of the 3x3 solves
    }
    EXPECT_NEAR(load, 147150.0, 1e-9); // the hand figures are the axle load's half: 30 t x g / 2
}

// The load split is not always equal: the car body's centre of mass 0.5 m ahead of the car's
// centre loads the front bogie by the lever rule, (b + e) / 2b of the car body (b = 4.963 m).
TEST(StaticWheels, CarBodyOffCentreLoadsTheNearerBogieByTheLeverRule) {
    std::string text = tv::expandVehicleFile(kVehicles + "wagon-30t.urdf").text;
    const auto body = text.find("<link name=\"car_body\">");
    const std::string centred = "<origin xyz=\"0 0 0\" />";
    const auto origin = text.find(centred, body);
    ASSERT_NE(origin, std::string::npos);
    text.replace(origin, centred.size(), "<origin xyz=\"0.5 0 0\" />");
    const auto wheels = tv::calcStaticWheels(tv::uniformConsist(tv::parseVehicle(text, "shifted.urdf"), 1));
    const double b = 4.963, e = 0.5;
    const double front = (1145 + (1516 + 112388 * (b + e) / (2 * b)) / 2) / 2 * g;
    const double rear = (1145 + (1516 + 112388 * (b - e) / (2 * b)) / 2) / 2 * g;
    for (int i = 0; i < 8; ++i) {
        const double expected = i < 4 ? front : rear;
        EXPECT_NEAR(wheels[i].load, expected, 1e-9 * expected) << i; // round-off of the 3x3 solves
    }
    EXPECT_GT(front - rear, 10e3); // the case differs from the equal split by far more than round-off
}

// Across cars: a locomotive section (wheelsets at +-5.9, +-3.1 m, 17.6 m long) then a 30 t
// wagon, whose centre is (17.6 + 13.65) / 2 = 15.625 m behind.
TEST(StaticWheels, DistancesRunAcrossCarsFromTheLeadingWheelset) {
    tv::Consist c;
    c.cars.push_back({shared(tv::loadVehicle(kVehicles + "locomotive-hxd1-like.urdf")), 0.0});
    c.cars.push_back({shared(tv::loadVehicle(kVehicles + "wagon-30t.urdf")), 0.0});
    const auto wheels = tv::calcStaticWheels(c);
    ASSERT_EQ(wheels.size(), 16u);
    const double expected[8] = {0, 2.8, 9.0, 11.8, 5.9 + 15.625 - 5.893, 5.9 + 15.625 - 4.033, 5.9 + 15.625 + 4.033,
                                5.9 + 15.625 + 5.893};
    for (int i = 0; i < 16; ++i) {
        EXPECT_EQ(wheels[i].car, i / 8);
        EXPECT_NEAR(wheels[i].distanceBehindLead, expected[i / 2], 1e-12) << i; // round-off of a few sums
    }
    // Locomotive: (3239 + (20563 + 45918 / 2) / 2) / 2 = 12500 kg per wheel, 25 t / 2.
    const double loco = (3239 + (20563 + 45918 / 2.0) / 2) / 2 * g;
    for (int i = 0; i < 8; ++i) EXPECT_NEAR(wheels[i].load, loco, 1e-9 * loco);
    for (int i = 8; i < 16; ++i) EXPECT_NEAR(wheels[i].load, 15000 * g, 1e-9 * 15000 * g);
    EXPECT_TRUE(tv::calcStaticWheels(tv::Consist{}).empty());
}

TEST(Consist, RefusesBadEntriesNamingFileLineAndKey) {
    Scratch s("errors");
    const std::string wagon = kVehicles + "wagon-30t.urdf";
    auto consist = [&](const std::string& name, const std::string& text) { return s.write(name, text); };
    const std::string missing = consist("missing.toml", "[[car]]\nvehicle = \"wagn-30t.urdf\"\n");
    expectRefused(missing, {missing + ":2", "car[0].vehicle", "\"wagn-30t.urdf\"", "a vehicle description file",
                            "no file " + (fs::path(missing).parent_path() / "wagn-30t.urdf").string()});
    const std::string empty = consist("empty.toml", "[[car]]\nvehicle = \"\"\n");
    expectRefused(empty, {empty + ":2", "car[0].vehicle", "\"\"", "the path of a vehicle description"});
    const std::string zero = consist("zero.toml", "[[car]]\nvehicle = \"" + wagon + "\"\n\ncount = 0\n");
    expectRefused(zero, {zero + ":4", "car[0].count = 0", "an integer in [1, 1000]"});
    const std::string half = consist("half.toml", "[[car]]\nvehicle = \"" + wagon + "\"\ncount = 2.5\n");
    expectRefused(half, {half + ":3", "car[0].count = 2.5", "an integer"});
    const std::string gap = consist("gap.toml", "[[car]]\nvehicle = \"" + wagon + "\"\n[[car]]\nvehicle = \"" + wagon +
                                                    "\"\ngap_behind = -1\n");
    expectRefused(gap, {gap + ":5", "car[1].gap_behind = -1"});
    const std::string typo = consist("typo.toml", "[[car]]\nvehicle = \"" + wagon + "\"\ncuont = 3\n");
    expectRefused(typo, {typo + ":3", "car[0].cuont", "(unknown key)", "check its spelling"});
    const std::string top = consist("top.toml", "name = \"train\"\n[[car]]\nvehicle = \"" + wagon + "\"\n");
    expectRefused(top, {top + ":1", "name", "(unknown key)"});
    const std::string none = consist("none.toml", "# no cars\n");
    expectRefused(none, {none, "car = (missing)", "at least one [[car]] table"});
    const std::string scalar = consist("scalar.toml", "car = 3\n");
    expectRefused(scalar, {scalar + ":1", "car = 3", "an array of tables [[car]]"});
    const std::string many = consist("many.toml", "[[car]]\nvehicle = \"" + wagon + "\"\ncount = 600\n[[car]]\nvehicle = \"" +
                                                      wagon + "\"\ncount = 600\n");
    expectRefused(many, {many + ":6", "car[1].count = 600", "at most 1000 cars in the consist (600 before this table)"});
}

// An error inside a vehicle file: that file's own message, then the consist entry naming it.
TEST(Consist, VehicleErrorsSayWhichEntryNamedTheFile) {
    Scratch s("vehicle_error");
    const std::string legacy = readFile(std::string(TRACKBED_SOURCE_DIR) + "/tests/data/vehicles-legacy/wagon-30t.urdf");
    const std::string bad = s.write("bad.urdf", replaceFirst(legacy, "type=\"trailer\"", "type=\"tender\""));
    const std::string file = s.write("train.toml", "[[car]]\nvehicle = \"" + bad + "\"\n[[car]]\nvehicle = \"bad.urdf\"\n");
    expectRefused(file, {bad + ":18", "type = tender", "trailer or motor", "(the vehicle of " + file + ":2 car[0].vehicle)"});
}
