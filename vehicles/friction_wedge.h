// FrictionWedge: the friction wedges at one side of a three-piece bogie, between the bolster
// (above) and a side frame (below), as a force law without Simbody (friction_wedge_force.h
// applies it to the bodies). The statics, the regularisation and the closed forms are in
// docs/reference/vehicle-parameters.md §5; the tag that describes one is in docs/vehicles.md.
//
// Frame: the track frame (x along the track, y left, z up). The wedges bear on the side
// frame's columns, vertical faces normal to x; the friction acts in their plane (y, z).
// Relative motion at the element's point: d = p_side_frame − p_bolster (m), zero in the design
// configuration; d_z > 0 is compression (the bolster moving down onto the spring nest), ḋ its
// rate (m/s). Forces are those on the side frame (N); the bolster receives the opposite.
// Units SI: m, m/s, N, N/m, N·s/m, rad, rad/s.
//
// The wedge (massless, rigid) is pushed up into the gap between the bolster's inclined face
// and the column by its spring, force P. Its column normal force N is P times a geometric
// factor that depends on the direction it slides in (both faces at limiting friction):
//   compression (wedge sliding down, against its spring):  N = P / (tan(θ + φ_b) − μ_c)
//   extension   (wedge sliding up, with its spring):       N = P / (tan(θ − φ_b) + μ_c)
// θ the angle between the inclined face and the column face, μ_c the column friction
// coefficient, φ_b = atan μ_b the friction angle of the inclined face. The friction on the
// side frame is μ_c N along the bolster's sliding velocity, so it opposes ḋ.
//   constant damping: P = n k δ_c, the control springs (seated on the bolster) keep their
//     preload deflection δ_c: the wedges move with the bolster, so their travel in the
//     pocket, and with it P, does not change with the bolster's motion;
//   variable damping: P = n k max(0, δ_0 + d_z), the wedge springs stand in the spring nest
//     on the side frame and deflect with it (δ_0 the nest's static deflection), so N follows
//     the load on the nest. Their vertical stiffness is part of the nest's rail:suspension
//     element (kz); this element adds only the friction.
// Regularised Coulomb friction (velocity scale v_s) in the column plane, with the direction
// factor blended smoothly by the sign of the vertical sliding:
//   F = −μ_c N(d_z, ḋ_z) tanh(|ḋ_t| / v_s) ḋ_t / |ḋ_t|,  ḋ_t = (ḋ_y, ḋ_z),
//   N = P (ḡ + ½ Δg tanh(ḋ_z / v_s)),  ḡ, Δg the mean and difference (compression − extension)
// of the two factors. Inside the stick band the element is a damper of slope μ_c N / v_s,
// which bounds the fixed-step integrators' step (friction_wedge_stability.h).
#pragma once

#include <array>
#include <string>

namespace trackbed::vehicles {

enum class WedgeDamping { Constant, Variable };

/// The direction of a harmonic relative motion for the equivalent damping.
enum class WedgeSliding { Vertical, Lateral };

/// Default slip velocity v_s (m/s): docs/reference/vehicle-parameters.md §5.2 gives the
/// reasons (the fixed-step integrators' stability at the run's step of 2.5e-4 s against the
/// velocities of the car body's ride motions).
constexpr double kDefaultSlipVelocity = 0.05;

struct FrictionWedgeParameters {
    WedgeDamping damping = WedgeDamping::Variable;
    int count = 2;                 ///< wedges at this bogie side
    double wedgeAngle = 0.0;       ///< θ, inclined face to column face (rad), in (0, π/2)
    double columnFriction = 0.0;   ///< μ_c, > 0
    double slopeFriction = 0.0;    ///< μ_b, ≥ 0
    double springStiffness = 0.0;  ///< per wedge (N/m): control spring or wedge spring
    /// Constant damping: the control springs' preload deflection δ_c. Variable damping: the
    /// wedge springs' deflection in the design configuration, δ_0 (the spring nest's static
    /// deflection, set when the vehicle is built). m, ≥ 0.
    double springDeflection = 0.0;
    double slipVelocity = kDefaultSlipVelocity; ///< v_s (m/s), > 0
};

/// Why a parameter set cannot describe a sliding wedge, or "" if it can: the key at fault
/// ("wedge_angle_deg", "mu_column", …, as the tag names them) and what was expected.
struct WedgeProblem {
    std::string key, expected;
    bool empty() const { return key.empty(); }
};
WedgeProblem checkFrictionWedge(const FrictionWedgeParameters& parameters);

class FrictionWedge {
public:
    /// `parameters` must pass checkFrictionWedge (asserted).
    explicit FrictionWedge(const FrictionWedgeParameters& parameters);

    const FrictionWedgeParameters& getParameters() const { return p_; }
    /// Column normal force per unit spring force, sliding in compression / extension.
    double getCompressionFactor() const { return compressionFactor_; }
    double getExtensionFactor() const { return extensionFactor_; }

    /// Total spring force P on the wedges (N) at compression d_z (m).
    double calcSpringForce(double compression) const;
    /// Total column normal force N (N), direction factor blended by ḋ_z (see the banner).
    double calcNormalForce(double compression, double compressionRate) const;
    /// Friction on the side frame (N): {lateral y, vertical z}.
    std::array<double, 2> calcForceOnSideFrame(double compression, double lateralRate,
                                               double compressionRate) const;

    /// Ideal (unregularised) Coulomb friction force magnitude μ_c N (N) when sliding in
    /// compression (`compressing`) or extension at compression d_z; for lateral sliding
    /// (no vertical motion) the mean of the two.
    double calcCoulombFriction(double compression, bool compressing) const;
    double calcCoulombLateralFriction(double compression) const;

    /// Equivalent viscous damping (N·s/m) of ideal Coulomb wedges for a harmonic relative
    /// motion of amplitude X (m) and circular frequency ω (rad/s) about the design
    /// configuration, vertical (compression d_z = X sin ωt) or lateral (d_y = X sin ωt):
    /// the dissipated energy per cycle over π ω X² (docs/reference/closed-forms.md §6.2).
    double calcCoulombEquivalentDamping(WedgeSliding direction, double amplitude, double omega) const;
    /// The same for the element as implemented (regularised), its force integrated over one
    /// cycle by the trapezoidal rule. Tends to the Coulomb value when v_s ≪ ω X and to the
    /// stick-band slope μ_c N / v_s when ω X ≪ v_s.
    double calcEquivalentDamping(WedgeSliding direction, double amplitude, double omega) const;

    /// Largest slope |∂F/∂ḋ| of the force against the sliding velocity (N·s/m) for
    /// compressions up to `compression`: μ_c P max(factor) / v_s (the stick-band damper).
    double calcLargestSlipDamping(double compression) const;

private:
    FrictionWedgeParameters p_;
    double compressionFactor_ = 0.0, extensionFactor_ = 0.0;
};

} // namespace trackbed::vehicles
