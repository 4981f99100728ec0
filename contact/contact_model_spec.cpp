#include "contact/contact_model_spec.h"

namespace trackbed::contact {

ContactModelSpec readContactModelSpec(TomlTable& t) {
    ContactModelSpec s;
    const std::string source =
        t.choice("contact_constant", "zhai_worn", {"zhai_conical", "zhai_worn", "hertz_ellipse"});
    s.contactConstant = source == "zhai_conical" ? ContactConstantSource::ZhaiConical
                        : source == "zhai_worn"  ? ContactConstantSource::ZhaiWorn
                                                 : ContactConstantSource::HertzEllipse;
    s.youngModulus = t.number("young_modulus", s.youngModulus, Range::positive());
    s.poissonRatio = t.number("poisson_ratio", s.poissonRatio, Range::halfOpen(0.0, 0.5));
    s.creepPoissonRatio = t.number("creep_poisson_ratio", s.creepPoissonRatio, Range::closed(0.0, 0.5));
    s.shearModulus = t.number("shear_modulus", s.youngModulus / (2.0 * (1.0 + s.creepPoissonRatio)),
                              Range::positive());
    s.saturation.enabled = t.boolean("saturation", false);
    s.saturation.friction = t.number("friction", s.saturation.friction, {0.0, 2.0, true, false});
    t.finish();
    return s;
}

} // namespace trackbed::contact
