#include "half_space_train.h"

#include "tests/validation/boussinesq.h"

#include <algorithm>
#include <cmath>

namespace trackbed::validation {

namespace {

std::vector<double> axlePositions(const StaticTrain& t, double shift) {
    std::vector<double> x;
    for (int c = 0; c < t.cars; ++c) {
        const double centre = shift - c * t.carLength;
        for (double b : {0.5 * t.bogieCentres, -0.5 * t.bogieCentres})
            for (double w : {0.5 * t.axleSpacing, -0.5 * t.axleSpacing}) x.push_back(centre + b + w);
    }
    return x;
}

} // namespace

double maxHalfSpaceStress(const StaticTrain& train, const SleeperSupport& s, double depth,
                          double y) {
    // Sleepers within reach of the probe (x = 0 at a sleeper centre): beyond 10 depths plus the
    // footprint the half-space influence is below 1e-4 of the nearest.
    const int reach = static_cast<int>(std::ceil((10 * depth + s.length) / s.spacing));
    // The BOEF reaction has decayed to e^{−12} ≈ 6e-6 beyond 12/β.
    const double cutoff = 12.0 / s.beta;
    double best = 0.0;
    // Train positions: the middle car's centre over one car length around the probe, 0.05 m
    // apart (a twelfth of the sleeper spacing).
    const double middle = 0.5 * (train.cars - 1) * train.carLength;
    for (double shift = middle - 0.5 * train.carLength; shift <= middle + 0.5 * train.carLength;
         shift += 0.05) {
        const std::vector<double> axles = axlePositions(train, shift);
        double sigma = 0.0;
        for (int k = -reach; k <= reach; ++k) {
            const double xs = k * s.spacing;
            double load = 0.0;
            for (double xa : axles) {
                const double r = std::abs(xs - xa);
                if (r > cutoff) continue;
                load += train.axleLoad * s.beta * s.spacing / 2 * std::exp(-s.beta * r) *
                        (std::cos(s.beta * r) + std::sin(s.beta * r));
            }
            if (load == 0.0) continue;
            const double q = load / (s.length * s.width);
            sigma += rectangleStress(q, xs - 0.5 * s.width, xs + 0.5 * s.width, -0.5 * s.length,
                                     0.5 * s.length, 0.0, y, depth);
        }
        best = std::max(best, sigma);
    }
    return best;
}

double odemarkDepth(const std::vector<ElasticLayer>& layers, double depth) {
    double top = 0.0;
    size_t i = 0;
    // A point on an interface belongs to the layer below it (1e-9 m absorbs rounding).
    while (i + 1 < layers.size() && depth >= top + layers[i].thickness - 1e-9)
        top += layers[i++].thickness;
    const double e = layers[i].youngsModulus;
    double equivalent = depth - top;
    for (size_t k = 0; k < i; ++k)
        equivalent += layers[k].thickness * std::cbrt(layers[k].youngsModulus / e);
    return equivalent;
}

} // namespace trackbed::validation
