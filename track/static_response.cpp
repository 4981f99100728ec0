#include "track/static_response.h"

#include "common/input_error.h"
#include "track/beam_element.h"
#include "track/sparse_solver.h"

#include <algorithm>

namespace trackbed::track {

namespace {
// Element k of the rail with x in [x_k, x_{k+1}].
int railElement(const RailDofs& r, double x, int rail) {
    if (r.x.size() < 2 || x < r.x.front() - 1e-9 || x > r.x.back() + 1e-9) {
        throw InputError(InputLocation{"command line", 0, "wheel load position"},
                         formatValue(x),
                         "a position on rail " + std::to_string(rail) + " in [" +
                             formatValue(r.x.empty() ? 0.0 : r.x.front()) + ", " +
                             formatValue(r.x.empty() ? 0.0 : r.x.back()) + "] m");
    }
    auto it = std::upper_bound(r.x.begin(), r.x.end(), x);
    int k = static_cast<int>(it - r.x.begin()) - 1;
    return std::clamp(k, 0, static_cast<int>(r.x.size()) - 2);
}
} // namespace

void addRailVerticalForce(const FullModel& model, int rail, double x, double forceUp,
                          Eigen::VectorXd& f) {
    const RailDofs& r = model.rails[rail];
    const int k = railElement(r, x, rail);
    const Eigen::Vector4d h = beamHermiteVertical(x - r.x[k], r.x[k + 1] - r.x[k]);
    const int dofs[4] = {r.uz[k], r.thetaY[k], r.uz[k + 1], r.thetaY[k + 1]};
    for (int i = 0; i < 4; ++i)
        if (dofs[i] >= 0) f[dofs[i]] += forceUp * h[i];
}

double railVerticalDisplacement(const FullModel& model, int rail, double x,
                                const Eigen::VectorXd& u) {
    const RailDofs& r = model.rails[rail];
    const int k = railElement(r, x, rail);
    const Eigen::Vector4d h = beamHermiteVertical(x - r.x[k], r.x[k + 1] - r.x[k]);
    const int dofs[4] = {r.uz[k], r.thetaY[k], r.uz[k + 1], r.thetaY[k + 1]};
    double w = 0.0;
    for (int i = 0; i < 4; ++i)
        if (dofs[i] >= 0) w += h[i] * u[dofs[i]];
    return w;
}

Eigen::VectorXd wheelLoadVector(const FullModel& model, const std::vector<WheelLoad>& loads) {
    Eigen::VectorXd f = Eigen::VectorXd::Zero(model.dofCount);
    for (const auto& l : loads) addRailVerticalForce(model, l.rail, l.x, -l.force, f);
    return f;
}

Eigen::MatrixXd solveStatic(const FullModel& model, const Eigen::MatrixXd& loads) {
    SparseCholesky chol;
    chol.factorize(model.stiffness);
    return chol.solve(loads);
}

} // namespace trackbed::track
