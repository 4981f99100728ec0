// Static response of the full-order model to vertical wheel loads on the rails:
// K u = f, solved with the CHOLMOD factor (sparse_solver.h).
//
// Frame: track frame (full_model.h). A wheel load is a downward force (N, positive down) at
// x on a rail; displacements are positive up, stresses tension positive (as FullModel).
#pragma once

#include "track/full_model.h"

#include <Eigen/Dense>

#include <vector>

namespace trackbed::track {

struct WheelLoad {
    int rail = 0;      ///< 0 left (+y), 1 right (−y)
    double x = 0.0;    ///< position along the track (m)
    double force = 0.0; ///< downward (N)
};

/// Adds the consistent nodal load of a vertical force Fz (N, up positive) at x on a rail
/// (cubic Hermite weights of the rail element containing x) to f. Throws InputError if x is
/// outside the rail.
void addRailVerticalForce(const FullModel& model, int rail, double x, double forceUp,
                          Eigen::VectorXd& f);

/// uz of a rail at x (m, up positive) from the free DOF vector u (Hermite interpolation).
double railVerticalDisplacement(const FullModel& model, int rail, double x,
                                const Eigen::VectorXd& u);

/// The load vector of a set of wheel loads.
Eigen::VectorXd wheelLoadVector(const FullModel& model, const std::vector<WheelLoad>& loads);

/// Solves K U = F for the columns of F (one factorisation).
Eigen::MatrixXd solveStatic(const FullModel& model, const Eigen::MatrixXd& loads);

} // namespace trackbed::track
