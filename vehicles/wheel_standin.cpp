#include "vehicles/wheel_standin.h"

#include "vehicles/train_model.h"

namespace trackbed::vehicles {

void WheelStandIn::calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                             SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const {
    for (const auto& w : wheels_) {
        const double z = w.wheelset.findStationLocationInGround(state, w.station)[2];
        const double vz = w.wheelset.findStationVelocityInGround(state, w.station)[2];
        w.wheelset.applyForceToBodyPoint(state, w.station, SimTK::Vec3(0, 0, w.staticLoad - stiffness_ * z - damping_ * vz),
                                         bodyForces);
    }
}

SimTK::Real WheelStandIn::calcPotentialEnergy(const SimTK::State& state) const {
    SimTK::Real energy = 0;
    for (const auto& w : wheels_) {
        const double z = w.wheelset.findStationLocationInGround(state, w.station)[2];
        energy += 0.5 * stiffness_ * z * z - w.staticLoad * z;
    }
    return energy;
}

std::vector<double> WheelStandIn::calcWheelForces(const SimTK::State& state) const {
    std::vector<double> f;
    for (const auto& w : wheels_) {
        const double z = w.wheelset.findStationLocationInGround(state, w.station)[2];
        const double vz = w.wheelset.findStationVelocityInGround(state, w.station)[2];
        f.push_back(w.staticLoad - stiffness_ * z - damping_ * vz);
    }
    return f;
}

std::vector<double> calcStandInWheelForces(const TrainModel& train, const SimTK::State& state) {
    std::vector<double> f;
    for (const auto& w : train.wheelsets) {
        for (int side = 0; side < 2; ++side) {
            const SimTK::Vec3& station = side == 0 ? w.leftContactStation : w.rightContactStation;
            const double z = w.body.findStationLocationInGround(state, station)[2];
            const double vz = w.body.findStationVelocityInGround(state, station)[2];
            f.push_back((side == 0 ? w.staticLoadLeft : w.staticLoadRight) - train.standInStiffness * z -
                        train.standInDamping * vz);
        }
    }
    return f;
}

SimTK::ForceIndex addWheelStandIn(SimTK::GeneralForceSubsystem& forces, const TrainModel& train,
                                  double stiffness, double damping) {
    std::vector<StandInWheel> wheels;
    for (const auto& w : train.wheelsets) {
        wheels.push_back({w.body, w.leftContactStation, w.staticLoadLeft});
        wheels.push_back({w.body, w.rightContactStation, w.staticLoadRight});
    }
    SimTK::Force::Custom force(forces, new WheelStandIn(std::move(wheels), stiffness, damping));
    return force.getForceIndex();
}

} // namespace trackbed::vehicles
