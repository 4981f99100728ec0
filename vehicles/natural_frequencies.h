// Natural frequencies of one car from its Simbody model: the undamped linearisation about the
// design configuration (the static equilibrium), M ü + K q = 0, with K from central finite
// differences of the Simbody accelerations (K = −M ∂u̇/∂x at u = 0, x the configuration moved
// along each mobility through q = q0 + h·N·e_j) and M from Simbody's mass matrix. The
// generalised eigenproblem K v = ω² M v is solved with Eigen. Modes are named by where their
// kinetic energy lies: car-body bounce (most in the car body's z), car-body pitch (its pitch),
// bogie bounce (both bogies' z, in phase), bogie pitch (the bogies' pitch).
//
// The car stands on the wheel stand-in of TrainOptions (its stiffness and gravity are used).
#pragma once

#include "vehicles/train_model.h"
#include "vehicles/vehicle_description.h"

#include <vector>

namespace trackbed::vehicles {

struct CarNaturalFrequencies {
    double carBodyBounce = 0, carBodyPitch = 0, bogieBounce = 0, bogiePitch = 0; ///< Hz
    std::vector<double> all; ///< every mode's frequency (Hz), ascending
};

CarNaturalFrequencies calcNaturalFrequencies(const VehicleDescription& vehicle,
                                             const TrainOptions& options = TrainOptions());

} // namespace trackbed::vehicles
