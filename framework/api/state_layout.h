// SecondOrderZBlock: a run of auxiliary states (Simbody Z) that are positions and the run of
// Z that are their rates, d/dt Z[position + i] = Z[velocity + i] for i < count. A coupling
// declares its blocks so that a second-order integrator (framework/run/fixed_step_verlet.h)
// can advance them as it advances Simbody's q and u. Indices into the system's whole Z.
#pragma once

namespace trackbed {

struct SecondOrderZBlock {
    int position = 0;
    int velocity = 0;
    int count = 0;
};

} // namespace trackbed
