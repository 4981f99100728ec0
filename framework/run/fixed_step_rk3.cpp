// Kutta's third-order method at a fixed step; see fixed_step_rk3.h.
#include "framework/run/fixed_step_rk3.h"

#include "common/input_error.h"
#include "framework/run/simbody_vectors.h"

#include <cmath>
#include <sstream>

namespace trackbed {

FixedStepRk3::FixedStepRk3(const SimTK::MultibodySystem& system, double step)
    : system_(system), step_(step) {
    if (!(step > 0.0) || !std::isfinite(step))
        throw NumericalError("FixedStepRk3: step " + formatValue(step) + " s; expected > 0");
}

void FixedStepRk3::initialize(const SimTK::State& initial) {
    state_ = initial;
    system_.realize(state_, SimTK::Stage::Instance);
    nq_ = state_.getNQ();
    nu_ = state_.getNU();
    nz_ = state_.getNZ();
    const int ny = nq_ + nu_ + nz_;
    y0_.resize(ny);
    f0_.resize(ny);
    f1_.resize(ny);
    f2_.resize(ny);
    work_.resize(ny);
    settleStepState();
    steps_ = 0;
}

void FixedStepRk3::settleStepState() {
    system_.realize(state_, SimTK::Stage::Time);
    system_.getMatterSubsystem().normalizeQuaternions(state_);
    system_.prescribe(state_);
    system_.realize(state_, SimTK::Stage::Acceleration);
    ++evaluations_;
    readY(y0_);
    readYDot(f0_);
}

void FixedStepRk3::setState(double t, const Eigen::VectorXd& y) {
    state_.setTime(t);
    copyIn(y.data(), state_.updQ());
    copyIn(y.data() + nq_, state_.updU());
    copyIn(y.data() + nq_ + nu_, state_.updZ());
}

void FixedStepRk3::readY(Eigen::VectorXd& y) const {
    copyOut(state_.getQ(), y.data());
    copyOut(state_.getU(), y.data() + nq_);
    copyOut(state_.getZ(), y.data() + nq_ + nu_);
}

void FixedStepRk3::readYDot(Eigen::VectorXd& f) const {
    copyOut(state_.getQDot(), f.data());
    copyOut(state_.getUDot(), f.data() + nq_);
    copyOut(state_.getZDot(), f.data() + nq_ + nu_);
}

void FixedStepRk3::derivative(double t, const Eigen::VectorXd& y, Eigen::VectorXd& f) {
    setState(t, y);
    system_.prescribe(state_);
    system_.realize(state_, SimTK::Stage::Acceleration);
    ++evaluations_;
    readYDot(f);
}

void FixedStepRk3::stepTo(double t) {
    // A remainder below 1e-9 of a step is rounding in the caller's times, not a step.
    const double slack = 1e-9 * step_;
    while (t - state_.getTime() > slack) {
        const double t0 = state_.getTime();
        double h = step_;
        if (t - t0 < h + slack) h = t - t0;
        // Stage 2 and 3 (f0 is the derivative at the current state).
        work_ = y0_ + (0.5 * h) * f0_;
        derivative(t0 + 0.5 * h, work_, f1_);
        work_ = y0_ + h * (2.0 * f1_ - f0_);
        derivative(t0 + h, work_, f2_);
        work_ = y0_ + (h / 6.0) * (f0_ + 4.0 * f1_ + f2_);
        if (!work_.allFinite()) {
            std::ostringstream msg;
            msg << "the integration produced a non-finite state at t = " << t0 + h
                << " s (step " << h << " s; is the time step too large?)";
            throw NumericalError(msg.str());
        }
        setState(t0 + h, work_);
        settleStepState();
        ++steps_;
    }
}

} // namespace trackbed
