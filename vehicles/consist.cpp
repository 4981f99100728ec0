#include "vehicles/consist.h"

#include "common/input_error.h"
#include "common/toml_input.h"

#include <filesystem>
#include <map>

namespace trackbed::vehicles {

std::vector<double> Consist::carCentreOffsets() const {
    std::vector<double> x;
    double at = 0.0;
    for (size_t i = 0; i < cars.size(); ++i) {
        if (i > 0) at -= 0.5 * (cars[i - 1].vehicle->length + cars[i].vehicle->length) + cars[i - 1].gapBehind;
        x.push_back(at);
    }
    return x;
}

Consist uniformConsist(const VehicleDescription& vehicle, int cars) {
    if (cars < 1)
        throw InputError(InputLocation{"command line", 0, "cars"}, std::to_string(cars), "at least 1");
    auto shared = std::make_shared<const VehicleDescription>(vehicle);
    Consist c;
    c.cars.assign(static_cast<size_t>(cars), ConsistCar{shared, 0.0});
    return c;
}

Consist loadConsist(const std::string& path) {
    namespace fs = std::filesystem;
    TomlTable root = TomlTable::parseFile(path);
    if (!root.has("car"))
        root.fail("car", "(missing)", "at least one [[car]] table with vehicle = \"FILE.urdf\"");
    const fs::path folder = fs::path(path).parent_path();
    std::map<std::string, std::shared_ptr<const VehicleDescription>> loaded;
    Consist c;
    for (TomlTable car : root.tables("car")) {
        const std::string file = car.string("vehicle");
        const long count = car.integer("count", 1, 1, kMaxConsistCars);
        const double gap = car.number("gap_behind", 0.0, Range::closed(0.0, 10.0));
        car.finish();
        const InputLocation named = car.locationOf("vehicle");
        if (file.empty()) car.fail("vehicle", "\"\"", "the path of a vehicle description (.urdf), relative to this file");
        fs::path p(file);
        if (p.is_relative()) p = (folder / p).lexically_normal();
        std::error_code error;
        if (!fs::is_regular_file(p, error))
            car.fail("vehicle", "\"" + file + "\"",
                     "a vehicle description file, relative to the consist file's folder (no file " + p.string() + ")");
        if (static_cast<long>(c.cars.size()) + count > kMaxConsistCars)
            car.fail("count", std::to_string(count),
                     "at most " + std::to_string(kMaxConsistCars) + " cars in the consist (" +
                         std::to_string(c.cars.size()) + " before this table)");
        auto& vehicle = loaded[p.string()];
        if (!vehicle) {
            try {
                vehicle = std::make_shared<const VehicleDescription>(loadVehicle(p.string()));
            } catch (const InputError& e) {
                throw InputError(std::string(e.what()) + " (the vehicle of " + named.file + ":" +
                                 std::to_string(named.line) + " " + named.key + ")");
            }
        }
        for (long i = 0; i < count; ++i) c.cars.push_back(ConsistCar{vehicle, gap});
    }
    root.finish();
    if (c.cars.empty())
        throw InputError(InputLocation{path, 0, "car"}, "(no [[car]] tables)", "at least one car");
    return c;
}

} // namespace trackbed::vehicles
