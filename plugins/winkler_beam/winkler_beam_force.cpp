#include "plugins/winkler_beam/winkler_beam_force.h"

#include "common/input_error.h"

#include <cassert>
#include <chrono>
#include <cmath>
#include <sstream>

namespace trackbed::winkler_beam {

namespace {
/// β|Δx| beyond which the infinite beam's influence is left out: e^{−30} ≈ 1e-13 of G(0).
constexpr double kInfluenceReach = 30.0;

std::string wheelName(int j) { return std::to_string(j / 2 + 1) + (j % 2 ? " right" : " left"); }
} // namespace

WinklerBeamForce::WinklerBeamForce(const SimTK::GeneralForceSubsystem& forces,
                                   std::shared_ptr<const ModalWinklerBeam> beam,
                                   std::vector<WheelOnRail> wheels,
                                   contact::VerticalIrregularity irregularity)
    : subsystem_(forces.getMySubsystemIndex()), beam_(std::move(beam)), wheels_(std::move(wheels)),
      irregularity_(std::move(irregularity)), n_(beam_->modeCount()) {}

void WinklerBeamForce::realizeTopology(SimTK::State& state) const {
    SimTK::Vector z(4 * n_, 0.0);
    zStart_ = state.allocateZ(subsystem_, z);
}

std::vector<SecondOrderZBlock> WinklerBeamForce::secondOrderZ(const SimTK::State& state) const {
    if (n_ == 0) return {};
    const int start = state.getZStart(subsystem_) + zStart_;
    return {{start, start + 2 * n_, 2 * n_}};
}

double WinklerBeamForce::closedFormDeflection(const BeamEvaluation& e, int rail, double x) const {
    const double reach = kInfluenceReach / beam_->beta();
    double w = 0.0;
    for (int j : e.wheelsOfRail[rail])
        if (std::abs(x - e.x[j]) < reach) w += beam_->staticInfluence(x - e.x[j]) * e.load[j];
    return w;
}

double WinklerBeamForce::railDeflection(const BeamEvaluation& e, int rail, double x) const {
    Eigen::VectorXd phi(n_);
    beam_->modeShapes(x, phi.data());
    return phi.dot(e.dynamicPart[rail]) - closedFormDeflection(e, rail, x);
}

void WinklerBeamForce::evaluate(const SimTK::State& state, BeamEvaluation& e) const {
    const int nw = wheelCount();
    const SimTK::Vector& zAll = state.getZ(subsystem_);
    assert(zAll.hasContiguousData() || zAll.size() == 0);
    const double* z = n_ > 0 ? zAll.getContiguousScalarData() + zStart_ : nullptr;
    const Eigen::VectorXd& compliance = beam_->modalCompliance();
    e.x.assign(nw, 0.0);
    e.wheelZ.assign(nw, 0.0);
    e.load.assign(nw, 0.0);
    e.railDeflection.assign(nw, 0.0);
    e.contactSeconds = 0.0;
    if (warmLoads_.size() != static_cast<size_t>(nw)) {
        warmLoads_.resize(nw);
        for (int j = 0; j < nw; ++j) warmLoads_[j] = wheels_[j].staticLoad;
    }
    for (int r = 0; r < 2; ++r) e.wheelsOfRail[r].clear();
    for (int j = 0; j < nw; ++j) {
        const WheelOnRail& w = wheels_[j];
        const SimTK::Vec3 at = w.body.findStationLocationInGround(state, w.station);
        e.x[j] = at[0];
        e.wheelZ[j] = at[2];
        if (!beam_->covers(at[0])) {
            std::ostringstream msg;
            msg << "wheel " << wheelName(j) << " is off the rail beam at t = " << state.getTime()
                << " s, x = " << at[0] << " m (the beam covers [" << beam_->start() + beam_->endClearance()
                << ", " << beam_->start() + beam_->length() - beam_->endClearance() << "] m)";
            throw NumericalError(msg.str());
        }
        e.wheelsOfRail[w.rail].push_back(j);
    }
    const double reach = kInfluenceReach / beam_->beta();
    for (int r = 0; r < 2; ++r) {
        const std::vector<int>& on = e.wheelsOfRail[r];
        const int m = static_cast<int>(on.size());
        const Eigen::Map<const Eigen::VectorXd> q(z ? z + r * n_ : nullptr, n_);
        const Eigen::Map<const Eigen::VectorXd> v(z ? z + (2 + r) * n_ : nullptr, n_);
        Eigen::MatrixXd& phi = e.shapes[r];
        phi.resize(n_, m);
        for (int k = 0; k < m; ++k) beam_->modeShapes(e.x[on[k]], phi.col(k).data());

        // 1. Compression with the residual part undeflected; residual compliance
        //    C = G(x_j − x_l) − Σ_n φ_n(x_j) φ_n(x_l)/K_n among the rail's wheels.
        e.freeCompression.resize(m);
        e.contactConstant.resize(m);
        e.railLoads.resize(m);
        for (int k = 0; k < m; ++k) {
            const int j = on[k];
            const double irr = irregularity_ ? irregularity_(r, e.x[j]) : 0.0;
            e.freeCompression[k] = phi.col(k).dot(q) + irr - e.wheelZ[j];
            e.contactConstant[k] = wheels_[j].contactConstant;
            e.railLoads[k] = warmLoads_[j];
        }
        Eigen::MatrixXd& g = e.influence[r];
        g.resize(m, m);
        e.compliance.resize(m, m);
        for (int a = 0; a < m; ++a)
            for (int b = a; b < m; ++b) {
                const double xa = e.x[on[a]], xb = e.x[on[b]];
                const double gab = std::abs(xa - xb) < reach ? beam_->staticInfluence(xa - xb) : 0.0;
                const double c = gab - beam_->modalStaticCompliance(xa, xb);
                g(a, b) = g(b, a) = gab;
                e.compliance(a, b) = e.compliance(b, a) = c;
            }

        // 2. The loads of the rail's wheels together (Hertz in series with C, loss of contact).
        const auto solveStart = std::chrono::steady_clock::now();
        double maxLoad = 0.0;
        for (int k = 0; k < m; ++k) maxLoad = std::max(maxLoad, e.railLoads[k]);
        try {
            solver_.solve(e.freeCompression, e.compliance, e.contactConstant, e.railLoads,
                          1e-6 * (1.0 + maxLoad));
        } catch (const NumericalError& err) {
            std::ostringstream msg;
            msg << err.what() << " at t = " << state.getTime() << " s on the "
                << (r == 0 ? "left" : "right") << " rail (is the time step too large?)";
            throw NumericalError(msg.str());
        }
        e.contactSeconds +=
            std::chrono::duration<double>(std::chrono::steady_clock::now() - solveStart).count();
        for (int k = 0; k < m; ++k) e.load[on[k]] = e.railLoads[k];

        // 3. Modal forces and accelerations (modal_winkler_beam.h, Frýba 1972):
        //    M q̈ = −Φ P − (c/m) M q̇ − K q.
        e.modalForce.noalias() = -phi * e.railLoads;
        e.acceleration[r] = e.modalForce / beam_->modalMass() - beam_->dampingRate() * v -
                            beam_->omegaSquared().cwiseProduct(q);
        // q minus the modes' static response (1/K_n)·(−Φ P): what is left is dynamic.
        e.dynamicPart[r] = q - compliance.cwiseProduct(e.modalForce);

        // 4. The rail under each wheel: w = φᵀ(q − q_static) − Σ_l G(x_j − x_l) P_l.
        for (int k = 0; k < m; ++k)
            e.railDeflection[on[k]] = phi.col(k).dot(e.dynamicPart[r]) - g.row(k).dot(e.railLoads);
    }
}

void WinklerBeamForce::calcForce(const SimTK::State& state,
                                 SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                                 SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const {
    const auto start = std::chrono::steady_clock::now();
    BeamEvaluation& e = scratch_;
    lastForceValid_ = false;
    evaluate(state, e);
    const int nw = wheelCount();
    for (int j = 0; j < nw; ++j) {
        if (!std::isfinite(e.load[j])) {
            std::ostringstream msg;
            msg << "wheel " << wheelName(j) << " load is not finite at t = " << state.getTime()
                << " s, x = " << e.x[j] << " m";
            throw NumericalError(msg.str());
        }
        warmLoads_[j] = e.load[j];
        const WheelOnRail& w = wheels_[j];
        w.body.applyForceToBodyPoint(state, w.station, SimTK::Vec3(0, 0, e.load[j]), bodyForces);
    }
    if (n_ > 0) {
        SimTK::Vector& zdotAll = state.updZDot(subsystem_);
        double* zdot = zdotAll.updContiguousScalarData() + zStart_;
        const double* z = state.getZ(subsystem_).getContiguousScalarData() + zStart_;
        for (int i = 0; i < 2 * n_; ++i) zdot[i] = z[2 * n_ + i];
        for (int r = 0; r < 2; ++r)
            Eigen::Map<Eigen::VectorXd>(zdot + (2 + r) * n_, n_) = e.acceleration[r];
    }
    lastForce_ = StateStamp::of(state);
    lastForceValid_ = true;
    contactSeconds_ += e.contactSeconds;
    calcForceSeconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    ++calcForceCalls_;
}

const BeamEvaluation& WinklerBeamForce::evaluationFor(const SimTK::State& state,
                                                      BeamEvaluation& spare) const {
    if (lastForceValid_ && lastForce_ == StateStamp::of(state)) return scratch_;
    evaluate(state, spare);
    return spare;
}

std::vector<double> WinklerBeamForce::setStaticState(SimTK::State& state,
                                                     const std::vector<double>& x) const {
    const int nw = wheelCount();
    assert(static_cast<int>(x.size()) == nw);
    std::vector<double> deflection(nw, 0.0);
    Eigen::VectorXd phi(n_);
    SimTK::Vector& zAll = state.updZ(subsystem_);
    for (int r = 0; r < 2; ++r) {
        // q_n = (1/K_n)·(−Σ_j φ_n(x_j) P_j); the rail then lies on the closed form −Σ G P.
        Eigen::VectorXd force = Eigen::VectorXd::Zero(n_);
        for (int j = 0; j < nw; ++j) {
            if (wheels_[j].rail != r) continue;
            beam_->modeShapes(x[j], phi.data());
            force -= wheels_[j].staticLoad * phi;
        }
        const Eigen::VectorXd q = beam_->modalCompliance().cwiseProduct(force);
        for (int i = 0; i < n_; ++i) {
            zAll[zStart_ + r * n_ + i] = q[i];
            zAll[zStart_ + (2 + r) * n_ + i] = 0.0;
        }
        for (int j = 0; j < nw; ++j) {
            if (wheels_[j].rail != r) continue;
            for (int l = 0; l < nw; ++l)
                if (wheels_[l].rail == r)
                    deflection[j] -= beam_->staticInfluence(x[j] - x[l]) * wheels_[l].staticLoad;
        }
    }
    return deflection;
}

} // namespace trackbed::winkler_beam
