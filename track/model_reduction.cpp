// Load-dependent Ritz reduction; see model_reduction.h for the method.
#include "track/model_reduction.h"

#include "common/input_error.h"
#include "track/model_definition.h"
#include "track/refined_solve.h"
#include "track/sparse_solver.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <chrono>
#include <functional>
#include <cmath>
#include <limits>
#include <stdexcept>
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


// Step 1 of the method: the static block, and the full-order statics the quasi-static part
// is computed from.
struct StaticBlock {
    std::vector<int> loaded;          ///< the rail-node DOFs F loads, railDofIndex order
    Eigen::MatrixXd Q0;               ///< n × m0, M-orthonormal, span K⁻¹F
    Eigen::MatrixXd W;                ///< K Q0 = F W
    Eigen::MatrixXd K00;              ///< Q0ᵀ K Q0
    Eigen::MatrixXd railFlexibility;  ///< Fᵀ K⁻¹ F, exact
    SparseMatrix uzRecovery;          ///< the uz rows of the probe displacement recovery
    Eigen::MatrixXd probeStaticStress, probeStaticUz; ///< probes × m0: response to F
    Eigen::MatrixXd probeStaticTensor, probeStaticStrain; ///< 6·probes × m0: response to F
    Eigen::MatrixXd fieldStaticDisplacement, fieldStaticStress, fieldStaticStressZZ; ///< fields: response to F
};

// X = K⁻¹ B, B = F (unit loads on the `loaded` DOFs, one column each) or B = F W with
// `weights` W; chunk by chunk of columns, each solve refined (track/refined_solve.h).
Eigen::MatrixXd solveRailLoads(const SparseCholesky& kFactor, const SparseMatrix& K,
                               const std::vector<int>& loaded, const Eigen::MatrixXd* weights,
                               ReductionStatistics& stats) {
    const Eigen::Index n = K.rows(), m0 = static_cast<Eigen::Index>(loaded.size());
    Eigen::MatrixXd X(n, m0), B, Xc;
    for (Eigen::Index c0 = 0; c0 < m0; c0 += chunkColumns) {
        const Eigen::Index k = std::min(chunkColumns, m0 - c0);
        B.setZero(n, k);
        if (weights) {
            for (Eigen::Index i = 0; i < m0; ++i) B.row(loaded[i]) = weights->row(i).segment(c0, k);
        } else {
            for (Eigen::Index j = 0; j < k; ++j) B(loaded[c0 + j], j) = 1.0;
        }
        stats.refinementSteps += solveRefined(kFactor, K, B, Xc);
        X.middleCols(c0, k) = Xc;
    }
    return X;
}

// Full-order static flexibility at the rail DOFs, G_F = Fᵀ K⁻¹ F (exact, symmetric), and the
// full-order static probe response to each unit rail-node load, from X0 = K⁻¹ F.
void fullOrderStatics(const FullModel& full, const Eigen::MatrixXd& X0, StaticBlock& s) {
    s.railFlexibility = symmetric(selectRows(X0, s.loaded));
    if (!full.fieldPoints.points.empty()) {
        s.fieldStaticDisplacement = full.fieldDisplacement * X0;
        s.fieldStaticStress = full.fieldStress * X0;
        s.fieldStaticStressZZ = full.fieldStressZZ * X0;
    }
    const Eigen::Index probes = static_cast<Eigen::Index>(full.probes.size());
    if (probes == 0) return;
    // The uz rows of the probe displacement matrix (rows 3p + 2).
    SparseMatrix pick(probes, full.probeDisplacement.rows());
    for (Eigen::Index p = 0; p < probes; ++p) pick.insert(p, 3 * p + 2) = 1.0;
    s.uzRecovery = pick * full.probeDisplacement;
    s.probeStaticStress = full.probeStressZZ * X0;
    s.probeStaticUz = s.uzRecovery * X0;
    s.probeStaticTensor = full.probeStress * X0;
    s.probeStaticStrain = full.probeStrain * X0;
}

