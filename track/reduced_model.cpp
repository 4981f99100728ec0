// Rail interpolation of the ReducedModel; see reduced_model.h.
#include "track/reduced_model.h"

#include <algorithm>
#include <cassert>

namespace trackbed::track {

int ReducedModel::railHermite(int rail, double x, double weights[4]) const {
    assert(rail == 0 || rail == 1);
    const std::vector<double>& xs = rails[rail].x;
    assert(xs.size() >= 2);
    assert(x >= xs.front() - 1e-9 && x <= xs.back() + 1e-9);
    // Segment k with xs[k] ≤ x < xs[k+1]; the last node belongs to the last segment.
    auto it = std::upper_bound(xs.begin(), xs.end(), x);
    int k = static_cast<int>(it - xs.begin()) - 1;
    k = std::clamp(k, 0, static_cast<int>(xs.size()) - 2);
    const double h = xs[k + 1] - xs[k];
    const double s = std::clamp((x - xs[k]) / h, 0.0, 1.0);
    const double s2 = s * s;
    const double s3 = s2 * s;
    // Cubic Hermite shape functions of a beam element (e.g. Przemieniecki, Theory of Matrix
    // Structural Analysis, eq. 5.79) for (w_k, w'_k, w_{k+1}, w'_{k+1}); the slope DOF is
    // θy = −w' (full_model.h), hence the sign of the rotation weights.
    weights[0] = 1.0 - 3.0 * s2 + 2.0 * s3;
    weights[1] = -h * (s - 2.0 * s2 + s3);
    weights[2] = 3.0 * s2 - 2.0 * s3;
    weights[3] = -h * (s3 - s2);
    return k;
}

void ReducedModel::railVerticalRow(int rail, double x, double* row) const {
    double a[4];
    const int k = railHermite(rail, x, a);
    const Rail& r = rails[rail];
    const int n = size();
    Eigen::Map<Eigen::RowVectorXd> out(row, n);
    out = a[0] * r.uzRows.row(k) + a[1] * r.thetaYRows.row(k) + a[2] * r.uzRows.row(k + 1) +
          a[3] * r.thetaYRows.row(k + 1);
}

} // namespace trackbed::track
