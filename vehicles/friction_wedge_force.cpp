// The friction wedges of a train as one Simbody force; see friction_wedge_force.h.
#include "vehicles/friction_wedge_force.h"

namespace trackbed::vehicles {

FrictionWedgeForce::FrictionWedgeForce(std::vector<FrictionWedgeElement> elements)
    : elements_(std::move(elements)) {}

namespace {

// Station offsets from the body origins in Ground, the separation, its rate and the force on
// the child (rigid-body kinematics, as in suspension_force.cpp).
struct Kinematics {
    SimTK::Vec3 rParent, rChild, force;
};

Kinematics evaluate(const SimTK::State& state, const FrictionWedgeElement& e) {
    const SimTK::Transform& xp = e.parent.getBodyTransform(state);
    const SimTK::Transform& xc = e.child.getBodyTransform(state);
    const SimTK::SpatialVec& vp = e.parent.getBodyVelocity(state);
    const SimTK::SpatialVec& vc = e.child.getBodyVelocity(state);
    Kinematics k;
    k.rParent = xp.R() * e.stationInParent;
    k.rChild = xc.R() * e.stationInChild;
    const SimTK::Vec3 d = (xc.p() + k.rChild) - (xp.p() + k.rParent);
    const SimTK::Vec3 rate = (vc[1] + vc[0] % k.rChild) - (vp[1] + vp[0] % k.rParent);
    const std::array<double, 2> f = e.wedge.calcForceOnSideFrame(d[2], rate[1], rate[2]);
    k.force = SimTK::Vec3(0, f[0], f[1]);
    return k;
}

} // namespace

void FrictionWedgeForce::calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                                   SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const {
    for (const FrictionWedgeElement& e : elements_) {
        const Kinematics k = evaluate(state, e);
        bodyForces[e.child.getMobilizedBodyIndex()] += SimTK::SpatialVec(k.rChild % k.force, k.force);
        bodyForces[e.parent.getMobilizedBodyIndex()] -= SimTK::SpatialVec(k.rParent % k.force, k.force);
    }
}

SimTK::Vec3 FrictionWedgeForce::calcForceOnChild(const SimTK::State& state, int k) const {
    return evaluate(state, elements_.at(static_cast<size_t>(k))).force;
}

} // namespace trackbed::vehicles