// The basis holds, in place of X0, an M-orthonormal basis of the same span solved for
// directly: Q0 = K⁻¹ (F W). The static responses to neighbouring rail-node loads are nearly
// parallel (the mass Gram of the unit-M-norm columns has a condition number of order 1e11 on
// the test tracks), so X0 in double precision fixes its own span only to about 1e-10, and any
// combination of its columns (Gram–Schmidt against it, Rayleigh–Ritz with its Gram) loses as
// much; the Krylov blocks grown from it amplify that by orders of magnitude
// (docs/reduction.md, "Reproducibility"). Q0's columns are solved for one by one, each to
// working precision, and are nearly orthogonal, so their span is as accurate as a solve.
// W: Cholesky-QR of X0 in the M inner product after scaling its columns to unit M-norm
// (Q = X0 D U⁻¹ with (X0 D)ᵀ M (X0 D) = UᵀU); the same W applied to F, solved, and one more
// Cholesky-QR pass of the nearly orthonormal result restores orthonormality to round-off (the
// pair is CholeskyQR2: Fukaya, Nakatsukasa, Yanagisawa, Yamamoto 2014). X0 is overwritten.
void orthonormalStaticBlock(const FullModel& full, const SparseCholesky& kFactor,
                            Eigen::MatrixXd& X0, StaticBlock& s, ReductionStatistics& stats) {
    const Eigen::Index m0 = X0.cols();
    const Eigen::VectorXd norms = symmetric(gram(full.mass, X0, X0)).diagonal().cwiseSqrt();
    for (Eigen::Index j = 0; j < m0; ++j) X0.col(j) /= norms[j];
    s.W = norms.cwiseInverse().asDiagonal();
    massGramFactor(full.mass, X0).matrixU().solveInPlace<Eigen::OnTheRight>(s.W);
    X0.resize(0, 0);
    s.Q0 = solveRailLoads(kFactor, full.stiffness, s.loaded, &s.W, stats);
    const Eigen::LLT<Eigen::MatrixXd> chol = massGramFactor(full.mass, s.Q0);
    chol.matrixU().solveInPlace<Eigen::OnTheRight>(s.Q0);
    chol.matrixU().solveInPlace<Eigen::OnTheRight>(s.W);
    // K Q0 = F W, so Q0ᵀ K Q0 = (rows of Q0 at the loaded DOFs)ᵀ W: K's projection without a
    // sparse product (K's largest entries, the fasteners' roll springs, are 1e5 times its
    // median diagonal entry; in a product they would swamp the soil's share in round-off).
    s.K00 = symmetric(selectRows(s.Q0, s.loaded).transpose() * s.W);
}

StaticBlock staticBlock(const FullModel& full, const SparseCholesky& kFactor,
                        ReductionStatistics& stats) {
    StaticBlock s;
    s.loaded = railLoadDofs(full);
    // X0 = K⁻¹ F, F = unit loads on the rail-node DOFs.
    Eigen::MatrixXd X0 = solveRailLoads(kFactor, full.stiffness, s.loaded, nullptr, stats);
    fullOrderStatics(full, X0, s);
    orthonormalStaticBlock(full, kFactor, X0, s, stats);
    stats.staticVectors = static_cast<int>(s.loaded.size());
    return s;
}

// A S for a block's start S (A: the mass, or the dashpots' damping): the previous block, or
// Q0 V0 (V0: the lowest Ritz vectors of the static block) formed chunk by chunk inside the
// product, never as a whole n × b0 matrix.
Eigen::MatrixXd operatorTimesStart(const SparseMatrix& A, const Eigen::MatrixXd& Q0,
                                   const Eigen::MatrixXd& V0, const Eigen::MatrixXd* start) {
    const Eigen::Index cols = start ? start->cols() : V0.cols();
    Eigen::MatrixXd R(A.rows(), cols), S;
    for (Eigen::Index c0 = 0; c0 < cols; c0 += chunkColumns) {
        const Eigen::Index k = std::min(chunkColumns, cols - c0);
        if (start) {
            R.middleCols(c0, k).noalias() = A * start->middleCols(c0, k);
        } else {
            S.resize(A.rows(), k);
            assignTallProduct(S, Q0, V0.middleCols(c0, k));
            R.middleCols(c0, k).noalias() = A * S;
        }
    }
    return R;
}

