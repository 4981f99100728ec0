// The friction-wedge force law (vehicles/friction_wedge.h) against the statics of the wedge,
// the ideal Coulomb law it regularises and the energy-per-cycle definition of equivalent
// viscous damping (docs/reference/vehicle-parameters.md §5, closed-forms.md §6).
#include "vehicles/friction_wedge.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace tv = trackbed::vehicles;

namespace {

tv::FrictionWedgeParameters variableWedge() {
    tv::FrictionWedgeParameters p;
    p.damping = tv::WedgeDamping::Variable;
    p.count = 2;
    p.wedgeAngle = 45.0 * M_PI / 180.0;
    p.columnFriction = 0.3;
    p.slopeFriction = 0.3;
    p.springStiffness = 4e5;
    p.springDeflection = 0.039;
    p.slipVelocity = 0.05;
    return p;
}

tv::FrictionWedgeParameters constantWedge() {
    tv::FrictionWedgeParameters p = variableWedge();
    p.damping = tv::WedgeDamping::Constant;
    p.springStiffness = 5e5;
    p.springDeflection = 0.02;
    return p;
}

} // namespace

// The factors are checked against the wedge's two equilibrium equations written out here
// (not the closed form): with N_s = g P on the column, the inclined face's normal force N_b
// follows from the horizontal balance and the vertical balance must then hold, with both
// friction forces at their limits in the directions the sliding gives them.
TEST(FrictionWedge, GeometricFactorsBalanceTheWedge) {
    for (double angleDeg : {30.0, 37.5, 45.0, 55.0}) {
        for (double muC : {0.1, 0.3, 0.45}) {
            for (double muB : {0.0, 0.15, 0.3}) {
                tv::FrictionWedgeParameters p = variableWedge();
                p.wedgeAngle = angleDeg * M_PI / 180.0;
                p.columnFriction = muC;
                p.slopeFriction = muB;
                if (!tv::checkFrictionWedge(p).empty()) continue;
                const tv::FrictionWedge w(p);
                const double t = p.wedgeAngle, P = 1000.0;
                // Inclined-face normal (onto the wedge) n = (cos θ, −sin θ), its tangent up the
                // face s = (sin θ, cos θ); x towards the column, z up; column normal −N_s x.
                for (bool compressing : {true, false}) {
                    const double ns = (compressing ? w.getCompressionFactor() : w.getExtensionFactor()) * P;
                    // Column friction on the wedge opposes its sliding: up when it slides down.
                    const double columnFriction = compressing ? muC * ns : -muC * ns;
                    // Inclined-face friction opposes the wedge's slip relative to the bolster:
                    // into the gap's narrowing (down the face) in compression, up it in extension.
                    const double slope = compressing ? -muB : muB;
                    const double nb = ns / (std::cos(t) + slope * std::sin(t)); // horizontal balance
                    const double vertical = P + columnFriction - nb * std::sin(t) + slope * nb * std::cos(t);
                    // Sums of terms of order P = 1000 N: round-off 1e-9 N.
                    EXPECT_NEAR(vertical, 0.0, 1e-9)
                        << angleDeg << " deg, mu_c " << muC << ", mu_b " << muB << (compressing ? " compression" : " extension");
                    EXPECT_GT(nb, 0.0);
                }
            }
        }
    }
    // Frictionless inclined face: the textbook wedge, N = P / (tan θ ∓ μ_c).
    tv::FrictionWedgeParameters p = variableWedge();
    p.slopeFriction = 0.0;
    const tv::FrictionWedge w(p);
    EXPECT_NEAR(w.getCompressionFactor(), 1.0 / (1.0 - 0.3), 1e-14);
    EXPECT_NEAR(w.getExtensionFactor(), 1.0 / (1.0 + 0.3), 1e-14);
}

