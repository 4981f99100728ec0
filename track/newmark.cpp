// Newmark average-acceleration integration of moving rail loads; see newmark.h.
#include "track/newmark.h"

#include "common/input_error.h"
#include "track/sparse_solver.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

namespace trackbed::track {

namespace {

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point t0) {
    return std::chrono::duration<double>(Clock::now() - t0).count();
}

// Newmark average acceleration (Newmark 1959; e.g. Chopra, Dynamics of Structures, §5.4):
// β = 1/4, γ = 1/2.
constexpr double newmarkBeta = 0.25;
constexpr double newmarkGamma = 0.5;

int stepCount(const NewmarkSettings& s) {
    if (!(s.timeStep > 0.0) || !(s.duration > 0.0))
        throw NumericalError("Newmark: time step " + formatValue(s.timeStep) + " s and duration " +
                             formatValue(s.duration) + " s must both be positive");
    return static_cast<int>(std::ceil(s.duration / s.timeStep - 1e-9));
}

// The fluctuation of wheel (axle, rail) at time t (MovingAxleLoads::forceFluctuations).
double fluctuation(const MovingAxleLoads& loads, int axle, int rail, double t) {
    const Eigen::MatrixXd& f = loads.forceFluctuations;
    if (f.size() == 0) return 0.0;
    const double s = t / loads.fluctuationTimeStep;
    const Eigen::Index k = static_cast<Eigen::Index>(std::floor(s));
    if (k < 0 || k >= f.rows()) return 0.0;
    const Eigen::Index column = 2 * axle + rail;
    if (k + 1 == f.rows()) return f(k, column);
    const double w = s - static_cast<double>(k);
    return (1.0 - w) * f(k, column) + w * f(k + 1, column);
}

void checkFluctuations(const MovingAxleLoads& loads) {
    const Eigen::MatrixXd& f = loads.forceFluctuations;
    if (f.size() == 0) return;
    if (f.cols() != 2 * static_cast<Eigen::Index>(loads.axleOffsets.size()))
        throw NumericalError("Newmark: force fluctuations have " + std::to_string(f.cols()) +
                             " columns; expected 2 per axle (" +
                             std::to_string(2 * loads.axleOffsets.size()) + ")");
    if (!(loads.fluctuationTimeStep > 0.0))
        throw NumericalError("Newmark: fluctuation time step " +
                             formatValue(loads.fluctuationTimeStep) + " s must be positive");
}

// Calls visit(rail, x, downwardForce) for every wheel on the modelled rail at time t.
template <class Visit>
void forEachWheel(const MovingAxleLoads& loads, const std::array<double, 2>& start,
                  const std::array<double, 2>& end, double t, Visit&& visit) {
    for (size_t i = 0; i < loads.axleOffsets.size(); ++i) {
        const double x = loads.leadPositionAtStart + loads.speed * t + loads.axleOffsets[i];
        for (int r = 0; r < 2; ++r) {
            if (x < start[r] || x > end[r]) continue;
            double weight = 1.0;
            if (loads.rampLength > 0.0) {
                const double s = std::min(1.0, std::min(x - start[r], end[r] - x) / loads.rampLength);
                weight = s * s * (3.0 - 2.0 * s); // smoothstep: C¹ at both ends of the ramp
            }
            visit(r, x, weight * (loads.wheelLoad + fluctuation(loads, static_cast<int>(i), r, t)));
        }
    }
}

ProbeHistories allocate(int steps, Eigen::Index probes, double dt) {
    ProbeHistories h;
    h.time = Eigen::VectorXd::LinSpaced(steps + 1, 0.0, steps * dt);
    h.stressZZ.resize(steps + 1, probes);
    h.displacementZ.resize(steps + 1, probes);
    h.accelerationZ.resize(steps + 1, probes);
    return h;
}

} // namespace