// The right-hand sides of a Krylov block: M S, and beside it C_extra S when the dashpots'
// directions are wanted. The frequency response (K + iωC − ω²M)⁻¹ F = K⁻¹F − iω K⁻¹C K⁻¹F
// + O(ω²): the Rayleigh part of C maps the basis into itself and the Krylov sequence, but
// the dashpots' term K⁻¹ C_extra X enters at first order in ω and lies in neither (the
// second-order Krylov space of Bai & Su 2005, SIAM J. Matrix Anal. Appl. 26(3)).
Eigen::MatrixXd blockRightHandSides(const FullModel& full, const Eigen::MatrixXd& Q0,
                                    const Eigen::MatrixXd& V0, const Eigen::MatrixXd* start,
                                    bool withDashpots) {
    Eigen::MatrixXd R = operatorTimesStart(full.mass, Q0, V0, start);
    if (!withDashpots) return R;
    const Eigen::MatrixXd RC = operatorTimesStart(full.extraDamping, Q0, V0, start);
    const Eigen::Index k = R.cols();
    R.conservativeResize(Eigen::NoChange, k + RC.cols());
    R.rightCols(RC.cols()) = RC;
    return R;
}

// R ← (K − σM)⁻¹ R. The indefinite factor (σ > 0) does not pivot: its residual is checked.
void shiftedSolve(const FullModel& full, const SparseCholesky& solver, double sigma, double fHz,
                  Eigen::MatrixXd& R) {
    Eigen::MatrixXd MS;
    if (sigma > 0.0) MS = R;
    solver.solveInPlace(R);
    if (sigma <= 0.0) return;
    const double res = (full.stiffness * R - sigma * (full.mass * R) - MS).norm();
    if (!(res <= 1e-6 * MS.norm()))
        throw NumericalError("reduceModel: shifted solve at " + formatValue(fHz) +
                             " Hz has relative residual " + formatValue(res / MS.norm()) +
                             " (unstable LDLᵀ pivots); choose another shift");
}

// R M-orthogonalised against [Q0 | Z], its principal directions above the deflation
// tolerance kept (at most the block size) and M-orthonormalised. An empty matrix when nothing
// is left, which ends the sequence.
Eigen::MatrixXd deflatedBlock(const SparseMatrix& M, const Eigen::MatrixXd& Q0,
                              const std::vector<Eigen::MatrixXd>& Z, Eigen::MatrixXd R,
                              const ReductionSettings& settings, Eigen::Index maxKeep,
                              ReductionStatistics& stats) {
    // Unit M-norm columns, so residual norms below are fractions of the original.
    const Eigen::VectorXd norms = gram(M, R, R).diagonal().cwiseSqrt();
    for (Eigen::Index j = 0; j < R.cols(); ++j) R.col(j) /= norms[j];
    // Classical Gram–Schmidt twice is enough for orthogonality to round-off
    // (Giraud, Langou, Rozložník 2005).
    orthogonalise(M, Q0, Z, R);
    orthogonalise(M, Q0, Z, R);
    // Principal directions of what is left; drop those below the tolerance.
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> residual(symmetric(gram(M, R, R)));
    const Eigen::VectorXd& sigmaR = residual.eigenvalues(); // increasing
    const double floor = settings.deflationTolerance * settings.deflationTolerance;
    Eigen::Index keep = 0;
    while (keep < sigmaR.size() && sigmaR[sigmaR.size() - 1 - keep] > floor &&
           keep < maxKeep)
        ++keep;
    stats.deflatedVectors += static_cast<int>(R.cols() - keep);
    if (keep == 0) return {};
    const Eigen::MatrixXd V = residual.eigenvectors().rightCols(keep);
    const Eigen::VectorXd sc = sigmaR.tail(keep).cwiseSqrt().cwiseInverse();
    multiplyInPlace(R, V * sc.asDiagonal());
    // One more pass and a Cholesky-QR: the kept directions were small residuals, so restore
    // orthogonality and unit M-norm to round-off.
    orthogonalise(M, Q0, Z, R);
    const Eigen::LLT<Eigen::MatrixXd> zz(symmetric(gram(M, R, R)));
    if (zz.info() != Eigen::Success) {
        // Only round-off was left (the space is exhausted).
        stats.deflatedVectors += static_cast<int>(R.cols());
        return {};
    }
    zz.matrixU().solveInPlace<Eigen::OnTheRight>(R);
    return R;
}

