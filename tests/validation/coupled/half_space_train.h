// The static train on an elastic half-space: an estimate of σzz at depth below the track that
// is independent of the finite-element model, for the depth checks of the 30 t study test.
//
// Each axle load is shared among the sleepers by the beam-on-elastic-foundation rail-seat
// reaction (Hetényi; Esveld, Modern Railway Track, 2001, §6):
//     R(x) = P β a/2 · e^{−β|x|} (cos β|x| + sin β|x|),   a the sleeper spacing,
// and each sleeper's load stands as a uniform pressure on its footprint (length × width) at
// the sleeper bottom. σzz follows from Boussinesq's half-space (tests/validation/boussinesq.h),
// at the true depth, or at Odemark's equivalent depth for the layers above (each layer of
// thickness h and modulus E_i counts as h (E_i / E)^{1/3} of the layer the point lies in;
// Odemark 1949, as used in Ullidtz, Pavement Analysis, 1987). The maximum is taken over train
// positions. Frames: x along the track, y left, depth down from the sleeper bottom; SI units.
#pragma once

#include <vector>

namespace trackbed::validation {

struct StaticTrain {
    double axleLoad = 0.0;      ///< N
    double axleSpacing = 0.0;   ///< within a bogie (m)
    double bogieCentres = 0.0;  ///< distance between a car's bogie centres (m)
    double carLength = 0.0;     ///< coupler to coupler (m)
    int cars = 0;
};

struct SleeperSupport {
    double spacing = 0.0;       ///< m
    double length = 0.0;        ///< along y (m)
    double width = 0.0;         ///< along x (m)
    double beta = 0.0;          ///< BOEF characteristic wavenumber (1/m)
};

/// One layer below the sleepers, top to bottom.
struct ElasticLayer {
    double thickness = 0.0;     ///< m
    double youngsModulus = 0.0; ///< Pa
};

/// Maximum over train positions of Boussinesq's σzz (Pa) at `depth` below the sleeper bottom
/// under lateral offset `y`, the probe under a sleeper centre in the middle of the train.
double maxHalfSpaceStress(const StaticTrain& train, const SleeperSupport& support, double depth,
                          double y);

/// Odemark's equivalent depth of the point `depth` below the top of `layers` (m): the layers
/// above the point's own layer transformed to its modulus; a point on an interface is in the
/// layer below it, and a point below the last layer in the last layer.
double odemarkDepth(const std::vector<ElasticLayer>& layers, double depth);

} // namespace trackbed::validation
