// The velocity Verlet method at a fixed step; see fixed_step_verlet.h.
#include "framework/run/fixed_step_verlet.h"

#include "common/input_error.h"
#include "framework/run/simbody_vectors.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace trackbed {

FixedStepVerlet::FixedStepVerlet(const SimTK::MultibodySystem& system, double step,
                                 std::vector<SecondOrderZBlock> zPairs)
    : system_(system), step_(step), pairs_(std::move(zPairs)) {
    if (!(step > 0.0) || !std::isfinite(step))
        throw NumericalError("FixedStepVerlet: step " + formatValue(step) + " s; expected > 0");
}

void FixedStepVerlet::initialize(const SimTK::State& initial) {
    state_ = initial;
    system_.realize(state_, SimTK::Stage::Instance);
    nq_ = state_.getNQ();
    nu_ = state_.getNU();
    nz_ = state_.getNZ();
    // Every Z is either a position or a velocity of exactly one pair.
    std::vector<int> use(nz_, 0);
    for (const SecondOrderZBlock& b : pairs_) {
        if (b.count < 0 || b.position < 0 || b.velocity < 0 || b.position + b.count > nz_ ||
            b.velocity + b.count > nz_)
            throw std::logic_error("FixedStepVerlet: a Z pair block lies outside the state's " +
                                   std::to_string(nz_) + " Z");
        for (int i = 0; i < b.count; ++i) {
            ++use[b.position + i];
            ++use[b.velocity + i];
        }
    }
    for (int i = 0; i < nz_; ++i) {
        if (use[i] != 1)
            throw std::logic_error("FixedStepVerlet: Z " + std::to_string(i) + " is in " +
                                   std::to_string(use[i]) +
                                   " position/velocity pairs; every Z must be in exactly one "
                                   "(a coupling declares them in TrackCoupling::secondOrderZ; "
                                   "integrator=rk3 needs no pairs)");
    }
    q_.resize(nq_);
    u_.resize(nu_);
    z_.resize(nz_);
    udot_.resize(nu_);
    zdot_.resize(nz_);
    uHalf_.resize(nu_);
    uEval_.resize(nu_);
    zHalf_.resize(nz_);
    zEval_.resize(nz_);
    work_.resize(nq_);
    uSimTK_.resize(nu_);
    qdotSimTK_.resize(nq_);
    // Mobilities whose velocity is prescribed (Motion at velocity or position level).
    prescribedU_.clear();
    const SimTK::SimbodyMatterSubsystem& matter = system_.getMatterSubsystem();
    for (SimTK::MobilizedBodyIndex i(0); i < matter.getNumBodies(); ++i) {
        const SimTK::MobilizedBody& mb = matter.getMobilizedBody(i);
        if (mb.getUMotionMethod(state_) == SimTK::Motion::Free) continue;
        const int first = mb.getFirstUIndex(state_);
        for (int k = 0; k < mb.getNumU(state_); ++k) prescribedU_.push_back(first + k);
    }
    steps_ = 0;
    evaluations_ = 0;
    evaluate();
    copyOut(state_.getU(), u_.data());
    copyOut(state_.getZ(), z_.data());
}

void FixedStepVerlet::evaluate() {
    system_.realize(state_, SimTK::Stage::Time);
    system_.getMatterSubsystem().normalizeQuaternions(state_);
    system_.prescribe(state_);
    system_.realize(state_, SimTK::Stage::Acceleration);
    ++evaluations_;
    copyOut(state_.getQ(), q_.data());
    copyOut(state_.getUDot(), udot_.data());
    copyOut(state_.getZDot(), zdot_.data());
}

void FixedStepVerlet::step(double h) {
    const double t0 = state_.getTime();
    // Half kick of the velocities (only the velocity entries of zHalf_ are used).
    uHalf_ = u_ + (0.5 * h) * udot_;
    for (const SecondOrderZBlock& b : pairs_)
        zHalf_.segment(b.velocity, b.count) =
            z_.segment(b.velocity, b.count) + (0.5 * h) * zdot_.segment(b.velocity, b.count);
    // Drift of the positions with the half-step velocities; N(q_n) from state_, which is
    // realized at q_n.
    copyIn(uHalf_.data(), uSimTK_);
    system_.getMatterSubsystem().multiplyByN(state_, false, uSimTK_, qdotSimTK_);
    copyOut(qdotSimTK_, work_.data());
    q_ += h * work_;
    for (const SecondOrderZBlock& b : pairs_)
        z_.segment(b.position, b.count) += h * zHalf_.segment(b.velocity, b.count);
    // The evaluation's state: new positions, predicted velocities w_{n+½} + h/2 a_n.
    uEval_ = uHalf_ + (0.5 * h) * udot_;
    zEval_ = z_;
    for (const SecondOrderZBlock& b : pairs_)
        zEval_.segment(b.velocity, b.count) =
            zHalf_.segment(b.velocity, b.count) + (0.5 * h) * zdot_.segment(b.velocity, b.count);
    state_.setTime(t0 + h);
    copyIn(q_.data(), state_.updQ());
    copyIn(uEval_.data(), state_.updU());
    copyIn(zEval_.data(), state_.updZ());
    evaluate();
    // Second half kick with the new accelerations; prescribed mobilities take the values
    // prescribe() gave the state.
    u_ = uHalf_ + (0.5 * h) * udot_;
    if (!prescribedU_.empty()) {
        const SimTK::Vector& uState = state_.getU();
        for (int i : prescribedU_) u_[i] = uState[i];
    }
    for (const SecondOrderZBlock& b : pairs_)
        z_.segment(b.velocity, b.count) =
            zHalf_.segment(b.velocity, b.count) + (0.5 * h) * zdot_.segment(b.velocity, b.count);
    if (!(q_.allFinite() && u_.allFinite() && z_.allFinite())) {
        std::ostringstream msg;
        msg << "the integration produced a non-finite state at t = " << t0 + h << " s (step " << h
            << " s; is the time step too large?)";
        throw NumericalError(msg.str());
    }
}

void FixedStepVerlet::stepTo(double t) {
    // A remainder below 1e-9 of a step is rounding in the caller's times, not a step.
    const double slack = 1e-9 * step_;
    while (t - state_.getTime() > slack) {
        double h = step_;
        if (t - state_.getTime() < h + slack) h = t - state_.getTime();
        step(h);
        ++steps_;
    }
}

} // namespace trackbed
