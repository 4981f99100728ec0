// Hertz contact ellipse of two elastic bodies from their principal curvatures and the
// normal load, with exact complete elliptic integrals (Hertz 1882; Timoshenko & Goodier,
// Theory of Elasticity, §140; Johnson, Contact Mechanics, §4.2). No m, n table.
//
// Frame: the local contact frame of one wheel–rail contact: x along the rolling direction
// (track x), y lateral in the tangent plane, z along the contact normal. The principal
// planes of both bodies are assumed aligned with x and y (true for a wheelset with small
// yaw). Curvature sign: positive for a convex surface, negative for a concave one (a
// wheel's flange root, for example). SI units: 1/m, N, m, Pa.
#pragma once

namespace trackbed::contact {

/// Principal curvatures (1/m) of wheel and rail at the contact point.
struct ContactCurvatures {
    double wheelRolling = 0.0; ///< wheel in the x–z plane: cos(contact angle)/rolling radius
    double wheelLateral = 0.0; ///< wheel profile in the y–z plane (worn tread: often < 0)
    double railRolling = 0.0;  ///< rail in the x–z plane: 0 on straight rail
    double railLateral = 0.0;  ///< rail head profile in the y–z plane (crown radius⁻¹)
};

/// Wheel curvature in the rolling plane of a contact with contact angle δ (rad) on a wheel
/// of rolling radius r (m): cos δ / r (the normal section of the wheel at the contact).
double wheelRollingCurvature(double rollingRadius, double contactAngle);

struct ElasticMaterial {
    double youngModulus = 2.06e11; ///< Pa
    double poissonRatio = 0.3;
};

/// The dimensionless Hertz coefficients for a ratio of relative curvatures.
struct HertzCoefficients {
    double m = 1.0;            ///< semi-axis along the smaller curvature / c0
    double n = 1.0;            ///< semi-axis along the larger curvature / c0
    double approach = 1.0;     ///< G₈ = 2K(e)/(π m): approach relative to the sphere case
    double eccentricity = 0.0; ///< e = √(1 − (n/m)²)
};

/// Coefficients for a curvature ratio B/A >= 1 (larger over smaller relative curvature).
/// Solves B/A = [(a/b)² E(e) − K(e)]/[K(e) − E(e)] for e to round-off.
HertzCoefficients hertzCoefficients(double curvatureRatio);

/// Coefficients for the Hertz angle θ (rad), cos θ = (B − A)/(A + B), 0 < θ <= π/2.
HertzCoefficients hertzCoefficientsForAngle(double theta);

struct HertzEllipse {
    double a = 0.0;               ///< semi-axis along x (rolling direction), m
    double b = 0.0;               ///< semi-axis along y (lateral), m
    double approach = 0.0;        ///< normal approach δ of the two bodies, m
    double contactConstant = 0.0; ///< G = δ / N^{2/3}, m/N^{2/3} (independent of the load)
    double theta = 0.0;           ///< Hertz angle, rad
    double curvatureA = 0.0;      ///< relative curvature ½(wheelRolling + railRolling), 1/m
    double curvatureB = 0.0;      ///< relative curvature ½(wheelLateral + railLateral), 1/m
};

/// The load-independent part of an ellipse: solve it once per curvature set (for example
/// per entry of a contact-geometry table) and scale it per load with atLoad(), which costs
/// one cube root. a, b, approach below are per N^{1/3}, per N^{1/3} and per N^{2/3}.
struct HertzEllipseShape {
    HertzEllipse unit; ///< the ellipse for a load of 1 N

    /// The ellipse at `load` N (>= 0).
    HertzEllipse atLoad(double load) const;
};

/// Shape from the curvatures and materials (the costly eccentricity solve, ~1 µs).
/// Throws NumericalError as calcHertzEllipse does.
HertzEllipseShape calcHertzEllipseShape(const ContactCurvatures& curvatures,
                                        const ElasticMaterial& wheel, const ElasticMaterial& rail);

/// Ellipse for a normal load (N, >= 0; 0 gives a = b = δ = 0 but a valid G).
/// Throws NumericalError if A <= 0 or B <= 0 (no elliptic contact: conformal or concave
/// beyond the other body's convexity).
HertzEllipse calcHertzEllipse(const ContactCurvatures& curvatures, double load,
                              const ElasticMaterial& wheel, const ElasticMaterial& rail);

} // namespace trackbed::contact