TEST(FrictionWedge, SpringForceOfBothDesigns) {
    const tv::FrictionWedge v(variableWedge()), c(constantWedge());
    // Variable: n k (δ0 + d_z), unloaded past the free length. Constant: n k δ_c whatever d_z.
    // Products of a few decimal numbers: 1e-9 N of ~3e4 N.
    EXPECT_NEAR(v.calcSpringForce(0.0), 2 * 4e5 * 0.039, 1e-9);
    EXPECT_NEAR(v.calcSpringForce(0.039), 2 * v.calcSpringForce(0.0), 1e-9);
    EXPECT_NEAR(v.calcSpringForce(-0.01), 2 * 4e5 * 0.029, 1e-9);
    EXPECT_EQ(v.calcSpringForce(-0.05), 0.0);
    for (double d : {-0.05, 0.0, 0.03}) EXPECT_NEAR(c.calcSpringForce(d), 2 * 5e5 * 0.02, 1e-9);
}

// Sliding at many slip velocities the force is the Coulomb force to tanh's accuracy, directed
// against the side frame's sliding relative to the bolster; at rest it vanishes, and its slope
// there is the stick-band damper μ_c P ḡ / v_s.
TEST(FrictionWedge, RegularisedForceIsCoulombWhenSlidingAndADamperAtRest) {
    const tv::FrictionWedge w(variableWedge());
    const double vs = 0.05;
    for (double d : {-0.02, 0.0, 0.03}) {
        // 20 v_s: tanh(20) = 1 − 8e-18, so only round-off (1e-9 N of ~1e4 N) separates them.
        const auto down = w.calcForceOnSideFrame(d, 0.0, 20 * vs);
        EXPECT_NEAR(down[1], -w.calcCoulombFriction(d, true), 1e-9);
        EXPECT_EQ(down[0], 0.0);
        const auto up = w.calcForceOnSideFrame(d, 0.0, -20 * vs);
        EXPECT_NEAR(up[1], w.calcCoulombFriction(d, false), 1e-9);
        // Lateral sliding: the mean factor, against the lateral sliding.
        const auto side = w.calcForceOnSideFrame(d, -20 * vs, 0.0);
        EXPECT_NEAR(side[0], w.calcCoulombLateralFriction(d), 1e-9);
        // Oblique sliding: the magnitude is μ_c N, the direction that of −ḋ.
        const double vy = 0.3, vz = 0.4, n = w.calcNormalForce(d, vz);
        const auto oblique = w.calcForceOnSideFrame(d, vy, vz);
        EXPECT_NEAR(std::hypot(oblique[0], oblique[1]), 0.3 * n * std::tanh(0.5 / vs), 1e-9);
        EXPECT_NEAR(oblique[0] * vz - oblique[1] * vy, 0.0, 1e-9);
        EXPECT_LT(oblique[0] * vy + oblique[1] * vz, 0.0);
    }
    const auto rest = w.calcForceOnSideFrame(0.01, 0.0, 0.0);
    EXPECT_EQ(rest[0], 0.0);
    EXPECT_EQ(rest[1], 0.0);
    // Central difference over ±1e-6 v_s: the truncation error is O(ε²) ~ 1e-12 relative; the
    // round-off of a difference of forces ~1 N over 1e-7 m/s is ~1e-9 relative.
    const double eps = 1e-6 * vs;
    const double mean = 0.5 * (w.getCompressionFactor() + w.getExtensionFactor());
    const double expected = 0.3 * w.calcSpringForce(0.0) * mean / vs;
    const double slopeZ = -(w.calcForceOnSideFrame(0.0, 0.0, eps)[1] - w.calcForceOnSideFrame(0.0, 0.0, -eps)[1]) / (2 * eps);
    const double slopeY = -(w.calcForceOnSideFrame(0.0, eps, 0.0)[0] - w.calcForceOnSideFrame(0.0, -eps, 0.0)[0]) / (2 * eps);
    EXPECT_NEAR(slopeZ / expected, 1.0, 1e-6);
    EXPECT_NEAR(slopeY / expected, 1.0, 1e-6);
}

