// Load-dependent Ritz reduction; see model_reduction.h for the method.
#include "track/model_reduction.h"

#include "common/input_error.h"
#include "track/model_definition.h"
#include "track/refined_solve.h"
#include "track/sparse_solver.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace trackbed::track {

namespace {

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point t0) {
    return std::chrono::duration<double>(Clock::now() - t0).count();
}

// Columns per sparse-times-dense product: bounds the temporaries to n × 32 (a Krylov block
// has up to 200 columns; at 300 000 DOF each n × 200 temporary is 0.5 GB).
constexpr Eigen::Index chunkColumns = 32;
// Rows per block when a tall matrix is multiplied in place by a small one.
constexpr Eigen::Index chunkRows = 4096;

// The loaded DOFs in railDofIndex order: rail 0 nodes (uz, θy), then rail 1.
std::vector<int> railLoadDofs(const FullModel& full) {
    std::vector<int> dofs;
    for (int r = 0; r < 2; ++r) {
        const RailDofs& rail = full.rails[r];
        if (rail.uz.size() != rail.x.size() || rail.thetaY.size() != rail.x.size() ||
            rail.x.size() < 2)
            throw NumericalError("reduceModel: rail " + std::to_string(r) + " has " +
                                 std::to_string(rail.x.size()) + " node positions, " +
                                 std::to_string(rail.uz.size()) + " uz and " +
                                 std::to_string(rail.thetaY.size()) +
                                 " θy DOFs; expected at least 2 nodes with both DOFs free");
        for (size_t i = 0; i < rail.x.size(); ++i) {
            for (int dof : {rail.uz[i], rail.thetaY[i]}) {
                if (dof < 0 || dof >= full.dofCount)
                    throw NumericalError("reduceModel: rail " + std::to_string(r) + " node " +
                                         std::to_string(i) + " at x = " +
                                         formatValue(rail.x[i]) +
                                         " m has a fixed or invalid vertical DOF (" +
                                         std::to_string(dof) + "); rail nodes must be free");
                dofs.push_back(dof);
            }
        }
    }
    return dofs;
}

// Y = A X for a sparse A and a tall dense X, column chunk by chunk (keeps Eigen's
// temporaries small) and then Gram = Xᵀ (A X) if wanted.
Eigen::MatrixXd gram(const SparseMatrix& A, const Eigen::MatrixXd& X, const Eigen::MatrixXd& Y) {
    // Returns Xᵀ A Y.
    Eigen::MatrixXd G(X.cols(), Y.cols());
    Eigen::MatrixXd AY;
    for (Eigen::Index c0 = 0; c0 < Y.cols(); c0 += chunkColumns) {
        const Eigen::Index k = std::min(chunkColumns, Y.cols() - c0);
        AY.noalias() = A * Y.middleCols(c0, k);
        G.middleCols(c0, k).noalias() = X.transpose() * AY;
    }
    return G;
}

Eigen::MatrixXd symmetric(const Eigen::MatrixXd& A) { return 0.5 * (A + A.transpose()); }

// Rows `dofs` of a tall matrix.
Eigen::MatrixXd selectRows(const Eigen::MatrixXd& X, const std::vector<int>& dofs) {
    Eigen::MatrixXd out(static_cast<Eigen::Index>(dofs.size()), X.cols());
    for (size_t i = 0; i < dofs.size(); ++i) out.row(static_cast<Eigen::Index>(i)) = X.row(dofs[i]);
    return out;
}

// dst −= A B (or dst = A B) for a tall A (n rows) and a small B, row block by row block:
// Eigen's product packs a large part of a tall left operand at once (measured: half of a
// 150 000 × 1 084 matrix, 0.65 GB, for a 32-column B); by blocks of rows it packs at most
// one block, as fast (2.6 s against 3.2 s there).
template <typename Dst>
void subtractTallProduct(Dst&& dst, const Eigen::MatrixXd& A, const Eigen::MatrixXd& B) {
    for (Eigen::Index r0 = 0; r0 < A.rows(); r0 += chunkRows) {
        const Eigen::Index h = std::min(chunkRows, A.rows() - r0);
        dst.middleRows(r0, h).noalias() -= A.middleRows(r0, h) * B;
    }
}
template <typename Dst>
void assignTallProduct(Dst&& dst, const Eigen::MatrixXd& A, const Eigen::MatrixXd& B) {
    for (Eigen::Index r0 = 0; r0 < A.rows(); r0 += chunkRows) {
        const Eigen::Index h = std::min(chunkRows, A.rows() - r0);
        dst.middleRows(r0, h).noalias() = A.middleRows(r0, h) * B;
    }
}