// Called before each Krylov block with the number of blocks done so far (all shifts).
using KrylovProgress = std::function<void(int blocksDone)>;

// One Krylov sequence at shift σ = (2π fHz)²: X ← (K − σM)⁻¹ M X from Q0 V0, appended to Z.
void appendKrylovSequence(const FullModel& full, const SparseCholesky& kFactor, double fHz,
                          const Eigen::MatrixXd& Q0, const Eigen::MatrixXd& V0,
                          const ReductionSettings& settings, std::vector<Eigen::MatrixXd>& Z,
                          ReductionStatistics& stats, const KrylovProgress& onBlock,
                          int& blocksDone) {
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
    // start points into Z (reserved by the caller: no reallocation while a block reads it).
    const Eigen::MatrixXd* start = nullptr;
    const bool dashpots = full.extraDamping.nonZeros() > 0;
    for (int block = 0; block < settings.krylovBlocks; ++block, ++blocksDone) {
        onBlock(blocksDone);
        const bool withDashpots = dashpots && block < settings.dashpotBlocks;
        const Eigen::Index maxKeep = settings.krylovBlockSize * (withDashpots ? 2 : 1);
        Eigen::MatrixXd R = blockRightHandSides(full, Q0, V0, start, withDashpots);
        shiftedSolve(full, *solver, sigma, fHz, R);
        Eigen::MatrixXd Znew =
            deflatedBlock(full.mass, Q0, Z, std::move(R), settings, maxKeep, stats);
        if (Znew.cols() == 0) break;
        stats.krylovVectors += static_cast<int>(Znew.cols());
        Z.push_back(std::move(Znew));
        start = &Z.back();
        ++stats.krylovBlocksDone;
    }
}

// Step 2: Krylov blocks at each shift σ_j = (2π f_j)². Shift 0 is the classical
// load-dependent Ritz sequence; shifts inside the band make the basis reproduce the frequency
// response there (rational Krylov: Ruhe 1994), which shift 0 alone approaches only slowly
// when the spectrum below the band is dense. Each sequence starts from the lowest Ritz
// vectors of the static block (most of the dynamic content).
std::vector<Eigen::MatrixXd> krylovBlocks(const FullModel& full, const SparseCholesky& kFactor,
                                          const StaticBlock& s, const std::vector<double>& shifts,
                                          const ReductionSettings& settings,
                                          ReductionStatistics& stats, const KrylovProgress& onBlock) {
    std::vector<Eigen::MatrixXd> Z;
    if (settings.krylovBlocks <= 0 || settings.krylovBlockSize <= 0) return Z;
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> ritz0(s.K00);
    if (ritz0.info() != Eigen::Success)
        throw NumericalError("reduceModel: Rayleigh–Ritz of the static block failed");
    const Eigen::Index b0 = std::min<Eigen::Index>(settings.krylovBlockSize, s.Q0.cols());
    const Eigen::MatrixXd V0 = ritz0.eigenvectors().leftCols(b0);
    Z.reserve(static_cast<size_t>(settings.krylovBlocks) * shifts.size());
    int blocksDone = 0;
    for (size_t j = 0; j < shifts.size(); ++j) {
        appendKrylovSequence(full, kFactor, shifts[j], s.Q0, V0, settings, Z, stats, onBlock, blocksDone);
        // A sequence ended early by deflation: count its remaining blocks as done.
        blocksDone = settings.krylovBlocks * static_cast<int>(j + 1);
    }
    return Z;
}

