// Isotropic linear elasticity in Voigt form for the solid elements.
// Strain order: εxx, εyy, εzz, γyz, γxz, γxy (engineering shears); stress order σxx, σyy,
// σzz, σyz, σxz, σxy, the order of FullModel::probeStress. Frame-independent (isotropic).
#pragma once

#include "track/track_description.h"

#include <Eigen/Dense>

namespace trackbed::track {

using Matrix6d = Eigen::Matrix<double, 6, 6>;

/// D with σ = D ε. Lamé constants from E and ν (e.g. Timoshenko & Goodier, §6).
Matrix6d isotropicElasticity(const ElasticMaterial& material);

/// Body-wave speeds of the material (m/s): P wave √((λ+2μ)/ρ), S wave √(μ/ρ).
double pWaveSpeed(const ElasticMaterial& material);
double sWaveSpeed(const ElasticMaterial& material);

} // namespace trackbed::track
