#include "plugins/track_subgrade/probe_tensor_batch.h"

#include <stdexcept>

// BLAS (reference interface): C = α op(A) op(B) + β C, column-major.
extern "C" void dgemm_(const char* transa, const char* transb, const int* m, const int* n,
                       const int* k, const double* alpha, const double* a, const int* lda,
                       const double* b, const int* ldb, const double* beta, double* c,
                       const int* ldc);

namespace trackbed::track_subgrade {

namespace {

// Strain rows equal to C · stress rows up to the round-off of the reduction's products
// (relative 1e-13 or so); a probe on an interface of two materials is off by O(1) (its rows
// are the mean of two elements with different C). 1e-9 separates the two by four orders
// either way.
constexpr double kComplianceResidual = 1e-9;

// Columns of the input buffer: a block of this many samples reads the rows once. 64 takes
// OpenBLAS's dgemm to its full speed on a 1 300 × 1 200 matrix (measured: 78 µs per sample
// against 344 µs for the matrix–vector product on one core).
constexpr int kBlockSamples = 64;

void multiply(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, int columns, Eigen::MatrixXd& c) {
    const int m = static_cast<int>(a.rows()), k = static_cast<int>(a.cols());
    c.resize(m, columns);
    if (m == 0 || columns == 0) return;
    const double one = 1.0, zero = 0.0;
    const int lda = m, ldb = static_cast<int>(b.rows()), ldc = m;
    dgemm_("N", "N", &m, &columns, &k, &one, a.data(), &lda, b.data(), &ldb, &zero, c.data(), &ldc);
}

} // namespace

ProbeTensorBatch::ProbeTensorBatch(const track::ReducedModel& model, int dynamicCount)
    : dynamicCount_(dynamicCount) {
    const Eigen::Index rows = model.probeStressRows.rows();
    if (rows == 0 || model.probeStrainRows.rows() != rows) return;
    if (rows % 6 != 0 || dynamicCount > model.probeStressRows.cols())
        throw std::logic_error("ProbeTensorBatch: tensor rows do not match the model");
    const Eigen::Index nf = model.quasiStaticProbeStress.cols();
    stressRows_.resize(rows, dynamicCount + nf);
    stressRows_ << model.probeStressRows.leftCols(dynamicCount), model.quasiStaticProbeStress;
    Eigen::MatrixXd strain(rows, dynamicCount + nf);
    strain << model.probeStrainRows.leftCols(dynamicCount), model.quasiStaticProbeStrain;

    const int probes = static_cast<int>(rows / 6);
    compliance_.assign(probes, Eigen::Matrix<double, 6, 6>::Zero());
    for (int p = 0; p < probes; ++p) {
        const Eigen::MatrixXd s = stressRows_.middleRows(6 * p, 6);
        const Eigen::MatrixXd e = strain.middleRows(6 * p, 6);
        // Least squares C sᵀ… : Cᵀ = argmin ‖sᵀ Cᵀ − eᵀ‖ over the columns.
        const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(s.transpose());
        bool exact = qr.rank() == 6;
        if (exact) {
            const Eigen::Matrix<double, 6, 6> c = qr.solve(e.transpose()).transpose();
            exact = (e - c * s).norm() <= kComplianceResidual * e.norm();
            if (exact) compliance_[p] = c;
        }
        if (!exact) rowProbes_.push_back(p);
    }
    strainRows_.resize(6 * static_cast<Eigen::Index>(rowProbes_.size()), strain.cols());
    for (size_t i = 0; i < rowProbes_.size(); ++i)
        strainRows_.middleRows(6 * static_cast<Eigen::Index>(i), 6) = strain.middleRows(6 * rowProbes_[i], 6);
    inputs_.resize(stressRows_.cols(), kBlockSamples);
}

void ProbeTensorBatch::add(const Eigen::VectorXd& qd, const Eigen::VectorXd& railLoads) {
    if (!hasTensors()) return;
    if (qd.size() != dynamicCount_ || railLoads.size() != inputs_.rows() - dynamicCount_)
        throw std::logic_error("ProbeTensorBatch: a sample of another model's size");
    if (pending_ == inputs_.cols()) inputs_.conservativeResize(Eigen::NoChange, 2 * inputs_.cols());
    inputs_.col(pending_).head(dynamicCount_) = qd;
    inputs_.col(pending_).tail(railLoads.size()) = railLoads;
    ++pending_;
}

void ProbeTensorBatch::complete(Eigen::MatrixXd& stress, Eigen::MatrixXd& strain) {
    multiply(stressRows_, inputs_, pending_, stress);
    Eigen::MatrixXd own;
    multiply(strainRows_, inputs_, pending_, own);
    strain.resize(stress.rows(), pending_);
    const int probes = static_cast<int>(compliance_.size());
    for (int p = 0, r = 0; p < probes; ++p) {
        if (r < static_cast<int>(rowProbes_.size()) && rowProbes_[r] == p) {
            strain.middleRows(6 * p, 6) = own.middleRows(6 * r, 6);
            ++r;
        } else {
            strain.middleRows(6 * p, 6).noalias() = compliance_[p] * stress.middleRows(6 * p, 6);
        }
    }
    pending_ = 0;
}

} // namespace trackbed::track_subgrade