// The basis [Q0 | Z] as blocks (no n × m copy), and its rows at DOFs or under a recovery.
struct RitzBasis {
    const Eigen::MatrixXd& Q0;
    const std::vector<Eigen::MatrixXd>& Z;
    std::vector<Eigen::Index> zOffset; ///< column of Z[b] in the basis
    Eigen::Index m = 0;

    RitzBasis(const Eigen::MatrixXd& q0, const std::vector<Eigen::MatrixXd>& z) : Q0(q0), Z(z) {
        m = Q0.cols();
        for (const auto& b : Z) {
            zOffset.push_back(m);
            m += b.cols();
        }
    }
    Eigen::MatrixXd rows(const std::vector<int>& dofs) const {
        Eigen::MatrixXd B(static_cast<Eigen::Index>(dofs.size()), m);
        B.leftCols(Q0.cols()) = selectRows(Q0, dofs);
        for (size_t b = 0; b < Z.size(); ++b)
            B.middleCols(zOffset[b], Z[b].cols()) = selectRows(Z[b], dofs);
        return B;
    }
    // S [Q0 | Z] for a sparse recovery matrix S (rows × n).
    Eigen::MatrixXd recovered(const SparseMatrix& S) const {
        Eigen::MatrixXd B(S.rows(), m);
        B.leftCols(Q0.cols()) = S * Q0;
        for (size_t b = 0; b < Z.size(); ++b) B.middleCols(zOffset[b], Z[b].cols()) = S * Z[b];
        return B;
    }
};

// Step 3: [Q0 | Z]ᵀ K [Q0 | Z]. The basis is M-orthonormal to round-off, so the projected
// mass matrix is the identity and only K needs products.
Eigen::MatrixXd projectedStiffness(const FullModel& full, const StaticBlock& s,
                                   const RitzBasis& basis) {
    const Eigen::Index m0 = s.Q0.cols();
    Eigen::MatrixXd Kr = Eigen::MatrixXd::Zero(basis.m, basis.m);
    Kr.topLeftCorner(m0, m0) = s.K00;
    if (basis.m > m0) {
        Eigen::MatrixXd KZ;
        for (size_t b = 0; b < basis.Z.size(); ++b) {
            const Eigen::MatrixXd& zb = basis.Z[b];
            // Q0ᵀ K Z = (K Q0)ᵀ Z = Wᵀ Fᵀ Z: rows of Z at the loaded DOFs.
            Kr.block(0, basis.zOffset[b], m0, zb.cols()) = s.W.transpose() * selectRows(zb, s.loaded);
            for (Eigen::Index c0 = 0; c0 < zb.cols(); c0 += chunkColumns) {
                const Eigen::Index k = std::min(chunkColumns, zb.cols() - c0);
                KZ.noalias() = full.stiffness * zb.middleCols(c0, k);
                for (size_t a = 0; a <= b; ++a)
                    Kr.block(basis.zOffset[a], basis.zOffset[b] + c0, basis.Z[a].cols(), k).noalias() =
                        basis.Z[a].transpose() * KZ;
            }
        }
        Kr = Eigen::MatrixXd(Kr.selfadjointView<Eigen::Upper>());
    }
    return symmetric(Kr);
}

// The rails' rows of Φ from U (rail DOFs × m in railDofIndex order).
void fillRails(const FullModel& full, const Eigen::MatrixXd& U, ReducedModel& red) {
    int offset = 0;
    for (int r = 0; r < 2; ++r) {
        const RailDofs& src = full.rails[r];
        ReducedModel::Rail& dst = red.rails[r];
        const int nodes = static_cast<int>(src.x.size());
        dst.y = src.y;
        dst.zTop = src.zTop;
        dst.x = src.x;
        dst.uzRows.resize(nodes, U.cols());
        dst.thetaYRows.resize(nodes, U.cols());
        for (int i = 0; i < nodes; ++i) {
            dst.uzRows.row(i) = U.row(offset + 2 * i);
            dst.thetaYRows.row(i) = U.row(offset + 2 * i + 1);
        }
        offset += 2 * nodes;
    }
}

