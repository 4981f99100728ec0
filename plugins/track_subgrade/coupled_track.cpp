#include "plugins/track_subgrade/coupled_track.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <stdexcept>

namespace trackbed::track_subgrade {

double CoupledTrack::blendWeight(double x) const {
    if (!sectionLoaded) return 0.0;
    const double inside = std::min(x - sectionStart, sectionEnd - x);
    if (inside <= 0.0) return 0.0;
    if (inside >= blendLength) return 1.0;
    const double t = inside / blendLength;
    // Smoothstep 3t² − 2t³: C¹ at both ends of the ramp.
    return t * t * (3.0 - 2.0 * t);
}

namespace {

// Largest eigenvalue of a symmetric positive semi-definite matrix by power iteration (Golub &
// Van Loan, Matrix Computations, §8.2.1): ‖D v‖ for unit v converges to it from below; 1e-6
// relative is far finer than the stability check needs (it keeps a 10 % margin).
double largestEigenvalue(const Eigen::MatrixXd& D) {
    Eigen::VectorXd v = Eigen::VectorXd::Ones(D.rows()).normalized();
    double estimate = 0.0;
    for (int it = 0; it < 1000; ++it) {
        const Eigen::VectorXd w = D * v;
        const double norm = w.norm();
        if (!(norm > 0.0)) break;
        v = w / norm;
        const bool converged = std::abs(norm - estimate) <= 1e-6 * norm;
        estimate = norm;
        if (converged) break;
    }
    return estimate;
}

} // namespace

CoupledTrack prepareCoupledTrack(std::shared_ptr<const track::ReducedModel> reduced,
                                 double fastenerSpacing, bool modalDamping, ModelStore* store,
                                 int handoverBays, const std::string& cacheDir) {
    CoupledTrack ct;
    ct.reduced = reduced;
    const track::ReducedModel& rm = *reduced;
    const int nd = rm.dynamicCount;
    ct.dynamicCount = nd;
    ct.blendLength = handoverBays * fastenerSpacing;
    ct.omegaSquaredDynamic = rm.omegaSquared.head(nd);
    ct.dampingDiagonal = rm.damping.diagonal();
    ct.modalDamping = modalDamping || rm.dampingIsDiagonal;
    if (!ct.modalDamping) {
        const Eigen::MatrixXd D = rm.damping.topLeftCorner(nd, nd);
        // Rayleigh damping and dashpots project to a symmetric matrix; the product below
        // reads only the lower triangle, so anything else is an error of the reduction.
        if ((D - D.transpose()).norm() > 1e-12 * D.norm())
            throw std::runtime_error("reduced track damping is not symmetric");
        ct.dampingLowerSingle = D.triangularView<Eigen::Lower>().toDenseMatrix().cast<float>();
        ct.maxDampingRate = largestEigenvalue(D);
    }

    for (int r = 0; r < 2; ++r) {
        const auto& rail = rm.rails[r];
        const int nodes = static_cast<int>(rail.x.size());
        Eigen::MatrixXd cols(nd, 2 * nodes);
        for (int k = 0; k < nodes; ++k) {
            cols.col(2 * k) = rail.uzRows.row(k).head(nd).transpose();
            cols.col(2 * k + 1) = rail.thetaYRows.row(k).head(nd).transpose();
        }
        ct.railNodeColsDynamic[r] = std::move(cols);
    }

    ct.sectionStart = std::max(rm.railStart(0), rm.railStart(1));
    ct.sectionEnd = std::min(rm.railEnd(0), rm.railEnd(1));

    // Bounds for the integrators' stability check (framework/run/integrator_stability.h).
    ct.maxFrequency = nd > 0 ? std::sqrt(ct.omegaSquaredDynamic.maxCoeff()) : 0.0;
    // (the dense block's largest eigenvalue was taken above; a diagonal's is its largest entry)
    double dampingRate = nd > 0 ? ct.dampingDiagonal.head(nd).maxCoeff() : 0.0;
    dampingRate = std::max(dampingRate, ct.maxDampingRate);

    // The equivalent track's oscillators stay inside the section's bounds, so these are the
    // bounds of everything integrated; the max() below only guards that.
    ct.equivalent =
        equivalentTrackOfSection(rm, fastenerSpacing, ct.modalDamping, ct.maxFrequency, dampingRate, store, cacheDir);
    ct.maxFrequency = std::max(ct.maxFrequency, ct.equivalent.maxFrequency());
    ct.maxDampingRate = std::max(dampingRate, ct.equivalent.maxDampingRate());
    return ct;
}

} // namespace trackbed::track_subgrade
