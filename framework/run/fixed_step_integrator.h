// FixedStepIntegrator: what the run loop needs of an integrator (fixed_step_rk3.h,
// fixed_step_verlet.h): start from a state, step to output times, report the state there.
#pragma once

#include <Simbody.h>

namespace trackbed {

class FixedStepIntegrator {
public:
    virtual ~FixedStepIntegrator() = default;
    /// Starts from `initial` (copied), realized through Acceleration.
    virtual void initialize(const SimTK::State& initial) = 0;
    /// Advances to time `t` (≥ the current time); the last step is shortened to land on it.
    virtual void stepTo(double t) = 0;
    /// The current state, realized through Acceleration.
    virtual const SimTK::State& getState() const = 0;
    virtual long getNumStepsTaken() const = 0;
    virtual long getNumDerivativeEvaluations() const = 0;
};

} // namespace trackbed