// Damping of the dynamic coordinates: the Rayleigh part is diagonal in the Ritz basis, and so
// is the constant-ratio form, 2 ζ ω_i on each coordinate; plus Φ_dᵀ C_extra Φ_d computed on the
// DOFs C_extra touches only.
void fillDamping(const FullModel& full, const RitzBasis& basis, const Eigen::MatrixXd& Y,
                 const Eigen::VectorXd& lambda, ReducedModel& red) {
    const int nd = red.dynamicCount;
    red.damping = Eigen::MatrixXd::Zero(nd, nd);
    for (int i = 0; i < nd; ++i)
        red.damping(i, i) = full.constantDampingRatio > 0.0
                                ? 2.0 * full.constantDampingRatio * std::sqrt(lambda[i])
                                : full.rayleighAlpha + full.rayleighBeta * lambda[i];
    red.dampingIsDiagonal = true;
    if (nd == 0 || full.extraDamping.nonZeros() == 0) return;
    const std::vector<int> support = columnSupport(full.extraDamping);
    if (support.empty()) return;
    std::vector<int> where(static_cast<size_t>(full.dofCount), -1);
    for (size_t i = 0; i < support.size(); ++i) where[support[i]] = static_cast<int>(i);
    std::vector<Eigen::Triplet<double>> t;
    for (int c : support)
        for (SparseMatrix::InnerIterator it(full.extraDamping, c); it; ++it)
            if (where[it.row()] >= 0) t.emplace_back(where[it.row()], where[c], it.value());
    SparseMatrix Cs(static_cast<Eigen::Index>(support.size()),
                    static_cast<Eigen::Index>(support.size()));
    Cs.setFromTriplets(t.begin(), t.end());
    const Eigen::MatrixXd Pd = basis.rows(support) * Y.leftCols(nd);
    red.damping += symmetric(Pd.transpose() * (Cs * Pd));
    red.dampingIsDiagonal = false;
}

// Quasi-static flexibilities = exact full-order static flexibility − the dynamic coordinates'
// share, so that dynamic + quasi-static statics equal the full order's.
void fillQuasiStatic(const StaticBlock& s, const Eigen::MatrixXd& U, const Eigen::VectorXd& lambda,
                     ReducedModel& red) {
    const int nd = red.dynamicCount;
    const Eigen::VectorXd invLambdaD = lambda.head(nd).cwiseInverse();
    const Eigen::MatrixXd Ud = U.leftCols(nd);
    red.quasiStaticRailFlexibility =
        symmetric(s.railFlexibility - Ud * invLambdaD.asDiagonal() * Ud.transpose());
    if (!red.probes.empty()) {
        // exact static response − the dynamic coordinates' share of it, for one recovery
        const auto quasiStatic = [&](const Eigen::MatrixXd& exact, const Eigen::MatrixXd& rows) {
            return Eigen::MatrixXd(exact - rows.leftCols(nd) * invLambdaD.asDiagonal() * Ud.transpose());
        };
        red.quasiStaticProbeStressZZ = quasiStatic(s.probeStaticStress, red.probeStressZZRows);
        red.quasiStaticProbeDisplacementZ = quasiStatic(s.probeStaticUz, red.probeDisplacementZRows);
        red.quasiStaticProbeStress = quasiStatic(s.probeStaticTensor, red.probeStressRows);
        red.quasiStaticProbeStrain = quasiStatic(s.probeStaticStrain, red.probeStrainRows);
    } else {
        const Eigen::Index m0 = s.Q0.cols();
        red.quasiStaticProbeStressZZ.resize(0, m0);
        red.quasiStaticProbeDisplacementZ.resize(0, m0);
        red.quasiStaticProbeStress.resize(0, m0);
        red.quasiStaticProbeStrain.resize(0, m0);
    }
    if (red.hasFields()) {
        // The field rows hold the dynamic columns only.
        const Eigen::MatrixXd share = invLambdaD.asDiagonal() * Ud.transpose();
        red.quasiStaticFieldDisplacement = s.fieldStaticDisplacement - red.fieldDisplacementRows * share;
        red.quasiStaticFieldStress = s.fieldStaticStress - red.fieldStressRows * share;
        red.quasiStaticFieldStressZZ = s.fieldStaticStressZZ - red.fieldStressZZRows * share;
    }
}

