#include "plugins/track_subgrade/track_subgrade_force.h"

#include "common/input_error.h"
#include "contact/hertz_contact.h"

#include <SimTKlapack.h>

#include <algorithm>
#include <cassert>
#include <chrono>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace trackbed::track_subgrade {

TrackSubgradeForce::TrackSubgradeForce(const SimTK::GeneralForceSubsystem& forces,
                                       std::shared_ptr<const CoupledTrack> track,
                                       std::vector<WheelContact> wheels,
                                       VerticalIrregularity irregularity,
                                       std::vector<WheelsetCreepModel> creep, double speed)
    : subsystem_(forces.getMySubsystemIndex()), track_(std::move(track)),
      wheels_(std::move(wheels)), irregularity_(std::move(irregularity)), creep_(std::move(creep)),
      speed_(speed), nd_(track_->dynamicCount) {
    // calcForce applies every wheel's load through its wheelset's creep model entry.
    if (creep_.size() * 2 != wheels_.size())
        throw std::logic_error("TrackSubgradeForce: one creep model per wheelset (two wheels) expected");
    eqDynamics_ = EquivalentTrackDynamics(track_->equivalent);
    eqPerWheel_ = eqDynamics_.size();
}

double TrackSubgradeForce::setStaticEquivalentDeflection(SimTK::State& state, int wheel) const {
    SimTK::Vector& zAll = state.updZ(subsystem_);
    const double load = wheels_[wheel].staticLoad;
    const EquivalentTrack& eq = track_->equivalent;
    for (int k = 0; k < eqPerWheel_; ++k) {
        zAll[zStart_ + 2 * nd_ + wheel * eqPerWheel_ + k] = -eq.compliance[k] * load;
        zAll[zStart_ + 2 * nd_ + eqCount() + wheel * eqPerWheel_ + k] = 0.0;
    }
    return -eq.staticCompliance() * load;
}

void TrackSubgradeForce::realizeTopology(SimTK::State& state) const {
    SimTK::Vector z(zSize(), 0.0);
    zStart_ = state.allocateZ(subsystem_, z);
}

std::vector<SecondOrderZBlock> TrackSubgradeForce::secondOrderZ(const SimTK::State& state) const {
    const int start = state.getZStart(subsystem_) + zStart_;
    const int ne = eqCount();
    std::vector<SecondOrderZBlock> blocks{{start, start + nd_, nd_}};
    if (ne > 0) blocks.push_back({start + 2 * nd_, start + 2 * nd_ + ne, ne});
    return blocks;
}

