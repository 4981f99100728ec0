#include "vehicles/suspension_force.h"

namespace trackbed::vehicles {

SuspensionForce::SuspensionForce(std::vector<SuspensionElement> elements)
    : elements_(std::move(elements)) {
    auto slotOf = [&](const SimTK::MobilizedBody& b) {
        for (size_t i = 0; i < bodies_.size(); ++i)
            if (bodies_[i].getMobilizedBodyIndex() == b.getMobilizedBodyIndex()) return static_cast<int>(i);
        bodies_.push_back(b);
        return static_cast<int>(bodies_.size() - 1);
    };
    for (const auto& e : elements_) slots_.emplace_back(slotOf(e.parent), slotOf(e.child));
    pose_.resize(bodies_.size());
    velocity_.resize(bodies_.size());
}

void SuspensionForce::calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                                SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const {
    for (size_t i = 0; i < bodies_.size(); ++i) {
        pose_[i] = bodies_[i].getBodyTransform(state);
        velocity_[i] = bodies_[i].getBodyVelocity(state);
    }
    for (size_t k = 0; k < elements_.size(); ++k) {
        const SuspensionElement& e = elements_[k];
        const int pc = slots_[k].second, pp = slots_[k].first;
        // Station offsets from the body origins, in Ground; rigid-body kinematics:
        // p = p_B + R s, v = v_B + ω × (R s); a force f at the station is (R s) × f, f on B.
        const SimTK::Vec3 rc = pose_[pc].R() * e.stationInChild;
        const SimTK::Vec3 rp = pose_[pp].R() * e.stationInParent;
        const SimTK::Vec3 d = (pose_[pc].p() + rc) - (pose_[pp].p() + rp);
        const SimTK::Vec3 v = (velocity_[pc][1] + velocity_[pc][0] % rc) -
                              (velocity_[pp][1] + velocity_[pp][0] % rp);
        SimTK::Vec3 f;
        for (int i = 0; i < 3; ++i) f[i] = -e.stiffness[i] * d[i] - e.damping[i] * v[i] + e.preloadOnChild[i];
        bodyForces[bodies_[pc].getMobilizedBodyIndex()] += SimTK::SpatialVec(rc % f, f);
        bodyForces[bodies_[pp].getMobilizedBodyIndex()] -= SimTK::SpatialVec(rp % f, f);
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
