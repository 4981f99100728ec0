// WinklerBeamForce: the Simbody force element of the winkler_beam coupling. Both rails are
// ModalWinklerBeams on one range of x; the element owns their modal amplitudes as auxiliary
// states (Z), positions first:
//     [ q_left (N) | q_right (N) | q̇_left (N) | q̇_right (N) ]
// Each evaluation, rail by rail: every wheel's contact point (x, z) on its wheelset body; the
// vertical loads of the rail's wheels solved together from Hertz contact in series with the
// quasi-static (residual) compliance among them, loss of contact included
// (contact::WheelLoadSolver); the modal forces −Σ_j φ_n(x_j) P_j and accelerations; the
// loads applied upward to the wheelsets. Normal loads only: no creep forces.
//
// Frame: Simbody Ground = track frame (x along the track in the running direction, y left,
// z up, z = 0 the undeflected rail top); SI units. As Simbody's CableSpring: Z allocated in
// realizeTopology.
#pragma once

#include "contact/faded_irregularity.h"
#include "contact/wheel_load_solver.h"
#include "framework/api/state_layout.h"
#include "plugins/winkler_beam/modal_winkler_beam.h"

#include <Simbody.h>

#include <array>
#include <memory>
#include <vector>

namespace trackbed::winkler_beam {

/// One wheel: its wheelset body, the nominal contact point on it and the rail it runs on.
struct WheelOnRail {
    SimTK::MobilizedBody body;
    SimTK::Vec3 station;          ///< nominal contact point in the wheelset body frame (m)
    int rail = 0;                 ///< 0 left (+y), 1 right (−y)
    double contactConstant = 0.0; ///< Hertz G (m/N^{2/3})
    double staticLoad = 0.0;      ///< N, downward
};

/// What one evaluation computes, per wheel (the force element's order) and per rail.
struct BeamEvaluation {
    std::vector<double> x, wheelZ, load; ///< contact x (m), its z (m), load (N, downward)
    std::vector<double> railDeflection;  ///< rail under the wheel (m, up), without irregularity
    std::array<std::vector<int>, 2> wheelsOfRail;
    /// Per rail: mode shapes at its wheels (N × wheels of the rail).
    std::array<Eigen::MatrixXd, 2> shapes;
    /// Per rail: q minus the modes' static response to the loads (m): the rail deflection at
    /// x is φ(x)ᵀ·dynamicPart − Σ_j G(x − x_j) P_j.
    std::array<Eigen::VectorXd, 2> dynamicPart;
    std::array<Eigen::VectorXd, 2> acceleration; ///< q̈ per rail
    /// Per rail: the infinite beam's influence G(x_j − x_l) among its wheels (m/N).
    std::array<Eigen::MatrixXd, 2> influence;
    // Work space, kept so that an evaluation allocates nothing once sized.
    Eigen::MatrixXd compliance;
    Eigen::VectorXd freeCompression, contactConstant, railLoads, modalForce;
    double contactSeconds = 0.0; ///< wall time of the load solves in this evaluation
};

class WinklerBeamForce : public SimTK::Force::Custom::Implementation {
public:
    WinklerBeamForce(const SimTK::GeneralForceSubsystem& forces,
                     std::shared_ptr<const ModalWinklerBeam> beam, std::vector<WheelOnRail> wheels,
                     contact::VerticalIrregularity irregularity);

    void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                   SimTK::Vector_<SimTK::Vec3>& particleForces,
                   SimTK::Vector& mobilityForces) const override;
    SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }
    bool dependsOnlyOnPositions() const override { return false; }
    void realizeTopology(SimTK::State& state) const override;

    /// Loads, deflections and modal accelerations of `state` (realized to Position), without
    /// touching it. Throws NumericalError if a wheel is off the beam or the loads do not solve.
    void evaluate(const SimTK::State& state, BeamEvaluation& out) const;
    /// The last calcForce's evaluation if it was of this very state (same State object, time
    /// and q, u, z versions), otherwise a new one written into `spare`.
    const BeamEvaluation& evaluationFor(const SimTK::State& state, BeamEvaluation& spare) const;

    /// Rail deflection (m, up positive) of `rail` at x, from an evaluation of the state.
    double railDeflection(const BeamEvaluation& e, int rail, double x) const;
    /// Sets q to the static response to the wheels' static loads at the given contact x
    /// (q̇ = 0) and returns each wheel's rail deflection there (m, up positive).
    std::vector<double> setStaticState(SimTK::State& state, const std::vector<double>& x) const;

    const ModalWinklerBeam& beam() const { return *beam_; }
    const std::vector<WheelOnRail>& wheels() const { return wheels_; }
    int wheelCount() const { return static_cast<int>(wheels_.size()); }
    SimTK::SubsystemIndex subsystem() const { return subsystem_; }
    /// The Z above as position/velocity pairs in the system's Z indexing (state realized to Model).
    std::vector<SecondOrderZBlock> secondOrderZ(const SimTK::State& state) const;

    double calcForceSeconds() const { return calcForceSeconds_; }
    double contactSeconds() const { return contactSeconds_; }
    long calcForceCalls() const { return calcForceCalls_; }

private:
    /// Σ_j G(x − x_j) P_j over the wheels of `rail` (m).
    double closedFormDeflection(const BeamEvaluation& e, int rail, double x) const;

    SimTK::SubsystemIndex subsystem_;
    std::shared_ptr<const ModalWinklerBeam> beam_;
    std::vector<WheelOnRail> wheels_;
    contact::VerticalIrregularity irregularity_;
    int n_ = 0; ///< modes per rail
    mutable SimTK::ZIndex zStart_;
    mutable contact::WheelLoadSolver solver_;
    mutable std::vector<double> warmLoads_;
    mutable BeamEvaluation scratch_;
    struct StateStamp {
        const SimTK::State* state = nullptr;
        double time = 0.0;
        long long q = 0, u = 0, z = 0;
        static StateStamp of(const SimTK::State& s) {
            return {&s, s.getTime(), s.getQValueVersion(), s.getUValueVersion(), s.getZValueVersion()};
        }
        bool operator==(const StateStamp& o) const {
            return state == o.state && time == o.time && q == o.q && u == o.u && z == o.z;
        }
    };
    mutable StateStamp lastForce_;
    mutable bool lastForceValid_ = false;
    mutable double calcForceSeconds_ = 0.0, contactSeconds_ = 0.0;
    mutable long calcForceCalls_ = 0;
};

} // namespace trackbed::winkler_beam
