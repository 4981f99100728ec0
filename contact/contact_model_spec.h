// The user's choices for the wheel–rail contact model, read from a TOML table: where the
// Hertz constant G comes from, the elastic constants, and creep saturation. SI units.
#pragma once

#include "common/toml_input.h"
#include "contact/hertz_contact.h"
#include "contact/kalker_creep.h"

namespace trackbed::contact {

enum class ContactConstantSource {
    ZhaiConical,  ///< zhaiContactConstant(r, TreadType::Conical)
    ZhaiWorn,     ///< zhaiContactConstant(r, TreadType::Worn)
    HertzEllipse, ///< calcHertzEllipse(...).contactConstant from the local curvatures
};

struct ContactModelSpec {
    ContactConstantSource contactConstant = ContactConstantSource::ZhaiWorn;
    double youngModulus = 2.06e11;    ///< Pa, for the Hertz ellipse (wheel and rail)
    double poissonRatio = 0.3;        ///< for the Hertz ellipse
    double creepPoissonRatio = 0.25;  ///< for Kalker's table (the study's codes use 0.25)
    double shearModulus = 2.06e11 / 2.5; ///< Pa, for f11…f33 (default E/(2(1+ν_creep)))
    CreepSaturation saturation;       ///< off by default
};

/// Keys (all optional): contact_constant ("zhai_conical", "zhai_worn", "hertz_ellipse"),
/// young_modulus (Pa), poisson_ratio [0, 0.5), creep_poisson_ratio [0, 0.5],
/// shear_modulus (Pa; default young_modulus/(2(1 + creep_poisson_ratio))),
/// saturation (bool), friction (0, 2]. Calls table.finish().
ContactModelSpec readContactModelSpec(TomlTable& table);

} // namespace trackbed::contact
