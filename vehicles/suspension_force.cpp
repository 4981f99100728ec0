#include "vehicles/suspension_force.h"

namespace trackbed::vehicles {

void SuspensionForce::calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                                SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const {
    for (const auto& e : elements_) {
        const SimTK::Vec3 d = e.child.findStationLocationInGround(state, e.stationInChild) -
                              e.parent.findStationLocationInGround(state, e.stationInParent);
        const SimTK::Vec3 v = e.child.findStationVelocityInGround(state, e.stationInChild) -
                              e.parent.findStationVelocityInGround(state, e.stationInParent);
        SimTK::Vec3 f;
        for (int i = 0; i < 3; ++i) f[i] = -e.stiffness[i] * d[i] - e.damping[i] * v[i] + e.preloadOnChild[i];
        e.child.applyForceToBodyPoint(state, e.stationInChild, f, bodyForces);
        e.parent.applyForceToBodyPoint(state, e.stationInParent, -f, bodyForces);
    }
}

SimTK::Real SuspensionForce::calcPotentialEnergy(const SimTK::State& state) const {
    SimTK::Real energy = 0;
    for (const auto& e : elements_) {
        const SimTK::Vec3 d = e.child.findStationLocationInGround(state, e.stationInChild) -
                              e.parent.findStationLocationInGround(state, e.stationInParent);
        for (int i = 0; i < 3; ++i) energy += 0.5 * e.stiffness[i] * d[i] * d[i] - e.preloadOnChild[i] * d[i];
    }
    return energy;
}

} // namespace trackbed::vehicles