// S [Q0 | Z] Y over the first `columns` Ritz coordinates, for a recovery S with many rows:
// row block by row block, so the rows × m product of the whole basis is never held.
Eigen::MatrixXd recoveredColumns(const RitzBasis& basis, const SparseMatrix& S,
                                 const Eigen::MatrixXd& Y, Eigen::Index columns) {
    const Eigen::SparseMatrix<double, Eigen::RowMajor, int> byRows = S;
    Eigen::MatrixXd out(S.rows(), columns);
    for (Eigen::Index r0 = 0; r0 < S.rows(); r0 += chunkRows) {
        const Eigen::Index h = std::min(chunkRows, S.rows() - r0);
        const SparseMatrix block = byRows.middleRows(r0, h);
        out.middleRows(r0, h).noalias() = basis.recovered(block) * Y.leftCols(columns);
    }
    return out;
}

// Step 4: the reduced model from the Ritz pairs (λ, Y) of [Q0 | Z].
ReducedModel assembleReducedModel(const FullModel& full, const StaticBlock& s,
                                  const RitzBasis& basis, const Eigen::VectorXd& lambda,
                                  const Eigen::MatrixXd& Y, const ReductionSettings& settings) {
    ReducedModel red;
    red.omegaSquared = lambda;
    red.dynamicCount =
        dynamicCoordinateCount(lambda, settings.dynamicCutoffHz, settings.cutoffGapWindow);
    const Eigen::MatrixXd U = basis.rows(s.loaded) * Y; // rail DOFs × m, railDofIndex order
    fillRails(full, U, red);
    red.probes = full.probes;
    if (!full.probes.empty()) {
        red.probeStressZZRows = basis.recovered(full.probeStressZZ) * Y;
        red.probeDisplacementZRows = basis.recovered(s.uzRecovery) * Y;
        red.probeStressRows = basis.recovered(full.probeStress) * Y;
        red.probeStrainRows = basis.recovered(full.probeStrain) * Y;
    } else {
        red.probeStressZZRows.resize(0, basis.m);
        red.probeDisplacementZRows.resize(0, basis.m);
        red.probeStressRows.resize(0, basis.m);
        red.probeStrainRows.resize(0, basis.m);
    }
    if (!full.fieldPoints.points.empty()) {
        red.fieldPoints = full.fieldPoints;
        red.fieldDisplacementRows = recoveredColumns(basis, full.fieldDisplacement, Y, red.dynamicCount);
        red.fieldStressRows = recoveredColumns(basis, full.fieldStress, Y, red.dynamicCount);
        red.fieldStressZZRows = recoveredColumns(basis, full.fieldStressZZ, Y, red.dynamicCount);
    }
    fillDamping(full, basis, Y, lambda, red);
    fillQuasiStatic(s, U, lambda, red);
    return red;
}

} // namespace

std::string ReductionSettings::describe() const {
    std::ostringstream s;
    s.precision(17);
    s << "krylovBlocks=" << krylovBlocks << "\nkrylovBlockSize=" << krylovBlockSize
      << "\ndeflationTolerance=" << deflationTolerance << "\ndynamicCutoffHz=" << dynamicCutoffHz
      << "\ncutoffGapWindow=" << cutoffGapWindow << "\ndashpotBlocks=" << dashpotBlocks
      << "\nshiftFrequenciesHz=";
    for (double f : shiftFrequenciesHz) s << f << " ";
    s << "\n";
    if (fields.enabled) s << fields.describe();
    return s.str();
}

