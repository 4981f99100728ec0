// FixedStepRk3: Kutta's third-order Runge–Kutta method at a fixed step for a Simbody
// MultibodySystem, the run loop's integrator.
//
// Why not SimTK::RungeKutta3Integrator: at a fixed step it does the same three derivative
// evaluations per step, but its state arithmetic goes through SimTK::Vector element by
// element, which for a coupled case (a few hundred vehicle states and ~1 800 track states)
// cost about as much as the vehicle's multibody dynamics itself. Here the state y = [q u z]
// is copied once per evaluation into contiguous Eigen vectors and combined there.
//
// Per step (h, t0, y0, f0 = f(t0, y0)); Hairer, Nørsett, Wanner, Solving ODEs I, Table 1.1:
//   y1 = y0 + h/2 f0                 f1 = f(t0 + h/2, y1)
//   y2 = y0 − h f0 + 2h f1           f2 = f(t0 + h, y2)
//   y  = y0 + h/6 (f0 + 4 f1 + f2)
// After each step the quaternions are normalized and prescribed motion is applied, as
// Simbody's own integrators do; f at the new state is the next step's f0.
//
// Units: SI, the system's own. Frames: none (generalized coordinates).
#pragma once

#include "framework/run/fixed_step_integrator.h"

#include <Simbody.h>

#include <Eigen/Dense>

namespace trackbed {

class FixedStepRk3 : public FixedStepIntegrator {
public:
    /// `step` > 0 (s). The system must have been realized to Topology.
    FixedStepRk3(const SimTK::MultibodySystem& system, double step);

    /// Starts from `initial` (copied): applies prescribed motion, normalizes quaternions and
    /// realizes it through Acceleration.
    void initialize(const SimTK::State& initial) override;

    /// Advances to time `t` (≥ the current time) in steps of the fixed step; the last one
    /// is shortened to land exactly on `t`. Throws trackbed::NumericalError if a state
    /// becomes non-finite, naming the time.
    void stepTo(double t) override;

    /// The current state, realized through Acceleration.
    const SimTK::State& getState() const override { return state_; }
    long getNumStepsTaken() const override { return steps_; }
    long getNumDerivativeEvaluations() const override { return evaluations_; }

private:
    /// f = ẏ at (t, y); leaves state_ at (t, y) realized through Acceleration.
    void derivative(double t, const Eigen::VectorXd& y, Eigen::VectorXd& f);
    /// Copies y into state_ (q, u, z) at time t.
    void setState(double t, const Eigen::VectorXd& y);
    /// At the start and after each step: normalizes quaternions, applies prescribed motion,
    /// realizes state_ through Acceleration and takes its y and ẏ as y0, f0.
    void settleStepState();
    /// Reads state_'s y and ẏ (state_ realized through Acceleration).
    void readY(Eigen::VectorXd& y) const;
    void readYDot(Eigen::VectorXd& f) const;

    const SimTK::MultibodySystem& system_;
    double step_;
    SimTK::State state_;
    int nq_ = 0, nu_ = 0, nz_ = 0;
    Eigen::VectorXd y0_, f0_, f1_, f2_, work_;
    long steps_ = 0;
    long evaluations_ = 0;
};

} // namespace trackbed