// The stability bound of the stick-band damper must not be exceeded anywhere: the slope
// −∂F/∂ḋ sampled over ±20 v_s in both directions stays at or below calcLargestSlipDamping.
TEST(FrictionWedge, LargestSlipDampingBoundsTheSlopeEverywhere) {
    for (const auto& p : {variableWedge(), constantWedge()}) {
        const tv::FrictionWedge w(p);
        const double vs = p.slipVelocity, d = p.springDeflection; // twice the static spring force
        const double bound = w.calcLargestSlipDamping(d);
        double largest = 0.0;
        for (int i = -2000; i <= 2000; ++i) {
            const double v = 0.01 * i * vs, h = 1e-4 * vs;
            largest = std::max(largest, -(w.calcForceOnSideFrame(d, 0.0, v + h)[1] - w.calcForceOnSideFrame(d, 0.0, v - h)[1]) / (2 * h));
            largest = std::max(largest, -(w.calcForceOnSideFrame(d, v + h, 0.0)[0] - w.calcForceOnSideFrame(d, v - h, 0.0)[0]) / (2 * h));
        }
        EXPECT_LE(largest, bound * (1 + 1e-6)); // finite-difference error ~1e-8 relative
        // Not far above it either: the bound takes the larger direction factor, the true
        // largest slope lies between the mean and the larger factor.
        EXPECT_GT(largest, 0.75 * bound);
    }
}

// Equivalent viscous damping: the element's energy per cycle (its force integrated over a
// harmonic cycle, calcEquivalentDamping) against c_eq = 4 F̄ / (π ω X) of ideal Coulomb
// friction (closed-forms.md §6.2), F̄ the mean of the compression and extension friction.
// The regularisation dissipates less near each turning point; for v_s ≪ ω X the relative
// deficit is (π²/24) (v_s / ω X)² (vehicle-parameters.md §5.2), which the test checks too.
TEST(FrictionWedge, EquivalentDampingMatchesTheEnergyPerCycle) {
    const double omega = 2 * M_PI * 2.33, x = 0.02; // within the variable wedge's δ0 = 0.039 m
    for (const auto& base : {variableWedge(), constantWedge()}) {
        for (double ratio : {0.002, 0.01, 0.05}) { // v_s / (ω X)
            tv::FrictionWedgeParameters p = base;
            p.slipVelocity = ratio * omega * x;
            const tv::FrictionWedge w(p);
            const double mean = 0.5 * (w.calcCoulombFriction(0.0, true) + w.calcCoulombFriction(0.0, false));
            const double coulomb = 4 * mean / (M_PI * omega * x);
            EXPECT_NEAR(w.calcCoulombEquivalentDamping(tv::WedgeSliding::Vertical, x, omega) / coulomb, 1.0, 1e-12);
            const double element = w.calcEquivalentDamping(tv::WedgeSliding::Vertical, x, omega);
            const double deficit = 1.0 - element / coulomb, predicted = M_PI * M_PI / 24 * ratio * ratio;
            // The next term of the expansion is O(ratio²) relative to the deficit (0.2 % at ratio
            // 0.05, 4 % at 0.2): 1 % covers it up to 0.05; the quadrature's error is below 1e-9.
            EXPECT_NEAR(deficit / predicted, 1.0, 0.01) << "ratio " << ratio << ": " << element << " against " << coulomb;
            // Lateral: no vertical motion, so the mean factor throughout (same formula).
            const double lateralCoulomb = 4 * w.calcCoulombLateralFriction(0.0) / (M_PI * omega * x);
            EXPECT_NEAR(w.calcCoulombEquivalentDamping(tv::WedgeSliding::Lateral, x, omega) / lateralCoulomb, 1.0, 1e-12);
            const double lateral = w.calcEquivalentDamping(tv::WedgeSliding::Lateral, x, omega);
            EXPECT_NEAR((1.0 - lateral / lateralCoulomb) / predicted, 1.0, 0.01) << "ratio " << ratio;
        }
        // Far below the slip velocity the element is the stick-band damper μ_c P ḡ / v_s
        // (the next term of tanh is (ω X / v_s)² / 4 relative: 2.5e-7 at ω X = 1e-3 v_s).
        const tv::FrictionWedge w(base);
        const double vs = base.slipVelocity, small = 1e-3 * vs / omega;
        const double damper = base.columnFriction * w.calcSpringForce(0.0) * 0.5 *
                              (w.getCompressionFactor() + w.getExtensionFactor()) / vs;
        EXPECT_NEAR(w.calcEquivalentDamping(tv::WedgeSliding::Vertical, small, omega) / damper, 1.0, 1e-6);
        EXPECT_NEAR(w.calcEquivalentDamping(tv::WedgeSliding::Lateral, small, omega) / damper, 1.0, 1e-6);
    }
}

