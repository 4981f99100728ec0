// Consist: a train as an ordered list of cars, front to back, each a vehicle description,
// with the gap between the coupler faces of neighbouring cars (0 when the description's
// `length` is measured over the coupler knuckles, as Table 1's "full length of car" is).
//
// Positions: along the track (x forward). The centre of car i+1 is
// (length_i + length_{i+1}) / 2 + gap_i behind the centre of car i.
//
// Consist file (TOML, read through common/toml_input.h):
//   [[car]]
//   vehicle = "wagon-30t.urdf"   # relative to the consist file's folder, or absolute
//   count = 8                    # optional, default 1: this many identical cars
//   gap_behind = 0.0             # optional (m), default 0: gap to the next car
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

/// The study's train: `cars` identical cars of one description (default 8), no gaps.
Consist uniformConsist(const VehicleDescription& vehicle, int cars = 8);

/// Reads a consist file; vehicle files are loaded once each. Throws InputError.
Consist loadConsist(const std::string& path);

} // namespace trackbed::vehicles