ProbeHistories runFullOrderNewmark(const FullModel& full, const MovingAxleLoads& loads,
                                   const NewmarkSettings& settings) {
    const auto tSetup = Clock::now();
    const int steps = stepCount(settings);
    checkFluctuations(loads);
    const double dt = settings.timeStep;
    const Eigen::Index n = full.dofCount;
    const Eigen::Index probes = static_cast<Eigen::Index>(full.probes.size());

    // Hermite weights come from the same routine the reduced model uses (consistent loads).
    ReducedModel railGeometry;
    std::array<double, 2> start{}, end{};
    for (int r = 0; r < 2; ++r) {
        railGeometry.rails[r].x = full.rails[r].x;
        start[r] = full.rails[r].x.front();
        end[r] = full.rails[r].x.back();
    }
    auto loadVector = [&](double t, Eigen::VectorXd& F) {
        F.setZero(n);
        forEachWheel(loads, start, end, t, [&](int r, double x, double P) {
            double a[4];
            const int k = railGeometry.railHermite(r, x, a);
            const RailDofs& rail = full.rails[r];
            F[rail.uz[k]] -= P * a[0];
            F[rail.thetaY[k]] -= P * a[1];
            F[rail.uz[k + 1]] -= P * a[2];
            F[rail.thetaY[k + 1]] -= P * a[3];
        });
    };

    if (full.constantDampingRatio > 0.0)
        throw NumericalError("full-order Newmark: constant-ratio damping (damping form "
                             "\"constant_ratio\") exists in the reduced coordinates only; give the "
                             "full-order model Rayleigh damping");
    SparseMatrix C = full.rayleighAlpha * full.mass + full.rayleighBeta * full.stiffness;
    if (full.extraDamping.nonZeros() > 0) C += full.extraDamping;
    const double c0 = 1.0 / (newmarkBeta * dt * dt);
    const double c1 = newmarkGamma / (newmarkBeta * dt);
    const SparseMatrix Keff = full.stiffness + c1 * C + c0 * full.mass;
    SparseCholesky effective, statics;
    effective.factorize(Keff);
    statics.factorize(full.stiffness);

    // Recovery: σzz rows and the uz rows of the probe displacement matrix.
    SparseMatrix pick(probes, full.probeDisplacement.rows());
    for (Eigen::Index p = 0; p < probes; ++p) pick.insert(p, 3 * p + 2) = 1.0;
    const SparseMatrix uzRecovery = pick * full.probeDisplacement;

    ProbeHistories h = allocate(steps, probes, dt);
    Eigen::VectorXd F, u, v = Eigen::VectorXd::Zero(n), a = Eigen::VectorXd::Zero(n);
    loadVector(0.0, F);
    u = statics.solve(F);
    auto record = [&](int k) {
        h.stressZZ.row(k) = (full.probeStressZZ * u).transpose();
        h.displacementZ.row(k) = (uzRecovery * u).transpose();
        h.accelerationZ.row(k) = (uzRecovery * a).transpose();
    };
    record(0);
    h.setupSeconds = secondsSince(tSetup);

    const auto tRun = Clock::now();
    Eigen::VectorXd rhs, uNew;
    for (int k = 1; k <= steps; ++k) {
        loadVector(k * dt, F);
        // Chopra Table 5.4.2: effective load of the incremental-free (total) form.
        rhs = F + full.mass * (c0 * u + (1.0 / (newmarkBeta * dt)) * v + (0.5 / newmarkBeta - 1.0) * a) +
              C * (c1 * u + (newmarkGamma / newmarkBeta - 1.0) * v +
                   dt * (0.5 * newmarkGamma / newmarkBeta - 1.0) * a);
        uNew = effective.solve(rhs);
        const Eigen::VectorXd aNew = c0 * (uNew - u) - (1.0 / (newmarkBeta * dt)) * v -
                                     (0.5 / newmarkBeta - 1.0) * a;
        v += dt * ((1.0 - newmarkGamma) * a + newmarkGamma * aNew);
        a = aNew;
        u.swap(uNew);
        if (!u.allFinite())
            throw NumericalError("full-order Newmark: non-finite displacement at t = " +
                                 formatValue(k * dt) + " s");
        record(k);
    }
    h.wallSeconds = secondsSince(tRun);
    return h;
}

