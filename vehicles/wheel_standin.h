// WheelStandIn: a linear vertical spring–damper under each wheel, standing in for the
// wheel–rail contact and the track so the train can be simulated alone. It is the seam where
// the coupled contact force element plugs in: a run that has contact builds the train with
// TrainOptions::standInSupport = false and adds its own force at the same contact stations.
//
// Frame: track (Ground) frame, z up. For each wheel, z is the Ground height of its nominal
// contact station (the wheel's lowest point, 0 in the design configuration) and the force,
// applied at that station along +z, is
//     F = W − k·z − c·ż,
// W the wheel's static load: the design configuration is the equilibrium. Linear: it pulls
// as well as pushes (no loss of contact); the real contact force does not.
#pragma once

#include <SimTKsimbody.h>

#include <vector>

namespace trackbed::vehicles {

struct TrainModel;

struct StandInWheel {
    SimTK::MobilizedBody wheelset;
    SimTK::Vec3 station;   ///< nominal contact point in the wheelset frame (m)
    double staticLoad = 0; ///< W (N)
};

class WheelStandIn : public SimTK::Force::Custom::Implementation {
public:
    WheelStandIn(std::vector<StandInWheel> wheels, double stiffness, double damping)
        : wheels_(std::move(wheels)), stiffness_(stiffness), damping_(damping) {}

    void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                   SimTK::Vector_<SimTK::Vec3>& particleForces, SimTK::Vector& mobilityForces) const override;
    SimTK::Real calcPotentialEnergy(const SimTK::State& state) const override;
    bool dependsOnlyOnPositions() const override { return false; }

    /// Vertical force on each wheel (N), order of construction (front to back, left then right).
    std::vector<double> calcWheelForces(const SimTK::State& state) const;
    double getStiffness() const { return stiffness_; }

private:
    std::vector<StandInWheel> wheels_;
    double stiffness_, damping_;
};

/// The stand-in force on every wheel of a train built with it (front to back, left then right,
/// N, up); the state must be realized to Velocity.
std::vector<double> calcStandInWheelForces(const TrainModel& train, const SimTK::State& state);

/// Adds a stand-in under every wheel of `train` (front to back, left then right) and returns
/// the force's index. `stiffness` N/m and `damping` N·s/m per wheel.
SimTK::ForceIndex addWheelStandIn(SimTK::GeneralForceSubsystem& forces, const TrainModel& train,
                                  double stiffness, double damping);

} // namespace trackbed::vehicles
