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
    TomlTable root = TomlTable::parseFile(path);
    const std::filesystem::path folder = std::filesystem::path(path).parent_path();
    std::map<std::string, std::shared_ptr<const VehicleDescription>> loaded;
    Consist c;
    for (TomlTable car : root.tables("car")) {
        std::string file = car.string("vehicle");
        std::filesystem::path p(file);
        if (p.is_relative()) p = folder / p;
        auto& vehicle = loaded[p.string()];
        if (!vehicle) vehicle = std::make_shared<const VehicleDescription>(loadVehicle(p.string()));
        const long count = car.integer("count", 1, 1, 1000);
        const double gap = car.number("gap_behind", 0.0, Range::closed(0.0, 10.0));
        car.finish();
        for (long i = 0; i < count; ++i) c.cars.push_back(ConsistCar{vehicle, gap});
    }
    root.finish();
    if (c.cars.empty())
        throw InputError(InputLocation{path, 0, "car"}, "(no [[car]] tables)", "at least one car");
    return c;
}

} // namespace trackbed::vehicles
