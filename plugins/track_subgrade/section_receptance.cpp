#include "plugins/track_subgrade/section_receptance.h"

#include <cassert>
#include <cmath>
#include <stdexcept>
#include <utility>

// LAPACK (Anderson et al., LAPACK Users' Guide, 3rd ed., 1999): reduction of a general real
// matrix to upper Hessenberg form by orthogonal similarity.
extern "C" void dgehrd_(const int* n, const int* ilo, const int* ihi, double* a, const int* lda,
                        double* tau, double* work, const int* lwork, int* info);

namespace trackbed::track_subgrade {

namespace {

using Complex = std::complex<double>;

struct PointRows {
    Eigen::VectorXd dynamic;   ///< h_d (length nd)
    double quasiStatic = 0.0;  ///< pᵀ R_qs p (m/N)
};

PointRows pointRows(const track::ReducedModel& rm, const RailPoint& point) {
    PointRows out;
    Eigen::VectorXd row(rm.size());
    rm.railVerticalRow(point.rail, point.x, row.data());
    out.dynamic = row.head(rm.dynamicCount);
    double weights[4];
    const int node = rm.railHermite(point.rail, point.x, weights);
    const int first = rm.railDofIndex(point.rail, node, 0);
    for (int a = 0; a < 4; ++a)
        for (int b = 0; b < 4; ++b)
            out.quasiStatic += weights[a] * weights[b] *
                               rm.quasiStaticRailFlexibility(first + a, first + b);
    return out;
}

// Applies Qᵀ of dgehrd's packed reflectors: Q = H_0 H_1 … H_{n−2}, H_i = I − τ_i v vᵀ with
// v_{i+1} = 1 and v_{i+2…} below the subdiagonal of column i (LAPACK's storage of Q).
void applyQTransposed(const Eigen::MatrixXd& packed, const Eigen::VectorXd& tau, Eigen::VectorXd& x) {
    const int n = static_cast<int>(x.size());
    for (int i = 0; i + 1 < n; ++i) {
        const int len = n - i - 2;
        double d = x[i + 1];
        if (len > 0) d += packed.col(i).tail(len).dot(x.tail(len));
        d *= tau[i];
        x[i + 1] -= d;
        if (len > 0) x.tail(len) -= d * packed.col(i).tail(len);
    }
}

/// One frequency: r_p = c_pᵀ (iω I − Hs)⁻¹ b_p for every p, by Gaussian elimination of the upper
/// Hessenberg matrix with partial pivoting between neighbouring rows (P M = L U), streamed row by
/// row: y = L⁻¹P b is formed as the rows are eliminated, and v = U⁻ᵀ c by forward substitution
/// as each row of U becomes final, so r = vᵀ y needs neither U nor a copy of the matrix stored.
/// Split real and imaginary parts keep the inner loops vectorisable.
class HessenbergFrequencySolver {
public:
    HessenbergFrequencySolver(Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> hs,
                              std::vector<Eigen::VectorXd> b, std::vector<Eigen::VectorXd> c)
        : hs_(std::move(hs)), b_(std::move(b)), c_(std::move(c)), n_(static_cast<int>(hs_.rows())) {
        carryRe_.resize(n_);
        carryIm_.resize(n_);
        nextRe_.resize(n_);
        nextIm_.resize(n_);
        accRe_.assign(b_.size(), std::vector<double>(n_));
        accIm_.assign(b_.size(), std::vector<double>(n_));
    }

