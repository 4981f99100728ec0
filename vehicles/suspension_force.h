// SuspensionForce: all primary and secondary spring–dampers of a train as one Simbody
// Force::Custom (no auxiliary Z states, unlike one Force::LinearBushing per element).
//
// Each element joins a station of a parent body and a station of a child body that coincide
// in the design configuration. Its force on the child, in the track (Ground) frame — x along
// the track, y left, z up; the train's reference frame only translates along x, so its axes
// are Ground's — is
//     F = −K·d − C·ḋ + F0,   d = p_child − p_parent (station positions in Ground),
// with diagonal K, C and the static preload F0 = (0, 0, −P): P is the element's static force
// pushing the parent up (static_loads.h), so the design configuration is in equilibrium.
// The parent receives −F at its station. Directions stay fixed in the track frame, the usual
// linear small-rotation suspension model.
#pragma once

#include <SimTKsimbody.h>

#include <vector>

namespace trackbed::vehicles {

struct SuspensionElement {
    SimTK::MobilizedBody parent, child;
    SimTK::Vec3 stationInParent, stationInChild; ///< body frames (m)
    SimTK::Vec3 stiffness, damping;               ///< N/m, N·s/m along track x, y, z
    SimTK::Vec3 preloadOnChild;                   ///< N, track frame
};

class SuspensionForce : public SimTK::Force::Custom::Implementation {
public:
    explicit SuspensionForce(std::vector<SuspensionElement> elements);

    void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                   SimTK::Vector_<SimTK::Vec3>& particleForces, SimTK::Vector& mobilityForces) const override;
    SimTK::Real calcPotentialEnergy(const SimTK::State& state) const override;
    bool dependsOnlyOnPositions() const override { return false; }

    const std::vector<SuspensionElement>& getElements() const { return elements_; }

private:
    // Each body's pose and velocity are read once per evaluation (slots), and station
    // positions, velocities and forces computed from them: Simbody's per-station helpers
    // (findStationLocationInGround, applyForceToBodyPoint, …) look the body up each time,
    // six lookups per element.
    std::vector<SuspensionElement> elements_;
    std::vector<SimTK::MobilizedBody> bodies_;      ///< the distinct bodies of the elements
    std::vector<std::pair<int, int>> slots_;       ///< per element: parent, child slot
    mutable std::vector<SimTK::Transform> pose_;   ///< X_GB per slot (work space)
    mutable std::vector<SimTK::SpatialVec> velocity_; ///< V_GB per slot (work space)
};

} // namespace trackbed::vehicles