// M-orthogonalises R against the M-orthonormal static block Q0 and the M-orthonormal blocks
// Z, one classical Gram–Schmidt pass. Each column is projected on its own, so the work goes
// chunk by chunk of columns (temporaries n × chunkColumns).
void orthogonalise(const SparseMatrix& M, const Eigen::MatrixXd& Q0,
                   const std::vector<Eigen::MatrixXd>& Z, Eigen::MatrixXd& R) {
    Eigen::MatrixXd MR;
    for (Eigen::Index c0 = 0; c0 < R.cols(); c0 += chunkColumns) {
        const Eigen::Index k = std::min(chunkColumns, R.cols() - c0);
        auto Rc = R.middleCols(c0, k);
        MR.noalias() = M * Rc;
        const Eigen::MatrixXd cx = Q0.transpose() * MR;
        subtractTallProduct(Rc, Q0, cx);
        for (const Eigen::MatrixXd& z : Z) {
            const Eigen::MatrixXd c = z.transpose() * MR;
            subtractTallProduct(Rc, z, c);
        }
    }
}

// R ← R W in place (W: R.cols() × k with k ≤ R.cols()), row block by row block, so no second
// n-row matrix is held.
void multiplyInPlace(Eigen::MatrixXd& R, const Eigen::MatrixXd& W) {
    const Eigen::Index k = W.cols();
    Eigen::MatrixXd rows;
    for (Eigen::Index r0 = 0; r0 < R.rows(); r0 += chunkRows) {
        const Eigen::Index h = std::min(chunkRows, R.rows() - r0);
        rows.noalias() = R.middleRows(r0, h) * W;
        R.block(r0, 0, h, k) = rows;
    }
    R.conservativeResize(Eigen::NoChange, k);
}

// The upper Cholesky factor U of the mass Gram of X (XᵀMX = UᵀU), for Cholesky-QR.
Eigen::LLT<Eigen::MatrixXd> massGramFactor(const SparseMatrix& M, const Eigen::MatrixXd& X) {
    Eigen::LLT<Eigen::MatrixXd> chol(symmetric(gram(M, X, X)));
    if (chol.info() != Eigen::Success)
        throw NumericalError("reduceModel: the static responses to rail-node loads are "
                             "numerically dependent (mass Gram not positive definite)");
    return chol;
}

// How many of the coordinates (ω² increasing) are dynamic: those up to the widest gap between
// neighbouring Ritz frequencies f_i < f_{i+1} (widest by ratio) whose lower end lies in
// [(1 − window) f_c, f_c]; if no Ritz frequency lies there, all up to f_c (that gap then spans
// the whole window). The Ritz values move with the round-off of the build; a split at f_c itself
// would move a coordinate lying close to f_c from one side to the other, a split in the widest
// gap moves only if round-off closes that gap (docs/reduction.md, "Reproducibility").
int dynamicCoordinateCount(const Eigen::VectorXd& omegaSquared, double cutoffHz, double window) {
    if (!(window >= 0.0 && window < 1.0))
        throw NumericalError("reduceModel: cut-off gap window " + formatValue(window) +
                             "; expected a fraction in [0, 1)");
    const double top = std::pow(2.0 * M_PI * cutoffHz, 2);
    const double bottom = std::pow(2.0 * M_PI * cutoffHz * (1.0 - window), 2);
    const double* w = omegaSquared.data();
    const int m = static_cast<int>(omegaSquared.size());
    const int plain = static_cast<int>(std::upper_bound(w, w + m, top) - w);
    int best = plain;
    double widest = 0.0;
    for (int i = plain - 1; i >= 0 && w[i] >= bottom; --i) {
        const double ratio = i + 1 < m ? w[i + 1] / w[i] : std::numeric_limits<double>::infinity();
        if (ratio > widest) {
            widest = ratio;
            best = i + 1;
        }
    }
    return best;
}