    std::vector<Complex> solve(double omega) {
        const int n = n_, np = static_cast<int>(b_.size());
        std::vector<Complex> result(np, 0.0), yCarry(np), yNext(np);
        for (int p = 0; p < np; ++p) {
            std::fill(accRe_[p].begin(), accRe_[p].end(), 0.0);
            std::fill(accIm_[p].begin(), accIm_[p].end(), 0.0);
            yCarry[p] = b_[p][0];
        }
        // Row 0 of M = iω I − Hs.
        for (int j = 0; j < n; ++j) {
            carryRe_[j] = -hs_(0, j);
            carryIm_[j] = 0.0;
        }
        carryIm_[0] += omega;
        for (int k = 0; k < n; ++k) {
            if (k + 1 < n) {
                const double* h = hs_.row(k + 1).data();
                for (int j = k; j < n; ++j) {
                    nextRe_[j] = -h[j];
                    nextIm_[j] = 0.0;
                }
                nextIm_[k + 1] += omega;
                for (int p = 0; p < np; ++p) yNext[p] = b_[p][k + 1];
                if (std::hypot(nextRe_[k], nextIm_[k]) > std::hypot(carryRe_[k], carryIm_[k])) {
                    std::swap(carryRe_, nextRe_);
                    std::swap(carryIm_, nextIm_);
                    std::swap(yCarry, yNext);
                }
                const Complex pivot(carryRe_[k], carryIm_[k]);
                if (pivot == 0.0) throw std::runtime_error("point receptance: singular at this frequency");
                const Complex l = Complex(nextRe_[k], nextIm_[k]) / pivot;
                const double lr = l.real(), li = l.imag();
                double* nr = nextRe_.data();
                double* ni = nextIm_.data();
                const double* cr = carryRe_.data();
                const double* ci = carryIm_.data();
                for (int j = k + 1; j < n; ++j) {
                    nr[j] -= lr * cr[j] - li * ci[j];
                    ni[j] -= lr * ci[j] + li * cr[j];
                }
                for (int p = 0; p < np; ++p) yNext[p] -= l * yCarry[p];
            }
            // carry is row k of U; forward substitution Uᵀ v = c one unknown at a time.
            const Complex ukk(carryRe_[k], carryIm_[k]);
            if (ukk == 0.0) throw std::runtime_error("point receptance: singular at this frequency");
            for (int p = 0; p < np; ++p) {
                const Complex v = (c_[p][k] - Complex(accRe_[p][k], accIm_[p][k])) / ukk;
                result[p] += v * yCarry[p];
                const double vr = v.real(), vi = v.imag();
                double* ar = accRe_[p].data();
                double* ai = accIm_[p].data();
                const double* cr = carryRe_.data();
                const double* ci = carryIm_.data();
                for (int j = k + 1; j < n; ++j) {
                    ar[j] += vr * cr[j] - vi * ci[j];
                    ai[j] += vr * ci[j] + vi * cr[j];
                }
            }
            std::swap(carryRe_, nextRe_);
            std::swap(carryIm_, nextIm_);
            std::swap(yCarry, yNext);
        }
        return result;
    }

private:
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> hs_;
    std::vector<Eigen::VectorXd> b_, c_;
    int n_;
    std::vector<double> carryRe_, carryIm_, nextRe_, nextIm_;
    std::vector<std::vector<double>> accRe_, accIm_;
};

} // namespace

Eigen::MatrixXcd calcPointReceptance(const track::ReducedModel& rm, const std::vector<RailPoint>& points,
                                     const std::vector<double>& omega, bool diagonalDamping) {
    const int nd = rm.dynamicCount;
    const int np = static_cast<int>(points.size());
    Eigen::MatrixXcd out(np, static_cast<Eigen::Index>(omega.size()));
    std::vector<PointRows> rows;
    for (const RailPoint& p : points) rows.push_back(pointRows(rm, p));
    for (int p = 0; p < np; ++p) out.row(p).setConstant(rows[p].quasiStatic);
    if (nd == 0) return out;
    const Eigen::VectorXd lambda = rm.omegaSquared.head(nd);
    assert(lambda.minCoeff() > 0.0);

    if (diagonalDamping || rm.dampingIsDiagonal) {
        const Eigen::VectorXd d = rm.damping.diagonal().head(nd);
        for (size_t f = 0; f < omega.size(); ++f) {
            const double w = omega[f];
            for (int p = 0; p < np; ++p) {
                Complex sum = 0.0;
                for (int i = 0; i < nd; ++i) {
                    const double h = rows[p].dynamic[i];
                    sum += h * h / Complex(lambda[i] - w * w, w * d[i]);
                }
                out(p, static_cast<Eigen::Index>(f)) += sum;
            }
        }
        return out;
    }

    // First-order form in z = [Ω q; q̇]: entries of S are of the order of ω and of D rather
    // than ω², which keeps the Hessenberg reduction's backward error small against the low
    // frequencies.
    const int n = 2 * nd;
    const Eigen::VectorXd root = lambda.cwiseSqrt();
    Eigen::MatrixXd s = Eigen::MatrixXd::Zero(n, n);
    s.topRightCorner(nd, nd).diagonal() = root;
    s.bottomLeftCorner(nd, nd).diagonal() = -root;
    s.bottomRightCorner(nd, nd) = -rm.damping.topLeftCorner(nd, nd);
    Eigen::VectorXd tau(std::max(1, n - 1));
    {
        const int ilo = 1, ihi = n;
        int info = 0, lwork = -1;
        double query = 0.0;
        dgehrd_(&n, &ilo, &ihi, s.data(), &n, tau.data(), &query, &lwork, &info);
        lwork = std::max(1, static_cast<int>(query));
        std::vector<double> work(lwork);
        dgehrd_(&n, &ilo, &ihi, s.data(), &n, tau.data(), work.data(), &lwork, &info);
        if (info != 0) throw std::runtime_error("point receptance: dgehrd failed");
    }
    std::vector<Eigen::VectorXd> bt, ct;
    for (int p = 0; p < np; ++p) {
        Eigen::VectorXd b = Eigen::VectorXd::Zero(n), c = Eigen::VectorXd::Zero(n);
        b.tail(nd) = rows[p].dynamic;
        c.head(nd) = rows[p].dynamic.cwiseQuotient(root);
        applyQTransposed(s, tau, b);
        applyQTransposed(s, tau, c);
        bt.push_back(std::move(b));
        ct.push_back(std::move(c));
    }
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> hs(n, n);
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) hs(i, j) = j >= i - 1 ? s(i, j) : 0.0;
    s.resize(0, 0);
    HessenbergFrequencySolver solver(std::move(hs), std::move(bt), std::move(ct));
    for (size_t f = 0; f < omega.size(); ++f) {
        const std::vector<Complex> r = solver.solve(omega[f]);
        for (int p = 0; p < np; ++p) out(p, static_cast<Eigen::Index>(f)) += r[p];
    }
    return out;
}

} // namespace trackbed::track_subgrade
