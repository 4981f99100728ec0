#include "plugins/track_subgrade/nonnegative_least_squares.h"

#include <limits>
#include <vector>

namespace trackbed::track_subgrade {

NonNegativeLeastSquaresResult solveNonNegativeLeastSquares(
    const Eigen::MatrixXd& a, const Eigen::VectorXd& b,
    const std::function<bool(const Eigen::VectorXd&)>& stop, int maxColumnsEntered) {
    const int n = static_cast<int>(a.cols());
    if (maxColumnsEntered <= 0) maxColumnsEntered = 3 * n;
    NonNegativeLeastSquaresResult out;
    out.x = Eigen::VectorXd::Zero(n);
    std::vector<char> passive(n, 0);
    // A gradient component below this is zero within rounding of Aᵀ(b − A x).
    const double tolerance = 1e-12 * std::max(1.0, (a.transpose() * b).cwiseAbs().maxCoeff());

    // Least squares on the passive columns; z is zero on the others.
    auto solvePassive = [&](Eigen::VectorXd& z) {
        std::vector<int> cols;
        for (int j = 0; j < n; ++j)
            if (passive[j]) cols.push_back(j);
        Eigen::MatrixXd sub(a.rows(), static_cast<Eigen::Index>(cols.size()));
        for (size_t k = 0; k < cols.size(); ++k) sub.col(static_cast<Eigen::Index>(k)) = a.col(cols[k]);
        const Eigen::VectorXd zs = sub.colPivHouseholderQr().solve(b);
        z.setZero(n);
        for (size_t k = 0; k < cols.size(); ++k) z[cols[k]] = zs[static_cast<Eigen::Index>(k)];
    };

    std::vector<char> rejected(n, 0); // entered and at once non-positive: skip this round
    Eigen::VectorXd z;
    while (out.columnsEntered < maxColumnsEntered) {
        const Eigen::VectorXd w = a.transpose() * (b - a * out.x);
        int t = -1;
        double best = tolerance;
        for (int j = 0; j < n; ++j)
            if (!passive[j] && !rejected[j] && w[j] > best) {
                best = w[j];
                t = j;
            }
        if (t < 0) break;
        passive[t] = 1;
        ++out.columnsEntered;
        bool first = true;
        for (;;) {
            solvePassive(z);
            if (first && z[t] <= 0.0) {
                // Lawson & Hanson §23.3: a column whose own coefficient comes out non-positive
                // (rounding) is set aside for this step.
                passive[t] = 0;
                rejected[t] = 1;
                break;
            }
            first = false;
            bool feasible = true;
            for (int j = 0; j < n; ++j)
                if (passive[j] && z[j] <= 0.0) feasible = false;
            if (feasible) {
                out.x = z;
                std::fill(rejected.begin(), rejected.end(), 0);
                break;
            }
            // Step from x towards z as far as feasibility allows; the columns reaching zero leave.
            double alpha = std::numeric_limits<double>::infinity();
            int limiting = -1;
            for (int j = 0; j < n; ++j)
                if (passive[j] && z[j] <= 0.0 && out.x[j] / (out.x[j] - z[j]) < alpha) {
                    alpha = out.x[j] / (out.x[j] - z[j]);
                    limiting = j;
                }
            out.x += alpha * (z - out.x);
            out.x[limiting] = 0.0; // exactly, whatever the rounding of the step
            for (int j = 0; j < n; ++j)
                if (passive[j] && out.x[j] <= 0.0) {
                    passive[j] = 0;
                    out.x[j] = 0.0;
                }
        }
        if (stop && stop(out.x)) {
            out.stoppedEarly = true;
            break;
        }
    }
    return out;
}

} // namespace trackbed::track_subgrade