// The DOFs where a sparse matrix has entries (its column support).
std::vector<int> columnSupport(const SparseMatrix& A) {
    std::vector<int> cols;
    for (int c = 0; c < A.outerSize(); ++c) {
        bool any = false;
        for (SparseMatrix::InnerIterator it(A, c); it; ++it)
            if (it.value() != 0.0) any = true;
        if (any) cols.push_back(c);
    }
    return cols;
}

} // namespace

std::string ReductionSettings::describe() const {
    std::ostringstream s;
    s.precision(17);
    s << "krylovBlocks=" << krylovBlocks << "\nkrylovBlockSize=" << krylovBlockSize
      << "\ndeflationTolerance=" << deflationTolerance << "\ndynamicCutoffHz=" << dynamicCutoffHz
      << "\ncutoffGapWindow=" << cutoffGapWindow
      << "\nshiftFrequenciesHz=";
    for (double f : shiftFrequenciesHz) s << f << " ";
    s << "\n";
    return s.str();
}

ReducedModel reduceModel(const FullModel& full, const ReductionSettings& settings,
                         ReductionStatistics* statistics) {
    const auto tStart = Clock::now();
    ReductionStatistics stats;
    const Eigen::Index n = full.dofCount;
    if (full.stiffness.rows() != n || full.mass.rows() != n)
        throw NumericalError("reduceModel: K is " + std::to_string(full.stiffness.rows()) +
                             " and M " + std::to_string(full.mass.rows()) + " rows, dofCount " +
                             std::to_string(n));
    const std::vector<int> loaded = railLoadDofs(full);
    const Eigen::Index m0 = static_cast<Eigen::Index>(loaded.size());

    // 1. Static block X0 = K⁻¹ F, F = unit loads on the rail-node DOFs, each solve refined
    //    (track/refined_solve.h).
    auto t0 = Clock::now();
    SparseCholesky kFactor;
    kFactor.factorize(full.stiffness);
    stats.factorSeconds = secondsSince(t0);
    stats.factorBytes = kFactor.factorBytes();
    t0 = Clock::now();
    Eigen::MatrixXd X0(n, m0);
    {
        Eigen::MatrixXd F, Xc;
        for (Eigen::Index c0 = 0; c0 < m0; c0 += chunkColumns) {
            const Eigen::Index k = std::min(chunkColumns, m0 - c0);
            F.setZero(n, k);
            for (Eigen::Index j = 0; j < k; ++j) F(loaded[c0 + j], j) = 1.0;
            stats.refinementSteps += solveRefined(kFactor, full.stiffness, F, Xc);
            X0.middleCols(c0, k) = Xc;
        }
    }
    // Full-order static flexibility at the rail DOFs, G_F = Fᵀ K⁻¹ F (exact, symmetric), and
    // the full-order static probe response to each unit rail-node load.
    const Eigen::MatrixXd railFlexibility = symmetric(selectRows(X0, loaded));
    const Eigen::Index probes = static_cast<Eigen::Index>(full.probes.size());
    SparseMatrix uzRecovery;
    Eigen::MatrixXd probeStaticStress, probeStaticUz;
    if (probes > 0) {
        // The uz rows of the probe displacement matrix (rows 3p + 2).
        SparseMatrix pick(probes, full.probeDisplacement.rows());
        for (Eigen::Index p = 0; p < probes; ++p) pick.insert(p, 3 * p + 2) = 1.0;
        uzRecovery = pick * full.probeDisplacement;
        probeStaticStress = full.probeStressZZ * X0;
        probeStaticUz = uzRecovery * X0;
    }

    // The basis holds, in place of X0, an M-orthonormal basis of the same span solved for
    // directly: Q0 = K⁻¹ (F W). The static responses to neighbouring rail-node loads are nearly
    // parallel (the mass Gram of the unit-M-norm columns has a condition number of order 1e11
    // on the test tracks), so X0 in double precision fixes its own span only to about 1e-10,
    // and any combination of its columns (Gram–Schmidt against it, Rayleigh–Ritz with its
    // Gram) loses as much; the Krylov blocks grown from it amplify that by orders of magnitude
    // (docs/reduction.md, "Reproducibility"). Q0's columns are solved for one by one, each to
    // working precision, and are nearly orthogonal, so their span is as accurate as a solve.
    // W: Cholesky-QR of X0 in the M inner product after scaling its columns to unit M-norm
    // (Q = X0 D U⁻¹ with (X0 D)ᵀ M (X0 D) = UᵀU); the same W applied to F, solved, and one
    // more Cholesky-QR pass of the nearly orthonormal result restores orthonormality to
    // round-off (the pair is CholeskyQR2: Fukaya, Nakatsukasa, Yanagisawa, Yamamoto 2014).
    Eigen::MatrixXd W;
    {
        const Eigen::VectorXd norms = symmetric(gram(full.mass, X0, X0)).diagonal().cwiseSqrt();
        for (Eigen::Index j = 0; j < m0; ++j) X0.col(j) /= norms[j];
        W = norms.cwiseInverse().asDiagonal();
        massGramFactor(full.mass, X0).matrixU().solveInPlace<Eigen::OnTheRight>(W);
    }
    {
        Eigen::MatrixXd FW, Xc;
        for (Eigen::Index c0 = 0; c0 < m0; c0 += chunkColumns) {
            const Eigen::Index k = std::min(chunkColumns, m0 - c0);
            FW.setZero(n, k);
            for (Eigen::Index i = 0; i < m0; ++i) FW.row(loaded[i]) = W.row(i).segment(c0, k);
            stats.refinementSteps += solveRefined(kFactor, full.stiffness, FW, Xc);
            X0.middleCols(c0, k) = Xc;
        }
        const Eigen::LLT<Eigen::MatrixXd> chol = massGramFactor(full.mass, X0);
        chol.matrixU().solveInPlace<Eigen::OnTheRight>(X0);
        chol.matrixU().solveInPlace<Eigen::OnTheRight>(W);
    }
    // K Q0 = F W, so Q0ᵀ K Q0 = (rows of Q0 at the loaded DOFs)ᵀ W: K's projection without a
    // sparse product (K's largest entries, the fasteners' roll springs, are 1e5 times its
    // median diagonal entry; in a product they would swamp the soil's share in round-off).
    const Eigen::MatrixXd K00 = symmetric(selectRows(X0, loaded).transpose() * W);
    stats.staticVectors = static_cast<int>(m0);
    stats.staticSolveSeconds = secondsSince(t0);
    t0 = Clock::now();

    // 2. Krylov blocks, at each shift σ_j = (2π f_j)²: X ← (K − σ_j M)⁻¹ M X. Shift 0 is the
    //    classical load-dependent Ritz sequence; shifts inside the band make the basis
    //    reproduce the frequency response there (rational Krylov: Ruhe 1994), which shift 0
    //    alone approaches only slowly when the spectrum below the band is dense.
    std::vector<Eigen::MatrixXd> Z;
    std::vector<double> shifts = settings.shiftFrequenciesHz;
    if (shifts.empty()) shifts.push_back(0.0);
    if (settings.krylovBlocks > 0 && settings.krylovBlockSize > 0) {
        // Start: the lowest Ritz vectors of the static block (most of the dynamic content).
        Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> ritz0(K00);
        if (ritz0.info() != Eigen::Success)
            throw NumericalError("reduceModel: Rayleigh–Ritz of the static block failed");
        const Eigen::Index b0 = std::min<Eigen::Index>(settings.krylovBlockSize, m0);
        // Work space of one block: R (n × block size) and chunk temporaries. The start of a
        // block is the previous block, read where it is stored in Z (no copy).
        Eigen::MatrixXd R, MS;
        // start points into Z: no reallocation of Z while a block reads it.
        Z.reserve(static_cast<size_t>(settings.krylovBlocks) * shifts.size());
        for (double fHz : shifts) {
            if (!(fHz >= 0.0) || !std::isfinite(fHz))
                throw NumericalError("reduceModel: shift frequency " + formatValue(fHz) +
                                     " Hz; expected a finite value ≥ 0");
            const double sigma = std::pow(2.0 * M_PI * fHz, 2);
            SparseCholesky shifted(SparseCholesky::Kind::indefinite);
            const SparseCholesky* solver = &kFactor;
            if (sigma > 0.0) {
                const auto tf = Clock::now();
                shifted.factorize(SparseMatrix(full.stiffness - sigma * full.mass));
                stats.shiftFactorSeconds += secondsSince(tf);
                stats.shiftFactorBytes = std::max(stats.shiftFactorBytes, shifted.factorBytes());
                solver = &shifted;
            }
            // The first block starts from X0 V (V: the lowest Ritz vectors of the static
            // block), formed chunk by chunk inside M X0 V, never as a whole n × b0 matrix.
            const Eigen::MatrixXd V0 = ritz0.eigenvectors().leftCols(b0);
            const Eigen::MatrixXd* start = nullptr;
            for (int block = 0; block < settings.krylovBlocks; ++block) {
                const Eigen::Index cols = start ? start->cols() : b0;
                R.resize(n, cols);
                Eigen::MatrixXd S;
                for (Eigen::Index c0 = 0; c0 < cols; c0 += chunkColumns) {
                    const Eigen::Index k = std::min(chunkColumns, cols - c0);
                    if (start) {
                        R.middleCols(c0, k).noalias() = full.mass * start->middleCols(c0, k);
                    } else {
                        S.resize(n, k);
                        assignTallProduct(S, X0, V0.middleCols(c0, k));
                        R.middleCols(c0, k).noalias() = full.mass * S;
                    }
                }
                if (sigma > 0.0) MS = R; // kept for the residual check below
                solver->solveInPlace(R);
                if (sigma > 0.0) {
                    // No pivoting in the indefinite factor: check the residual of the solve.
                    const double res = (full.stiffness * R - sigma * (full.mass * R) - MS).norm();
                    if (!(res <= 1e-6 * MS.norm()))
                        throw NumericalError("reduceModel: shifted solve at " + formatValue(fHz) +
                                             " Hz has relative residual " +
                                             formatValue(res / MS.norm()) +
                                             " (unstable LDLᵀ pivots); choose another shift");
                }
                MS.resize(0, 0);
                // Unit M-norm columns, so residual norms below are fractions of the original.
                const Eigen::VectorXd norms = gram(full.mass, R, R).diagonal().cwiseSqrt();
                for (Eigen::Index j = 0; j < R.cols(); ++j) R.col(j) /= norms[j];
                // Classical Gram–Schmidt twice is enough for orthogonality to round-off
                // (Giraud, Langou, Rozložník 2005).
                orthogonalise(full.mass, X0, Z, R);
                orthogonalise(full.mass, X0, Z, R);
                // Principal directions of what is left; drop those below the tolerance.
                Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> residual(
                    symmetric(gram(full.mass, R, R)));
                const Eigen::VectorXd& sigmaR = residual.eigenvalues(); // increasing
                const double floor = settings.deflationTolerance * settings.deflationTolerance;
                Eigen::Index keep = 0;
                while (keep < sigmaR.size() && sigmaR[sigmaR.size() - 1 - keep] > floor &&
                       keep < settings.krylovBlockSize)
                    ++keep;
                stats.deflatedVectors += static_cast<int>(R.cols() - keep);
                if (keep == 0) break;
                const Eigen::MatrixXd V = residual.eigenvectors().rightCols(keep);
                const Eigen::VectorXd sc = sigmaR.tail(keep).cwiseSqrt().cwiseInverse();
                multiplyInPlace(R, V * sc.asDiagonal());
                Eigen::MatrixXd Znew = std::move(R);
                R = Eigen::MatrixXd();
                // One more pass and a Cholesky-QR: the kept directions were small residuals,
                // so restore orthogonality and unit M-norm to round-off.
                orthogonalise(full.mass, X0, Z, Znew);
                const Eigen::LLT<Eigen::MatrixXd> zz(symmetric(gram(full.mass, Znew, Znew)));
                if (zz.info() != Eigen::Success) {
                    // Only round-off was left (the space is exhausted): end this sequence.
                    stats.deflatedVectors += static_cast<int>(Znew.cols());
                    break;
                }
                zz.matrixU().solveInPlace<Eigen::OnTheRight>(Znew);
                stats.krylovVectors += static_cast<int>(Znew.cols());
                Z.push_back(std::move(Znew));
                start = &Z.back();
                ++stats.krylovBlocksDone;
            }
        }
    }
    stats.krylovSeconds = secondsSince(t0);
    kFactor = SparseCholesky(); // no more solves: release the factor before Rayleigh–Ritz

    // 3. Rayleigh–Ritz on [Q0 | Z]. The basis is M-orthonormal to round-off (above), so the
    //    projected mass matrix is the identity and only K needs products. The blocks are kept
    //    apart (no n × m copy of the basis).
    t0 = Clock::now();
    Eigen::Index mz = 0;
    std::vector<Eigen::Index> zOffset;
    for (const auto& z : Z) {
        zOffset.push_back(mz);
        mz += z.cols();
    }
    const Eigen::Index m = m0 + mz;
    Eigen::MatrixXd Kr = Eigen::MatrixXd::Zero(m, m);
    Kr.topLeftCorner(m0, m0) = K00;
    if (mz > 0) {
        Eigen::MatrixXd KZ;
        for (size_t b = 0; b < Z.size(); ++b) {
            const Eigen::MatrixXd& zb = Z[b];
            // Q0ᵀ K Z = (K Q0)ᵀ Z = Wᵀ Fᵀ Z: rows of Z at the loaded DOFs.
            Kr.block(0, m0 + zOffset[b], m0, zb.cols()) = W.transpose() * selectRows(zb, loaded);
            for (Eigen::Index c0 = 0; c0 < zb.cols(); c0 += chunkColumns) {
                const Eigen::Index k = std::min(chunkColumns, zb.cols() - c0);
                KZ.noalias() = full.stiffness * zb.middleCols(c0, k);
                for (size_t a = 0; a <= b; ++a)
                    Kr.block(m0 + zOffset[a], m0 + zOffset[b] + c0, Z[a].cols(), k).noalias() =
                        Z[a].transpose() * KZ;
            }
        }
        Kr = Eigen::MatrixXd(Kr.selfadjointView<Eigen::Upper>());
    }
    Kr = symmetric(Kr);
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> ritz(Kr);
    if (ritz.info() != Eigen::Success)
        throw NumericalError("reduceModel: final Rayleigh–Ritz (" + std::to_string(m) +
                             " vectors) failed: the basis is numerically dependent");
    const Eigen::VectorXd lambda = ritz.eigenvalues();
    const Eigen::MatrixXd& Y = ritz.eigenvectors(); // Yᵀ Y = I, Yᵀ Kr Y = diag(λ)
    if (lambda[0] <= 0.0)
        throw NumericalError("reduceModel: non-positive Ritz value " + formatValue(lambda[0]));

    // Rows of Φ = [Q0 | Z] Y at a set of DOFs (Q0 is held in X0).
    auto basisRows = [&](const std::vector<int>& dofs) {
        Eigen::MatrixXd B(static_cast<Eigen::Index>(dofs.size()), m);
        B.leftCols(m0) = selectRows(X0, dofs);
        for (size_t b = 0; b < Z.size(); ++b)
            B.middleCols(m0 + zOffset[b], Z[b].cols()) = selectRows(Z[b], dofs);
        return B;
    };
    // S Φ for a sparse recovery matrix S (rows × n).
    auto recoveryRows = [&](const SparseMatrix& S) {
        Eigen::MatrixXd B(S.rows(), m);
        B.leftCols(m0) = S * X0;
        for (size_t b = 0; b < Z.size(); ++b)
            B.middleCols(m0 + zOffset[b], Z[b].cols()) = S * Z[b];
        return B;
    };

    ReducedModel red;
    red.omegaSquared = lambda;
    red.dynamicCount =
        dynamicCoordinateCount(lambda, settings.dynamicCutoffHz, settings.cutoffGapWindow);
    const int nd = red.dynamicCount;

    const Eigen::MatrixXd U = basisRows(loaded) * Y; // rail DOFs × m, railDofIndex order
    int offset = 0;
    for (int r = 0; r < 2; ++r) {
        const RailDofs& src = full.rails[r];
        ReducedModel::Rail& dst = red.rails[r];
        const int nodes = static_cast<int>(src.x.size());
        dst.y = src.y;
        dst.zTop = src.zTop;
        dst.x = src.x;
        dst.uzRows.resize(nodes, m);
        dst.thetaYRows.resize(nodes, m);
        for (int i = 0; i < nodes; ++i) {
            dst.uzRows.row(i) = U.row(offset + 2 * i);
            dst.thetaYRows.row(i) = U.row(offset + 2 * i + 1);
        }
        offset += 2 * nodes;
    }

    red.probes = full.probes;
    if (probes > 0) {
        red.probeStressZZRows = recoveryRows(full.probeStressZZ) * Y;
        red.probeDisplacementZRows = recoveryRows(uzRecovery) * Y;
    } else {
        red.probeStressZZRows.resize(0, m);
        red.probeDisplacementZRows.resize(0, m);
    }

    // Damping of the dynamic coordinates: Rayleigh part is diagonal in the Ritz basis, and so
    // is the constant-ratio form, 2 ζ ω_i on each coordinate.
    red.damping = Eigen::MatrixXd::Zero(nd, nd);
    for (int i = 0; i < nd; ++i)
        red.damping(i, i) = full.constantDampingRatio > 0.0
                                ? 2.0 * full.constantDampingRatio * std::sqrt(lambda[i])
                                : full.rayleighAlpha + full.rayleighBeta * lambda[i];
    red.dampingIsDiagonal = true;
    if (nd > 0 && full.extraDamping.nonZeros() > 0) {
        const std::vector<int> support = columnSupport(full.extraDamping);
        if (!support.empty()) {
            // Φ_dᵀ C_extra Φ_d using only the DOFs C_extra touches.
            std::vector<int> where(static_cast<size_t>(n), -1);
            for (size_t i = 0; i < support.size(); ++i) where[support[i]] = static_cast<int>(i);
            std::vector<Eigen::Triplet<double>> t;
            for (int c : support)
                for (SparseMatrix::InnerIterator it(full.extraDamping, c); it; ++it)
                    if (where[it.row()] >= 0) t.emplace_back(where[it.row()], where[c], it.value());
            SparseMatrix Cs(static_cast<Eigen::Index>(support.size()),
                            static_cast<Eigen::Index>(support.size()));
            Cs.setFromTriplets(t.begin(), t.end());
            const Eigen::MatrixXd Pd = basisRows(support) * Y.leftCols(nd);
            red.damping += symmetric(Pd.transpose() * (Cs * Pd));
            red.dampingIsDiagonal = false;
        }
    }

    // Quasi-static flexibilities = exact static flexibility − dynamic coordinates' share.
    const Eigen::VectorXd invLambdaD = lambda.head(nd).cwiseInverse();
    const Eigen::MatrixXd Ud = U.leftCols(nd);
    red.quasiStaticRailFlexibility =
        symmetric(railFlexibility - Ud * invLambdaD.asDiagonal() * Ud.transpose());
    if (probes > 0) {
        red.quasiStaticProbeStressZZ =
            probeStaticStress -
            red.probeStressZZRows.leftCols(nd) * invLambdaD.asDiagonal() * Ud.transpose();
        red.quasiStaticProbeDisplacementZ =
            probeStaticUz -
            red.probeDisplacementZRows.leftCols(nd) * invLambdaD.asDiagonal() * Ud.transpose();
    } else {
        red.quasiStaticProbeStressZZ.resize(0, m0);
        red.quasiStaticProbeDisplacementZ.resize(0, m0);
    }

    red.hash = reducedModelDefinition(full.definition, settings).key;
    red.method = "load-dependent Ritz, " + std::to_string(m0) + " static + " +
                 std::to_string(stats.krylovVectors) + " Krylov (" +
                 std::to_string(Z.size()) + " blocks at " + std::to_string(shifts.size()) +
                 " shifts), " + std::to_string(nd) +
                 " dynamic <= " + formatValue(settings.dynamicCutoffHz) + " Hz";
    stats.rayleighRitzSeconds = secondsSince(t0);
    stats.totalSeconds = secondsSince(tStart);
    if (statistics) *statistics = stats;
    return red;
}

} // namespace trackbed::track