ProbeHistories runReducedNewmark(const ReducedModel& red, const MovingAxleLoads& loads,
                                 const NewmarkSettings& settings) {
    const auto tSetup = Clock::now();
    const int steps = stepCount(settings);
    checkFluctuations(loads);
    const double dt = settings.timeStep;
    const int m = red.size();
    const int nd = red.dynamicCount;
    const Eigen::Index probes = static_cast<Eigen::Index>(red.probes.size());
    const std::array<double, 2> start{red.railStart(0), red.railStart(1)};
    const std::array<double, 2> end{red.railEnd(0), red.railEnd(1)};

    Eigen::RowVectorXd row(m);
    auto generalizedForce = [&](double t, Eigen::VectorXd& g) {
        g.setZero(m);
        forEachWheel(loads, start, end, t, [&](int r, double x, double P) {
            red.railVerticalRow(r, x, row.data());
            g -= P * row.transpose();
        });
    };

    const double c0 = 1.0 / (newmarkBeta * dt * dt);
    const double c1 = newmarkGamma / (newmarkBeta * dt);
    const Eigen::VectorXd lambda = red.omegaSquared;
    Eigen::MatrixXd Keff = c1 * red.damping;
    Keff.diagonal() += lambda.head(nd) + Eigen::VectorXd::Constant(nd, c0);
    const Eigen::LLT<Eigen::MatrixXd> effective(Keff);
    if (effective.info() != Eigen::Success)
        throw NumericalError("reduced Newmark: effective matrix not positive definite");

    ProbeHistories h = allocate(steps, probes, dt);
    Eigen::VectorXd g, q, v = Eigen::VectorXd::Zero(m), a = Eigen::VectorXd::Zero(m);
    generalizedForce(0.0, g);
    q = g.cwiseQuotient(lambda);
    auto record = [&](int k) {
        h.stressZZ.row(k) = (red.probeStressZZRows * q).transpose();
        h.displacementZ.row(k) = (red.probeDisplacementZRows * q).transpose();
        h.accelerationZ.row(k) = (red.probeDisplacementZRows * a).transpose();
    };
    record(0);
    h.setupSeconds = secondsSince(tSetup);

    const auto tRun = Clock::now();
    Eigen::VectorXd qNew(m), rhs;
    for (int k = 1; k <= steps; ++k) {
        generalizedForce(k * dt, g);
        const auto qd = q.head(nd), vd = v.head(nd), ad = a.head(nd);
        rhs = g.head(nd) + c0 * qd + (1.0 / (newmarkBeta * dt)) * vd + (0.5 / newmarkBeta - 1.0) * ad;
        rhs.noalias() += red.damping * (c1 * qd + (newmarkGamma / newmarkBeta - 1.0) * vd +
                                        dt * (0.5 * newmarkGamma / newmarkBeta - 1.0) * ad);
        qNew.head(nd) = effective.solve(rhs);
        qNew.tail(m - nd) = g.tail(m - nd).cwiseQuotient(lambda.tail(m - nd));
        const Eigen::VectorXd aNew = c0 * (qNew - q) - (1.0 / (newmarkBeta * dt)) * v -
                                     (0.5 / newmarkBeta - 1.0) * a;
        v += dt * ((1.0 - newmarkGamma) * a + newmarkGamma * aNew);
        a = aNew;
        q.swap(qNew);
        if (!q.allFinite())
            throw NumericalError("reduced Newmark: non-finite coordinate at t = " +
                                 formatValue(k * dt) + " s");
        record(k);
    }
    h.wallSeconds = secondsSince(tRun);
    return h;
}

} // namespace trackbed::track
