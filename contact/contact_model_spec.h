// The user's choices for the wheel–rail contact model, read from the [contact] table of a
// track description (tracks/*.toml): where the Hertz constant G comes from, the elastic
// constants, creep (its geometry, saturation, the speed below which it is off) and the limits
// at which a run stops. Every key is optional; the defaults are the values the couplings
// used before the table existed. SI units (the one speed key says km/h in its name).
// Frame of the geometry: the track frame (x along the track, y left, z up).
#pragma once

#include "common/toml_input.h"
#include "contact/contact_geometry.h"
#include "contact/hertz_ellipse.h"
#include "contact/kalker_creep.h"
#include "contact/profile_curve.h"

#include <memory>
#include <string>

namespace trackbed::contact {

enum class ContactConstantSource {
    ZhaiConical,  ///< zhaiContactConstant(r, TreadType::Conical)
    ZhaiWorn,     ///< zhaiContactConstant(r, TreadType::Worn)
    HertzEllipse, ///< calcHertzEllipse(...).contactConstant from the curvatures of the centred wheelset
};

/// Where the creep geometry (rolling radii, contact angles, curvatures) comes from.
enum class TreadGeometry {
    EquivalentCone, ///< conicity λ on both wheels, a rail crown of one radius
    Profiles,       ///< wheel and rail profile files, tabulated by ContactGeometryTable
};

struct ContactModelSpec {
    ContactConstantSource contactConstant = ContactConstantSource::ZhaiWorn;
    double youngModulus = 2.06e11;    ///< Pa, wheel and rail steel, for the Hertz ellipse
    double poissonRatio = 0.3;        ///< for the Hertz ellipse
    double creepPoissonRatio = 0.25;  ///< for Kalker's table (the study's codes use 0.25)
    double shearModulus = 2.06e11 / 2.5; ///< Pa, for f11…f33 (default E/(2(1+ν_creep)))
    CreepSaturation saturation;       ///< off by default
    /// Below this speed creep is off (m/s; 20 km/h). Kalker's forces act on creepages of the
    /// order velocity/V, so their damping grows as f22/V: stiffer at walking pace than an
    /// explicit step of 1e-4 s can follow (docs/coupling.md, "What is integrated").
    double creepMinSpeed = 20.0 / 3.6;

    TreadGeometry geometry = TreadGeometry::EquivalentCone;
    double conicity = 0.05;           ///< 1:20 tread (TB/T 449 conical profile)
    double railCrownRadius = 0.30;    ///< m: 60/75 kg/m rail head (docs/reference/contact-tables.md §1.4)
    /// Profiles (geometry = Profiles only): the wheel's dr_m and the rail's z_m curves.
    std::shared_ptr<const ProfileCurve> wheelProfile, railProfile;
    double railCant = 1.0 / 40.0;     ///< rad, rail inclination towards the track centre (profiles)

    /// Lateral wheelset displacement at which the flange would have climbed the rail (m).
    double derailmentLateral = 0.03;
    /// A wheel out of contact longer than this has left the rail (s).
    double maxLossOfContact = 0.05;

    ElasticMaterial steel() const { return {youngModulus, poissonRatio}; }
};

/// Keys (all optional): contact_constant ("zhai_conical", "zhai_worn", "hertz_ellipse"),
/// youngs_modulus (Pa), poisson_ratio [0, 0.5), creep_poisson_ratio [0, 0.5],
/// shear_modulus (Pa; default youngs_modulus/(2(1 + creep_poisson_ratio))), saturation
/// (bool), friction (0, 2], creep_min_speed_kmh, geometry ("equivalent_cone", "profiles"),
/// conicity and rail_crown_radius (equivalent_cone only), wheel_profile, rail_profile and
/// rail_cant (profiles only; profile paths relative to the folder of the table's file),
/// derailment_lateral_displacement (m), max_loss_of_contact_time (s). Ranges and reasons in
/// docs/input-checks.md. Reads the profile files. Calls table.finish().
ContactModelSpec readContactModelSpec(TomlTable& table);

/// The [contact] table of a track description file; the defaults when the file has none.
/// Reads no other table (the track reader checks those).
ContactModelSpec readTrackContactModel(const std::string& trackFile);

/// Principal curvatures at the contact of a centred wheelset on the equivalent cone:
/// wheel cos(atan λ)/r in the rolling plane, a straight generator laterally, the rail crown.
ContactCurvatures equivalentConeCurvatures(const ContactModelSpec& spec, double rollingRadius);

/// How a wheelset's profiles are placed on the track's rails: tape circles at
/// ±`tapeCircleOffset` (m) from the wheelset centre, rail head centres at ±`railCentreOffset`
/// (m) from the track centre, the spec's rail cant. Table range and step: contact_geometry.h.
WheelRailPlacement profilePlacement(const ContactModelSpec& spec, double wheelRadius,
                                    double tapeCircleOffset, double railCentreOffset);

/// Principal curvatures at the contact of the centred wheelset, from the spec's geometry:
/// the equivalent cone, or one contact search on the profiles (geometry = Profiles).
ContactCurvatures centredCurvatures(const ContactModelSpec& spec, double wheelRadius,
                                    double tapeCircleOffset, double railCentreOffset);

/// G (m/N^{2/3}) of a wheel of rolling radius `wheelRadius` (m): Zhai's fit for the chosen
/// tread, or the Hertz ellipse of `centredCurvatures` with the spec's steel.
double contactConstantOf(const ContactModelSpec& spec, double wheelRadius,
                         const ContactCurvatures& centredCurvatures);

/// One line for summaries: "Zhai, worn tread", "Hertz ellipse", …
std::string describeContactConstant(const ContactModelSpec& spec);
/// One line for summaries: "equivalent cone, conicity 0.05, rail crown radius 0.3 m" or
/// "profiles lm_worn_wheel.csv on chn75_rail.csv, rail cant 0.025 rad".
std::string describeTreadGeometry(const ContactModelSpec& spec);

} // namespace trackbed::contact