void TrackSubgradeForce::evaluate(const SimTK::State& state, ContactEvaluation& e) const {
    const CoupledTrack& ct = *track_;
    const int nw = wheelCount();
    // The Z of this force, read through a pointer (element access of a SimTK::Vector goes
    // through a non-inline helper per element).
    const SimTK::Vector& zAll = state.getZ(subsystem_);
    assert(zAll.hasContiguousData());
    const double* z = zAll.getContiguousScalarData() + zStart_;
    e.qd = Eigen::Map<const Eigen::VectorXd>(z, nd_);
    e.vd = Eigen::Map<const Eigen::VectorXd>(z + nd_, nd_);
    e.x.assign(nw, 0.0);
    e.blend.assign(nw, 0.0);
    e.wheelZ.assign(nw, 0.0);
    e.railZ.assign(nw, 0.0);
    e.compression.assign(nw, 0.0);
    e.load.assign(nw, 0.0);

    // 1. Contact points, blending weights, free compression (quasi-static track undeflected).
    std::vector<int>& onModel = e.onModel;
    onModel.clear();
    e.weights.resize(nw);
    e.node.assign(nw, -1);
    std::vector<int>& node = e.node;
    // e.compression holds the free compression until the loads are solved (step 3).
    std::vector<double>& a = e.compression;
    for (int j = 0; j < nw; ++j) {
        const WheelContact& w = wheels_[j];
        const SimTK::Vec3 p = w.body.findStationLocationInGround(state, w.station);
        e.x[j] = p[0];
        e.wheelZ[j] = p[2];
        const double s = ct.blendWeight(p[0]);
        e.blend[j] = s;
        double weq = 0.0; // the equivalent track's dynamic part under this wheel
        for (int k = 0; k < eqPerWheel_; ++k) weq += z[2 * nd_ + j * eqPerWheel_ + k];
        double railDynamic = 0.0;
        if (s > 0.0) {
            node[j] = ct.hermite(w.rail, p[0], e.weights[j].data());
            const Eigen::MatrixXd& cols = ct.railNodeColsDynamic[w.rail];
            for (int c = 0; c < 4; ++c) {
                const int r = 2 * node[j] + c; // (uz_k, θy_k, uz_k+1, θy_k+1)
                railDynamic += e.weights[j][c] * cols.col(r).dot(e.qd);
            }
            onModel.push_back(j);
        }
        const double irr = irregularity_ ? irregularity_(w.rail, p[0]) : 0.0;
        e.railZ[j] = s * railDynamic + (1.0 - s) * weq + irr;
        a[j] = e.railZ[j] - p[2];
    }

    // 2. Quasi-static compliance among the wheels on the model: C_jl = s_j s_l hᵀ R h, plus
    // (1 − s_j)² c₀ on the diagonal, the equivalent track's quasi-static compliance under the
    // share of the load it carries. Wheels off the model do not deflect the section (their rows
    // of C are zero), so each is solved alone on c₀ and only the m wheels on it together.
    const track::ReducedModel& rm = *ct.reduced;
    const Eigen::MatrixXd& R = rm.quasiStaticRailFlexibility;
    const int m = static_cast<int>(onModel.size());
    Eigen::MatrixXd& C = e.compliance;
    C.resize(m, m);
    for (int aIdx = 0; aIdx < m; ++aIdx) {
        const int j = onModel[aIdx];
        const int rj = rm.railDofIndex(wheels_[j].rail, node[j], 0);
        for (int bIdx = aIdx; bIdx < m; ++bIdx) {
            const int l = onModel[bIdx];
            const int rl = rm.railDofIndex(wheels_[l].rail, node[l], 0);
            double c = 0.0;
            for (int p = 0; p < 4; ++p)
                for (int q = 0; q < 4; ++q)
                    c += e.weights[j][p] * e.weights[l][q] * R(rj + p, rl + q);
            c *= e.blend[j] * e.blend[l];
            if (bIdx == aIdx) c += (1.0 - e.blend[j]) * (1.0 - e.blend[j]) * ct.equivalent.quasiStaticCompliance;
            C(aIdx, bIdx) = c;
            C(bIdx, aIdx) = c;
        }
    }

    // 3. Loads: the wheels on the model together (loss of contact included), the others alone.
    if (warmLoads_.size() != nw) {
        warmLoads_.resize(nw);
        for (int j = 0; j < nw; ++j) warmLoads_[j] = wheels_[j].staticLoad;
    }
    std::vector<double>& P = e.load;
    const double c0 = ct.equivalent.quasiStaticCompliance;
    for (int j = 0; j < nw; ++j) {
        if (e.blend[j] > 0.0) continue; // solved with the section below
        P[j] = solveHertzOnCompliance(a[j], c0, wheels_[j].contactConstant, warmLoads_[j]);
        e.compression[j] -= c0 * P[j];
        e.railZ[j] -= c0 * P[j];
    }
    if (m > 0) {
        e.freeCompression.resize(m);
        e.contactConstant.resize(m);
        e.coupledLoads.resize(m);
        double maxLoad = 0.0;
        for (int k = 0; k < m; ++k) {
            const int j = onModel[k];
            e.freeCompression[k] = a[j];
            e.contactConstant[k] = wheels_[j].contactConstant;
            e.coupledLoads[k] = warmLoads_[j];
            maxLoad = std::max(maxLoad, warmLoads_[j]);
        }
        try {
            solver_.solve(e.freeCompression, C, e.contactConstant, e.coupledLoads,
                          1e-6 * (1.0 + maxLoad));
        } catch (const NumericalError& err) {
            int worst = onModel[0];
            for (int j : onModel)
                if (std::abs(a[j]) > std::abs(a[worst])) worst = j;
            std::ostringstream msg;
            msg << err.what() << " at t = " << state.getTime() << " s, wheel " << worst / 2 + 1
                << (worst % 2 ? " right" : " left") << ", x = " << e.x[worst]
                << " m (compression " << a[worst] * 1e3 << " mm; is the time step too large?)";
            throw NumericalError(msg.str());
        }
        e.coupledDeflection.noalias() = C * e.coupledLoads;
        for (int k = 0; k < m; ++k) P[onModel[k]] = e.coupledLoads[k];
    }
    for (int j = 0; j < nw; ++j) warmLoads_[j] = P[j];
    for (int k = 0; k < m; ++k) {
        const int j = onModel[k];
        e.compression[j] -= e.coupledDeflection[k];
        e.railZ[j] -= e.coupledDeflection[k];
    }

    // 4. Generalized forces on the track: a downward force s_j P_j on rail at x_j.
    const auto trackStart = std::chrono::steady_clock::now();
    e.generalizedDynamic = Eigen::VectorXd::Zero(nd_);
    e.railLoads.setZero(rm.railDofCount());
    for (int j : onModel) {
        const double f = -e.blend[j] * P[j];
        if (f == 0.0) continue;
        const Eigen::MatrixXd& cols = ct.railNodeColsDynamic[wheels_[j].rail];
        for (int c = 0; c < 4; ++c) {
            const int r = 2 * node[j] + c;
            e.generalizedDynamic.noalias() += (f * e.weights[j][c]) * cols.col(r);
            e.railLoads[rm.railDofIndex(wheels_[j].rail, node[j], 0) + c] += f * e.weights[j][c];
        }
    }

    // 5. Accelerations of the dynamic coordinates: q̈ = g − D q̇ − Ω² q.
    if (ct.modalDamping) {
        e.ad = e.generalizedDynamic - ct.dampingDiagonal.cwiseProduct(e.vd) -
               ct.omegaSquaredDynamic.cwiseProduct(e.qd);
    } else {
        e.vdSingle = e.vd.cast<float>();
        e.dampingForceSingle.resize(nd_);
        // BLAS ssymv on the lower triangle: 1.5x Eigen's symmetric product here (medians of
        // six runs on one core: 241 against 383 us at 1 220 coordinates).
        // (Simbody's declaration of the BLAS, SimTKlapack.h: options and sizes by reference.)
        ssymv_('L', nd_, 1.0f, ct.dampingLowerSingle.data(), nd_, e.vdSingle.data(), 1, 0.0f,
               e.dampingForceSingle.data(), 1);
        e.ad = e.generalizedDynamic - e.dampingForceSingle.cast<double>() -
               ct.omegaSquaredDynamic.cwiseProduct(e.qd);
    }
    e.trackSeconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - trackStart).count();
    // Equivalent track: q̈_k = ω_k² (a_k F − q_k) − 2 ζ_k ω_k q̇_k, F = −(1 − s) P on the rail.
    const int ne = eqCount();
    e.eqAcceleration.resize(ne);
    const double* qe = z + 2 * nd_;
    const double* ve = z + 2 * nd_ + ne;
    for (int j = 0; j < nw; ++j) {
        const int o = j * eqPerWheel_;
        eqDynamics_.accelerations(-(1.0 - e.blend[j]) * P[j], qe + o, ve + o, e.eqAcceleration.data() + o);
    }
}

