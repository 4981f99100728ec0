// What `trackbed describe vehicle` reports of a vehicle description (bodies and DOF of an
// N-car train, masses, static wheel loads, natural frequencies and car-body modes), computed
// once for the command's text and JSON and for the Python module's describe_vehicle().
// Frequencies: the built Simbody model of one car on the wheel stand-in, linearised about its
// static equilibrium (vehicles/natural_frequencies.h, vehicles/car_body_modes.h).
#pragma once

#include "vehicles/car_body_modes.h"
#include "vehicles/natural_frequencies.h"
#include "vehicles/train_model.h"
#include "vehicles/vehicle_description.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace trackbed {

struct VehicleFacts {
    std::string path; ///< the file, resolved
    vehicles::VehicleDescription vehicle;
    int cars = 1;
    int bodies = 0;         ///< massive bodies: 7 per car
    int simbodyBodies = 0;  ///< Simbody's count, ground and the reference slider included
    int dof = 0;
    std::vector<double> staticWheelLoads; ///< N, front to back, left then right
    vehicles::CarNaturalFrequencies frequencies;
    vehicles::CarBodyModes modes;
    vehicles::TrainOptions options; ///< gravity and stand-in stiffness used
};

/// `fileOrName`: a URDF path or the name of one on the vehicle search path ("wagon-30t");
/// InputError (key FILE) when neither. `amplitude` (m) and `law` as for calcCarBodyModes.
VehicleFacts calcVehicleFacts(const std::string& fileOrName, int cars, double amplitude,
                              vehicles::FrictionLinearisation law);

/// The object `trackbed describe vehicle --json` prints.
nlohmann::json vehicleFactsJson(const VehicleFacts& facts);

} // namespace trackbed