ReducedModel reduceModel(const FullModel& full, const ReductionSettings& settings,
                         ReductionStatistics* statistics, const ReductionProgress& progress) {
    const ReductionStageWeights w;
    const auto report = [&](const std::string& stage, double fraction) {
        if (progress) progress(stage, std::min(1.0, fraction));
    };
    const auto tStart = Clock::now();
    ReductionStatistics stats;
    const Eigen::Index n = full.dofCount;
    if (full.stiffness.rows() != n || full.mass.rows() != n)
        throw NumericalError("reduceModel: K is " + std::to_string(full.stiffness.rows()) +
                             " and M " + std::to_string(full.mass.rows()) + " rows, dofCount " +
                             std::to_string(n));
    if (settings.fields.enabled != !full.fieldPoints.points.empty())
        throw std::logic_error("reduceModel: field rows asked for and built disagree "
                               "(build the FullModel with buildFullModelWithFields)");
    // 1. Static block.
    report("factorising K", 0.0);
    auto t0 = Clock::now();
    SparseCholesky kFactor;
    kFactor.factorize(full.stiffness);
    stats.factorSeconds = secondsSince(t0);
    stats.factorBytes = kFactor.factorBytes();
    t0 = Clock::now();
    report("static solves", w.factor);
    const StaticBlock s = staticBlock(full, kFactor, stats);
    stats.staticSolveSeconds = secondsSince(t0);

    // 2. Krylov blocks.
    t0 = Clock::now();
    std::vector<double> shifts = settings.shiftFrequenciesHz;
    if (shifts.empty()) shifts.push_back(0.0);
    const int blocks = std::max(1, settings.krylovBlocks) * static_cast<int>(shifts.size());
    const double krylov0 = w.factor + w.staticSolves;
    const KrylovProgress onBlock = [&](int done) {
        report("Krylov block " + std::to_string(std::min(done + 1, blocks)) + " of " + std::to_string(blocks),
               krylov0 + w.krylov * double(done) / blocks);
    };
    const std::vector<Eigen::MatrixXd> Z = krylovBlocks(full, kFactor, s, shifts, settings, stats, onBlock);
    stats.krylovSeconds = secondsSince(t0);
    kFactor = SparseCholesky(); // no more solves: release the factor before Rayleigh–Ritz

    // 3. Rayleigh–Ritz on [Q0 | Z].
    report("Rayleigh-Ritz", krylov0 + w.krylov);
    t0 = Clock::now();
    const RitzBasis basis(s.Q0, Z);
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> ritz(projectedStiffness(full, s, basis));
    if (ritz.info() != Eigen::Success)
        throw NumericalError("reduceModel: final Rayleigh–Ritz (" + std::to_string(basis.m) +
                             " vectors) failed: the basis is numerically dependent");
    const Eigen::VectorXd lambda = ritz.eigenvalues();
    const Eigen::MatrixXd& Y = ritz.eigenvectors(); // Yᵀ Y = I, Yᵀ Kr Y = diag(λ)
    if (lambda[0] <= 0.0)
        throw NumericalError("reduceModel: non-positive Ritz value " + formatValue(lambda[0]));

    // 4. Split, recovery, damping and quasi-static part.
    ReducedModel red = assembleReducedModel(full, s, basis, lambda, Y, settings);
    red.hash = reducedModelDefinition(full.definition, settings).key;
    red.method = "load-dependent Ritz, " + std::to_string(s.Q0.cols()) + " static + " +
                 std::to_string(stats.krylovVectors) + " Krylov (" + std::to_string(Z.size()) +
                 " blocks at " + std::to_string(shifts.size()) + " shifts), " +
                 std::to_string(red.dynamicCount) +
                 " dynamic <= " + formatValue(settings.dynamicCutoffHz) + " Hz";
    stats.rayleighRitzSeconds = secondsSince(t0);
    stats.totalSeconds = secondsSince(tStart);
    if (statistics) *statistics = stats;
    report("done", 1.0);
    return red;
}

} // namespace trackbed::track
