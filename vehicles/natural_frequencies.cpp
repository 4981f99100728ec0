#include "vehicles/natural_frequencies.h"

#include "common/input_error.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace trackbed::vehicles {

CarNaturalFrequencies calcNaturalFrequencies(const VehicleDescription& vehicle, const TrainOptions& base) {
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter(system);
    SimTK::GeneralForceSubsystem forces(system);
    TrainOptions options = base;
    options.speed = 0.0; // constant speed does not change the relative dynamics
    options.standInSupport = true;
    const TrainModel train = buildTrain(system, matter, forces, uniformConsist(vehicle, 1), options);
    SimTK::State state = system.realizeTopology();
    system.realize(state, SimTK::Stage::Position);

    // Free coordinates: every mobility but the reference slider's.
    const int n = state.getNU();
    const int slider = train.reference.getFirstUIndex(state);
    std::vector<int> free;
    for (int i = 0; i < n; ++i)
        if (i != slider) free.push_back(i);
    const int m = static_cast<int>(free.size());

    // Each column perturbs the configuration along one mobility: q = q0 ± h·N(q0)·e_j, N the
    // kinematic matrix q̇ = N u (quaternions for the Free mobilizers; their norm changes only
    // at O(h²), which the central difference cancels).
    const SimTK::Vector q0 = state.getQ();
    // Step: the response is linear in q over millimetres; 1e-6 m/rad keeps the truncation error
    // (~h²) and the round-off (~ε·|u̇|/h) both far below the 2 % the frequencies are used for.
    const double h = 1e-6;
    Eigen::MatrixXd A(m, m);
    for (int j = 0; j < m; ++j) {
        SimTK::Vector e(n, 0.0), dq;
        e[free[j]] = 1.0;
        state.updQ() = q0;
        system.realize(state, SimTK::Stage::Position);
        matter.multiplyByN(state, false, e, dq);
        Eigen::VectorXd plus(m), minus(m);
        for (int sign : {+1, -1}) {
            state.updQ() = q0 + sign * h * dq;
            state.updU() = 0;
            system.realize(state, SimTK::Stage::Acceleration);
            const SimTK::Vector& udot = state.getUDot();
            Eigen::VectorXd& out = sign > 0 ? plus : minus;
            for (int i = 0; i < m; ++i) out[i] = udot[free[i]];
        }
        A.col(j) = -(plus - minus) / (2 * h);
    }
    state.updQ() = q0;
    system.realize(state, SimTK::Stage::Position);
    SimTK::Matrix Msim;
    matter.calcM(state, Msim);
    Eigen::MatrixXd M(m, m);
    for (int i = 0; i < m; ++i)
        for (int j = 0; j < m; ++j) M(i, j) = Msim(free[i], free[j]);
    Eigen::MatrixXd K = M * A;
    K = 0.5 * (K + K.transpose()); // symmetric up to the finite-difference error
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> eig(K, M);
    if (eig.info() != Eigen::Success) throw NumericalError("natural frequencies: eigen-solution failed");

    auto position = [&](const SimTK::MobilizedBody& body, int k) {
        // Free mobilizer u: angular velocity (x, y, z), then linear velocity (x, y, z).
        const int u = body.getFirstUIndex(state) + k;
        return static_cast<int>(std::find(free.begin(), free.end(), u) - free.begin());
    };
    const CarInTrain& car = train.cars.front();
    const int carZ = position(car.carBody, 5), carPitch = position(car.carBody, 1);
    const int frontZ = position(car.bogies[0], 5), rearZ = position(car.bogies[1], 5);
    const int frontPitch = position(car.bogies[0], 1), rearPitch = position(car.bogies[1], 1);

    CarNaturalFrequencies out;
    const Eigen::VectorXd w2 = eig.eigenvalues();
    const Eigen::MatrixXd& V = eig.eigenvectors();
    auto hz = [](double omega2) { return std::sqrt(std::max(0.0, omega2)) / (2 * M_PI); };
    for (int k = 0; k < m; ++k) out.all.push_back(hz(w2[k]));
    double best[4] = {-1, -1, -1, -1};
    for (int k = 0; k < m; ++k) {
        const Eigen::VectorXd v = V.col(k);
        const Eigen::VectorXd Mv = M * v;
        const double total = v.dot(Mv);
        auto share = [&](int i) { return v[i] * Mv[i] / total; };
        const double scores[4] = {share(carZ), share(carPitch),
                                  v[frontZ] * v[rearZ] > 0 ? share(frontZ) + share(rearZ) : 0.0,
                                  share(frontPitch) + share(rearPitch)};
        double* targets[4] = {&out.carBodyBounce, &out.carBodyPitch, &out.bogieBounce, &out.bogiePitch};
        for (int t = 0; t < 4; ++t)
            if (scores[t] > best[t]) {
                best[t] = scores[t];
                *targets[t] = hz(w2[k]);
            }
    }
    return out;
}

} // namespace trackbed::vehicles
