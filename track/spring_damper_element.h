// A discrete spring–damper with several components, each acting on a linear combination of
// DOFs (a relative displacement or rotation): K = Σ_c k_c g_c g_cᵀ, C = Σ_c c_c g_c g_cᵀ,
// where g_c are the component's DOF weights. Used for the fasteners (rail node ↔ sleeper
// rail seat: three translations and the rail roll against the sleeper's roll).
#pragma once

#include <Eigen/Dense>

#include <vector>

namespace trackbed::track {

struct SpringComponent {
    std::vector<int> dofs;       ///< global (free) DOF indices, −1 for a fixed DOF
    std::vector<double> weights; ///< relative motion = Σ weights[i] u[dofs[i]]
    double stiffness = 0.0;
    double damping = 0.0;
};

/// Adds the component's stiffness or damping to a DOF-indexed accumulator f(i, j, value).
template <class Add> void addSpringComponent(const SpringComponent& c, bool damping, Add&& add) {
    const double k = damping ? c.damping : c.stiffness;
    if (k == 0.0) return;
    for (size_t i = 0; i < c.dofs.size(); ++i) {
        if (c.dofs[i] < 0) continue;
        for (size_t j = 0; j < c.dofs.size(); ++j) {
            if (c.dofs[j] < 0) continue;
            add(c.dofs[i], c.dofs[j], k * c.weights[i] * c.weights[j]);
        }
    }
}

} // namespace trackbed::track
