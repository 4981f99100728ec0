// Consist: a train as an ordered list of cars, front to back, each a vehicle description,
// with the gap between the coupler faces of neighbouring cars (0 when the description's
// `length` is measured over the coupler knuckles, as Table 1's "full length of car" is).
//
// Positions: along the track (x forward). The centre of car i+1 is
// (length_i + length_{i+1}) / 2 + gap_i behind the centre of car i.
//
// Consist file (TOML, read through common/toml_input.h; docs/vehicles.md, "Consist file"),
// one [[car]] table per group of identical cars, front to back:
//   [[car]]
//   vehicle = "../wagon-30t.urdf" # relative to the consist file's folder, or absolute
//   count = 8                    # optional, default 1: this many identical cars (1..1000)
//   gap_behind = 0.0             # optional (m, 0..10), default 0: gap behind each of them
// At most kMaxConsistCars cars in all; unknown keys are errors.
#pragma once

#include "vehicles/vehicle_description.h"

#include <memory>
#include <string>
#include <vector>

namespace trackbed::vehicles {

struct ConsistCar {
    std::shared_ptr<const VehicleDescription> vehicle;
    double gapBehind = 0.0; ///< coupler gap to the next car (m); unused for the last car
};

struct Consist {
    std::vector<ConsistCar> cars;
    /// Car-centre x of every car relative to the centre of the first car (0, negative behind).
    std::vector<double> carCentreOffsets() const;
    int wheelsetCount() const { return 4 * static_cast<int>(cars.size()); }
};

/// Cars in one consist file (38 DOF each: 1000 cars are 38 000 DOF, beyond any run).
constexpr int kMaxConsistCars = 1000;

/// The study's train: `cars` identical cars of one description (default 8), no gaps.
Consist uniformConsist(const VehicleDescription& vehicle, int cars = 8);

/// Reads a consist file; each vehicle file is loaded once and shared by its cars. Throws
/// InputError naming the consist file, line and key (`car[1].count`), or, for an error inside
/// a vehicle file, that file's message followed by the consist entry that named it.
Consist loadConsist(const std::string& path);

} // namespace trackbed::vehicles