void TrackSubgradeForce::calcForce(const SimTK::State& state,
                                   SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                                   SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const {
    const auto start = std::chrono::steady_clock::now();
    ContactEvaluation& e = scratch_;
    // With the rail loads (a few adds per wheel), so that the probes can reuse it.
    lastForceValid_ = false;
    evaluate(state, e);
    trackSeconds_ += e.trackSeconds;
    const int nw = wheelCount();
    for (int j = 0; j < nw; ++j) {
        if (!std::isfinite(e.load[j])) {
            std::ostringstream msg;
            msg << "wheel " << j << " load is not finite at t = " << state.getTime()
                << " s, x = " << e.x[j] << " m";
            throw NumericalError(msg.str());
        }
    }
    // Normal loads and creep forces, wheelset by wheelset (wheels 2i left, 2i+1 right), each
    // wheel's as one spatial force on its wheelset: torque (R s) × f + creep moment about the
    // body origin, force f (what applyForceToBodyPoint + applyBodyTorque would add, with one
    // body lookup per wheelset instead of six).
    for (size_t i = 0; i < creep_.size(); ++i) {
        const WheelContact& left = wheels_[2 * i];
        const WheelsetCreepForces c = calcWheelsetCreepForces(creep_[i], left.body, state, speed_,
                                                              e.load[2 * i], e.load[2 * i + 1]);
        const SimTK::Rotation& R = left.body.getBodyRotation(state);
        SimTK::SpatialVec& F = bodyForces[left.body.getMobilizedBodyIndex()];
        for (int s = 0; s < 2; ++s) {
            const WheelContact& w = wheels_[2 * i + s];
            assert(w.body.getMobilizedBodyIndex() == left.body.getMobilizedBodyIndex());
            const SimTK::Vec3 f = SimTK::Vec3(0, 0, e.load[2 * i + s]) + c.force[s];
            F += SimTK::SpatialVec((R * w.station) % f + c.moment[s], f);
        }
    }
    SimTK::Vector& zdotAll = state.updZDot(subsystem_);
    assert(zdotAll.hasContiguousData());
    double* zdot = zdotAll.updContiguousScalarData() + zStart_;
    const double* z = state.getZ(subsystem_).getContiguousScalarData() + zStart_;
    Eigen::Map<Eigen::VectorXd>(zdot, nd_) = e.vd;
    Eigen::Map<Eigen::VectorXd>(zdot + nd_, nd_) = e.ad;
    const int ne = eqCount();
    for (int i = 0; i < ne; ++i) {
        zdot[2 * nd_ + i] = z[2 * nd_ + ne + i];
        zdot[2 * nd_ + ne + i] = e.eqAcceleration[i];
    }
    lastForce_ = StateStamp::of(state);
    lastForceValid_ = true;
    calcForceSeconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    ++calcForceCalls_;
}

void TrackSubgradeForce::calcWheelForces(const SimTK::State& state, const ContactEvaluation& e,
                                         std::vector<SimTK::Vec3>& out) const {
    out.assign(wheels_.size(), SimTK::Vec3(0));
    for (size_t i = 0; i < creep_.size(); ++i) {
        const WheelsetCreepForces c = calcWheelsetCreepForces(creep_[i], wheels_[2 * i].body, state, speed_,
                                                              e.load[2 * i], e.load[2 * i + 1]);
        for (int s = 0; s < 2; ++s) out[2 * i + s] = SimTK::Vec3(0, 0, e.load[2 * i + s]) + c.force[s];
    }
}

const ContactEvaluation& TrackSubgradeForce::evaluationFor(const SimTK::State& state,
                                                           ContactEvaluation& spare) const {
    if (lastForceValid_ && lastForce_ == StateStamp::of(state)) return scratch_;
    evaluate(state, spare);
    return spare;
}

} // namespace trackbed::track_subgrade