// A variable wedge whose amplitude exceeds its spring's static deflection is unloaded over
// part of the cycle: E = μ_c (g_c + g_e) n k (X + δ0)² / 2 (closed-forms.md §6.2).
TEST(FrictionWedge, EquivalentDampingOfAnUnloadingVariableWedge) {
    tv::FrictionWedgeParameters p = variableWedge();
    p.slipVelocity = 1e-4; // ratio v_s / ω X ≈ 1e-3 at X = 2 δ0: regularisation below 1e-6
    const tv::FrictionWedge w(p);
    const double omega = 2 * M_PI * 2.33, x = 2 * p.springDeflection;
    const double energy = 0.3 * (w.getCompressionFactor() + w.getExtensionFactor()) * 2 * 4e5 * 0.5 * std::pow(x + 0.039, 2);
    const double closed = energy / (M_PI * omega * x * x);
    EXPECT_NEAR(w.calcCoulombEquivalentDamping(tv::WedgeSliding::Vertical, x, omega) / closed, 1.0, 1e-12);
    // The spring force's kink where the wedge unloads makes the trapezoidal rule second order:
    // 1e-5 relative with its ≥ 4096 points.
    EXPECT_NEAR(w.calcEquivalentDamping(tv::WedgeSliding::Vertical, x, omega) / closed, 1.0, 1e-5);
}

TEST(FrictionWedge, RefusesWedgesThatCannotSlide) {
    auto problem = [](auto edit) {
        tv::FrictionWedgeParameters p = variableWedge();
        edit(p);
        return tv::checkFrictionWedge(p).key;
    };
    EXPECT_EQ(problem([](auto&) {}), "");
    EXPECT_EQ(problem([](auto& p) { p.count = 0; }), "count");
    EXPECT_EQ(problem([](auto& p) { p.count = 9; }), "count");
    EXPECT_EQ(problem([](auto& p) { p.wedgeAngle = 0.0; }), "wedge_angle_deg");
    EXPECT_EQ(problem([](auto& p) { p.wedgeAngle = M_PI / 2; }), "wedge_angle_deg");
    EXPECT_EQ(problem([](auto& p) { p.columnFriction = 0.0; }), "mu_column");
    EXPECT_EQ(problem([](auto& p) { p.columnFriction = 1.5; }), "mu_column");
    EXPECT_EQ(problem([](auto& p) { p.slopeFriction = -0.1; }), "mu_slope");
    EXPECT_EQ(problem([](auto& p) { p.springStiffness = 0.0; }), "spring_k");
    EXPECT_EQ(problem([](auto& p) { p.slipVelocity = 0.0; }), "slip_velocity");
    EXPECT_EQ(problem([](auto& p) { p.damping = tv::WedgeDamping::Constant; p.springDeflection = 0.0; }),
              "preload_deflection");
    // Locks in compression: tan 10° = 0.18 < μ_c = 0.3 with a frictionless inclined face.
    EXPECT_EQ(problem([](auto& p) { p.wedgeAngle = 10 * M_PI / 180; p.slopeFriction = 0.0; }), "wedge_angle_deg");
    // Locks in extension: tan(5° − atan 0.5) = −0.40 < −μ_c.
    EXPECT_EQ(problem([](auto& p) { p.wedgeAngle = 5 * M_PI / 180; p.slopeFriction = 0.5; }), "wedge_angle_deg");
    // θ + φ_b ≥ 90°: the inclined face no longer presses the wedge on the column.
    EXPECT_EQ(problem([](auto& p) { p.wedgeAngle = 80 * M_PI / 180; p.slopeFriction = 0.5; }), "wedge_angle_deg");
}
