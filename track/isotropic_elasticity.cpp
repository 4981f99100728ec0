#include "track/isotropic_elasticity.h"

#include <cmath>

namespace trackbed::track {

namespace {
double lameLambda(const ElasticMaterial& m) {
    return m.youngsModulus * m.poissonRatio /
           ((1.0 + m.poissonRatio) * (1.0 - 2.0 * m.poissonRatio));
}
double shearModulus(const ElasticMaterial& m) {
    return m.youngsModulus / (2.0 * (1.0 + m.poissonRatio));
}
} // namespace

Matrix6d isotropicElasticity(const ElasticMaterial& m) {
    const double lambda = lameLambda(m), mu = shearModulus(m);
    Matrix6d d = Matrix6d::Zero();
    for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) d(i, j) = lambda;
        d(i, i) = lambda + 2.0 * mu;
        d(i + 3, i + 3) = mu;
    }
    return d;
}

double pWaveSpeed(const ElasticMaterial& m) {
    return std::sqrt((lameLambda(m) + 2.0 * shearModulus(m)) / m.density);
}

double sWaveSpeed(const ElasticMaterial& m) { return std::sqrt(shearModulus(m) / m.density); }

} // namespace trackbed::track
