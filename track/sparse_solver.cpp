// SparseCholesky: see sparse_solver.h.
#include "track/sparse_solver.h"

#include "common/input_error.h"

#include <cholmod.h>

#include <algorithm>
#include <cassert>
#include <string>

namespace trackbed::track {

namespace {
// Right-hand sides per CHOLMOD call: large enough for level-3 BLAS in the supernodal
// triangular solves (DESIGN.md: blocks of 200 cost 5–14 ms per load against 30–60 ms for
// one), small enough that CHOLMOD's two n × k workspaces stay modest.
constexpr Eigen::Index solveBlockColumns = 32;
} // namespace

struct SparseCholesky::Impl {
    cholmod_common common{};
    cholmod_factor* factor = nullptr;
    // Reused between calls so repeated block solves do not reallocate.
    cholmod_dense* solution = nullptr;
    cholmod_dense* workY = nullptr;
    cholmod_dense* workE = nullptr;
    int n = 0;
    Kind kind = Kind::positiveDefinite;
    int negativePivots = 0;

    explicit Impl(Kind k) : kind(k) {
        cholmod_start(&common);
        if (kind == Kind::positiveDefinite) {
            common.supernodal = CHOLMOD_SUPERNODAL;
        } else {
            // CHOLMOD factors indefinite matrices only as simplicial LDLᵀ (no pivoting).
            common.supernodal = CHOLMOD_SIMPLICIAL;
            common.final_ll = 0;
        }
        // Errors are reported by this class as exceptions; CHOLMOD's own printing is off.
        common.print = 0;
        common.error_handler = nullptr;
        // Stop at the first non-positive pivot instead of finishing a useless factor.
        common.quick_return_if_not_posdef = 1;
    }
    ~Impl() {
        freeFactor();
        cholmod_finish(&common);
    }
    void freeWork() {
        if (solution) cholmod_free_dense(&solution, &common);
        if (workY) cholmod_free_dense(&workY, &common);
        if (workE) cholmod_free_dense(&workE, &common);
    }
    void freeFactor() {
        freeWork();
        if (factor) cholmod_free_factor(&factor, &common);
        n = 0;
    }
};

SparseCholesky::SparseCholesky(Kind kind) : impl_(std::make_unique<Impl>(kind)) {}
SparseCholesky::~SparseCholesky() = default;
SparseCholesky::SparseCholesky(SparseCholesky&&) noexcept = default;
SparseCholesky& SparseCholesky::operator=(SparseCholesky&&) noexcept = default;

void SparseCholesky::factorize(const SparseMatrix& A) {
    if (A.rows() != A.cols())
        throw NumericalError("SparseCholesky::factorize: matrix is " + std::to_string(A.rows()) +
                             " x " + std::to_string(A.cols()) + ", expected square");
    Impl& m = *impl_;
    m.freeFactor();

    // CHOLMOD reads the compressed column arrays in place; copy only if A is not compressed.
    SparseMatrix compressedCopy;
    const SparseMatrix* source = &A;
    if (!A.isCompressed()) {
        compressedCopy = A;
        compressedCopy.makeCompressed();
        source = &compressedCopy;
    }
    cholmod_sparse view{};
    view.nrow = static_cast<size_t>(source->rows());
    view.ncol = static_cast<size_t>(source->cols());
    view.nzmax = static_cast<size_t>(source->nonZeros());
    view.p = const_cast<int*>(source->outerIndexPtr());
    view.i = const_cast<int*>(source->innerIndexPtr());
    view.nz = nullptr;
    view.x = const_cast<double*>(source->valuePtr());
    view.z = nullptr;
    view.stype = -1; // symmetric, lower triangle used, upper ignored
    view.itype = CHOLMOD_INT;
    view.xtype = CHOLMOD_REAL;
    view.dtype = CHOLMOD_DOUBLE;
    view.sorted = 1; // Eigen keeps inner indices sorted in compressed storage
    view.packed = 1;

    m.factor = cholmod_analyze(&view, &m.common);
    if (!m.factor || m.common.status < CHOLMOD_OK)
        throw NumericalError("SparseCholesky::factorize: symbolic analysis of a " +
                             std::to_string(A.rows()) + " x " + std::to_string(A.cols()) +
                             " matrix failed (CHOLMOD status " + std::to_string(m.common.status) +
                             ", out of memory or too large for 32-bit indices)");
    const int ok = cholmod_factorize(&view, m.factor, &m.common);
    if (m.kind == Kind::indefinite) {
        // LDLᵀ: only a zero (or non-finite) pivot stops it; count the negative ones.
        if (!ok || m.common.status < CHOLMOD_OK || m.factor->minor < m.factor->n ||
            m.factor->is_super || m.factor->is_ll) {
            const int status = m.common.status;
            const long n = static_cast<long>(m.factor->n);
            m.freeFactor();
            throw NumericalError("SparseCholesky::factorize: indefinite LDLᵀ of a " +
                                 std::to_string(n) + "-unknown matrix failed (CHOLMOD status " +
                                 std::to_string(status) +
                                 "): a zero pivot, i.e. a shift on an eigenvalue");
        }
        const int* p = static_cast<const int*>(m.factor->p);
        const double* x = static_cast<const double*>(m.factor->x);
        int negative = 0;
        // Simplicial LDLᵀ stores D on the diagonal: the first entry of each column.
        for (size_t j = 0; j < m.factor->n; ++j)
            if (x[p[j]] < 0.0) ++negative;
        m.negativePivots = negative;
        m.n = static_cast<int>(A.rows());
        return;
    }
    if (m.common.status == CHOLMOD_NOT_POSDEF || m.factor->minor < m.factor->n) {
        // L->minor is a column of the permuted matrix; Perm maps it back to A's numbering.
        const size_t permuted = m.factor->minor;
        const int* perm = static_cast<const int*>(m.factor->Perm);
        const long original = (perm && permuted < m.factor->n) ? perm[permuted] : -1;
        const long n = static_cast<long>(m.factor->n);
        m.freeFactor();
        throw NumericalError("SparseCholesky::factorize: matrix (" + std::to_string(n) +
                             " unknowns) is not positive definite: non-positive pivot at column " +
                             std::to_string(original) + " (step " + std::to_string(permuted) +
                             " of the fill-reducing order); an unconstrained rigid-body motion, "
                             "a zero or negative stiffness, or a shift above an eigenvalue");
    }
    if (!ok || m.common.status < CHOLMOD_OK) {
        const int status = m.common.status;
        m.freeFactor();
        throw NumericalError("SparseCholesky::factorize: numerical factorisation failed (CHOLMOD "
                             "status " + std::to_string(status) + ")");
    }
    m.n = static_cast<int>(A.rows());
}

void SparseCholesky::solveInto(const Eigen::MatrixXd& B, Eigen::MatrixXd& X) const {
    Impl& m = *impl_;
    if (!m.factor)
        throw NumericalError("SparseCholesky::solve: called before a successful factorize()");
    if (B.rows() != m.n)
        throw NumericalError("SparseCholesky::solve: right-hand side has " +
                             std::to_string(B.rows()) + " rows, the factor " + std::to_string(m.n));
    X.resize(B.rows(), B.cols());
    for (Eigen::Index c0 = 0; c0 < B.cols(); c0 += solveBlockColumns) {
        const Eigen::Index k = std::min(solveBlockColumns, B.cols() - c0);
        cholmod_dense rhs{};
        rhs.nrow = static_cast<size_t>(m.n);
        rhs.ncol = static_cast<size_t>(k);
        rhs.nzmax = rhs.nrow * rhs.ncol;
        rhs.d = rhs.nrow;
        rhs.x = const_cast<double*>(B.data() + c0 * B.rows());
        rhs.z = nullptr;
        rhs.xtype = CHOLMOD_REAL;
        rhs.dtype = CHOLMOD_DOUBLE;
        if (!cholmod_solve2(CHOLMOD_A, m.factor, &rhs, nullptr, &m.solution, nullptr, &m.workY,
                            &m.workE, &m.common))
            throw NumericalError("SparseCholesky::solve: CHOLMOD solve failed (status " +
                                 std::to_string(m.common.status) + ")");
        assert(m.solution->d == static_cast<size_t>(m.n));
        const double* xs = static_cast<const double*>(m.solution->x);
        std::copy(xs, xs + static_cast<size_t>(m.n) * static_cast<size_t>(k),
                  X.data() + c0 * X.rows());
    }
}

Eigen::MatrixXd SparseCholesky::solve(const Eigen::MatrixXd& B) const {
    Eigen::MatrixXd X;
    solveInto(B, X);
    return X;
}

// Each column block is copied into CHOLMOD's own solution buffer before it is written back, so
// the right-hand side and the result may be the same matrix.
void SparseCholesky::solveInPlace(Eigen::MatrixXd& BX) const { solveInto(BX, BX); }

Eigen::VectorXd SparseCholesky::solve(const Eigen::VectorXd& b) const {
    Eigen::MatrixXd X;
    solveInto(Eigen::MatrixXd(b), X);
    return X.col(0);
}

int SparseCholesky::negativePivots() const { return impl_->negativePivots; }

bool SparseCholesky::isFactorized() const { return impl_->factor != nullptr; }
int SparseCholesky::size() const { return impl_->n; }

std::size_t SparseCholesky::factorBytes() const {
    const cholmod_factor* L = impl_->factor;
    if (!L) return 0;
    if (L->is_super) {
        // x: the dense supernode blocks; s: row indices; super, pi, px: per-supernode offsets.
        return L->xsize * sizeof(double) + L->ssize * sizeof(int) +
               3 * (L->nsuper + 1) * sizeof(int) + 2 * L->n * sizeof(int);
    }
    return L->nzmax * (sizeof(double) + sizeof(int)) + 6 * L->n * sizeof(int);
}

double SparseCholesky::factorNonzeros() const {
    const cholmod_factor* L = impl_->factor;
    if (!L) return 0.0;
    return L->is_super ? static_cast<double>(L->xsize) : static_cast<double>(L->nzmax);
}

} // namespace trackbed::track
