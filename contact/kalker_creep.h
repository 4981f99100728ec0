// Kalker's linear creep theory for one wheel–rail contact: coefficients C11, C22, C23, C33
// (Kalker, Three-dimensional elastic bodies in rolling contact, Kluwer 1990, Table E.3),
// creep coefficients f11, f22, f23, f33, creep forces and spin moment, and an optional
// Shen–Hedrick–Elkins saturation (off by default).
//
// Frame: the contact frame of contact.h/creepage.h: x along the rolling direction (track
// x), y lateral in the tangent plane, z the contact normal pointing from the rail into the
// wheel. Forces and moment act on the WHEEL. Creepages are the wheel's sliding velocity
// relative to the rail divided by the rolling speed (dimensionless; spin in 1/m).
// Signs are the study's: Fx = −f11 ξx; Fy = −f22 ξy − f23 ξsp; Mz = f23 ξy − f33 ξsp.
//
// Interpolation: linear in ν between the columns ν = 0, 0.25, 0.5 (so ν = 0.3 reproduces
// the VTCM ν = 0.3 table); linear in g between rows 0.1 … 1.0 on each branch (g = a/b when
// a <= b, g = b/a when b < a). Below g = 0.1 C11, C22, C23 follow Kalker's small-g
// asymptotes scaled to meet the table at g = 0.1 (continuous); C33 grows as 1/g on the
// a < b branch and is held constant on the b < a branch (both match the table's trend
// from 0.2 to 0.1 within 4 %). SI units: N, N·m, N·m², m, Pa.
#pragma once

namespace trackbed::contact {

/// Kalker's dimensionless coefficients for one ellipse.
struct KalkerCoefficients {
    double c11 = 0.0, c22 = 0.0, c23 = 0.0, c33 = 0.0;
};

/// Coefficients for semi-axes a (rolling, m) and b (lateral, m) and Poisson's ratio in [0, 0.5].
KalkerCoefficients kalkerCoefficients(double a, double b, double poissonRatio);

/// Table point of docs/reference/contact-tables.md §3.2–3.3:
/// branch aOverB = true for g = a/b <= 1, false for g = b/a <= 1;
/// row 0…9 is g = 0.1…1.0; column 0, 1, 2 is ν = 0, 0.25, 0.5. For tests and reports.
KalkerCoefficients kalkerTableEntry(bool aOverB, int row, int column);

/// Creep coefficients of one contact.
struct CreepCoefficients {
    double f11 = 0.0; ///< N       G c² C11, c = √(ab)
    double f22 = 0.0; ///< N       G c² C22
    double f23 = 0.0; ///< N·m     G c³ C23
    double f33 = 0.0; ///< N·m²    G c⁴ C33
};

/// f11 … f33 from the semi-axes (m), shear modulus G (Pa) and Poisson's ratio.
CreepCoefficients calcCreepCoefficients(double a, double b, double shearModulus,
                                        double poissonRatio);

/// Creepages of one contact (see creepage.h for how they follow from the kinematics).
struct Creepages {
    double longitudinal = 0.0; ///< ξx, −
    double lateral = 0.0;      ///< ξy, −
    double spin = 0.0;         ///< ξsp, 1/m
};

/// Creep forces on the wheel in the contact frame.
struct CreepForces {
    double fx = 0.0; ///< N, longitudinal
    double fy = 0.0; ///< N, lateral in the tangent plane
    double mz = 0.0; ///< N·m, spin moment about the contact normal
};

/// Saturation of the linear forces. Off by default: the study uses linear creep.
struct CreepSaturation {
    bool enabled = false;
    double friction = 0.3; ///< Coulomb coefficient μ
};

/// Kalker linear creep forces; with saturation enabled, Shen, Hedrick & Elkins (1983,
/// VSD 12:79–83) scale Fx, Fy and Mz by ε = μN(β − β²/3 + β³/27)/F for β = F/(μN) <= 3,
/// μN/F beyond, so |(Fx, Fy)| never exceeds μN. normalLoad in N (>= 0).
CreepForces calcCreepForces(const CreepCoefficients& f, const Creepages& creepages,
                            double normalLoad = 0.0, const CreepSaturation& saturation = {});

} // namespace trackbed::contact
