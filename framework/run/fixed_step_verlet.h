// FixedStepVerlet: the velocity Verlet method at a fixed step for a Simbody MultibodySystem,
// one derivative evaluation per step (Kutta's RK3, fixed_step_rk3.h, takes three).
//
// The state is split into positions p = [q, z_pos] and velocities w = [u, z_vel]; Simbody
// gives q̇ = N(q) u, and the system's auxiliary states must all come in position/velocity
// pairs d/dt z_pos = z_vel (SecondOrderZBlock, declared by the coupling). Per step h, with
// a_n = ẇ(t_n, p_n, w̃_n) from the previous step:
//   w_{n+½}   = w_n + h/2 a_n
//   q_{n+1}   = q_n + h N(q_n) u_{n+½},     z_pos,n+1 = z_pos,n + h z_vel,n+½
//   w̃_{n+1}  = w_{n+½} + h/2 a_n                  (velocity predictor)
//   a_{n+1}   = ẇ(t_{n+1}, p_{n+1}, w̃_{n+1})       (the step's one evaluation)
//   w_{n+1}   = w_{n+½} + h/2 a_{n+1}
// For forces that depend on positions only this is Störmer–Verlet (Hairer, Lubich, Wanner,
// Geometric Numerical Integration, 2nd ed. 2006, §I.1.4): second order, symplectic, no
// amplitude error on an undamped oscillation, stable to ω h < 2. Velocity-dependent forces
// (dampers, creep) see the predictor w̃_{n+1}, which differs from w_{n+1} by
// h/2 (a_{n+1} − a_n) = O(h²), so the method stays second order (unit tests).
//
// getState() is the state of the step's evaluation: p_{n+1} and w̃_{n+1}, realized through
// Acceleration, so its accelerations are the a_{n+1} the method uses and anything read from
// it (forces, probe accelerations) is consistent with one evaluation. The corrected
// velocities w_{n+1} are getVelocities(). As in fixed_step_rk3.h, quaternions are normalized
// and prescribed motion applied after every step, and the last step is shortened to land on
// the requested time.
//
// Units: SI, the system's own. Frames: none (generalized coordinates).
#pragma once

#include "framework/api/state_layout.h"

#include "framework/run/fixed_step_integrator.h"

#include <Simbody.h>

#include <Eigen/Dense>

#include <vector>

namespace trackbed {

class FixedStepVerlet : public FixedStepIntegrator {
public:
    /// `step` > 0 (s); `zPairs` must cover every Z of the system exactly once (checked in
    /// initialize). The system must have been realized to Topology.
    FixedStepVerlet(const SimTK::MultibodySystem& system, double step,
                    std::vector<SecondOrderZBlock> zPairs);

    /// Starts from `initial` (copied): applies prescribed motion, normalizes quaternions and
    /// realizes it through Acceleration. Throws std::logic_error if the Z pairs do not cover
    /// the state's Z exactly.
    void initialize(const SimTK::State& initial) override;

    /// Advances to time `t` (≥ the current time) in fixed steps, the last one shortened to
    /// land on `t`. Throws trackbed::NumericalError if a state becomes non-finite.
    void stepTo(double t) override;

    /// The state of the last evaluation (see the header comment), realized through Acceleration.
    const SimTK::State& getState() const override { return state_; }
    /// The method's velocities at the current time: u, and the Z vector with its velocity
    /// entries corrected (its position entries equal getState()'s).
    const Eigen::VectorXd& getU() const { return u_; }
    const Eigen::VectorXd& getZ() const { return z_; }
    long getNumStepsTaken() const override { return steps_; }
    long getNumDerivativeEvaluations() const override { return evaluations_; }

private:
    /// Normalizes quaternions, applies prescribed motion, realizes state_ through
    /// Acceleration and reads q (after normalization), u̇ and ż from it.
    void evaluate();
    void step(double h);

    const SimTK::MultibodySystem& system_;
    double step_;
    std::vector<SecondOrderZBlock> pairs_;
    SimTK::State state_;
    int nq_ = 0, nu_ = 0, nz_ = 0;
    Eigen::VectorXd q_, u_, z_;         ///< the method's p and w (z holds both kinds)
    Eigen::VectorXd udot_, zdot_;       ///< a at the current time (from the last evaluation)
    Eigen::VectorXd uHalf_, zHalf_, uEval_, zEval_, work_;
    std::vector<int> prescribedU_;      ///< u indices of mobilities with prescribed velocity
    SimTK::Vector uSimTK_, qdotSimTK_;
    long steps_ = 0;
    long evaluations_ = 0;
};

} // namespace trackbed
