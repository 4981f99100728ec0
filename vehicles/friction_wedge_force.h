// FrictionWedgeForce: the friction-wedge elements of a train (friction_wedge.h) as one Simbody
// Force::Custom, applied like the spring–dampers of suspension_force.h.
//
// Each element joins a station of the bolster-side body (parent, above) and a station of the
// side-frame body (child, below) that coincide in the design configuration. In the track
// (Ground) frame — x along the track, y left, z up — d = p_child − p_parent and ḋ are the
// stations' separation and its rate; the child receives FrictionWedge::calcForceOnSideFrame(
// d_z, ḋ_y, ḋ_z) in y and z at its station, the parent the opposite at its own. The
// longitudinal (x) normal forces of the wedges in front of and behind the bolster cancel on the
// side frame and are not applied. Friction does no conservative work: no potential energy.
// No auxiliary (Z) states: the force depends on the positions and velocities only.
#pragma once

#include "vehicles/friction_wedge.h"

#include <SimTKsimbody.h>

#include <vector>

namespace trackbed::vehicles {

struct FrictionWedgeElement {
    SimTK::MobilizedBody parent, child;
    SimTK::Vec3 stationInParent, stationInChild; ///< body frames (m)
    FrictionWedge wedge;
};

class FrictionWedgeForce : public SimTK::Force::Custom::Implementation {
public:
    explicit FrictionWedgeForce(std::vector<FrictionWedgeElement> elements);

    void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                   SimTK::Vector_<SimTK::Vec3>& particleForces, SimTK::Vector& mobilityForces) const override;
    SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }
    bool dependsOnlyOnPositions() const override { return false; }

    const std::vector<FrictionWedgeElement>& getElements() const { return elements_; }
    /// Force on element k's child (N, track frame), for tests and probes.
    SimTK::Vec3 calcForceOnChild(const SimTK::State& state, int k) const;

private:
    std::vector<FrictionWedgeElement> elements_;
};

} // namespace trackbed::vehicles
