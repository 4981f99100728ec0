#include "contact/contact_model_spec.h"

#include "contact/hertz_contact.h"

#include <cmath>
#include <filesystem>
#include <sstream>

namespace trackbed::contact {

namespace {

namespace fs = std::filesystem;

/// A profile file named by `key`: relative paths are taken from the folder of the file the
/// table was read from, so a track description and its profiles move together.
std::shared_ptr<const ProfileCurve> readProfile(TomlTable& t, const std::string& key,
                                                const std::string& column, const char* what) {
    const std::string text = t.string(key);
    fs::path path(text);
    if (path.is_relative()) path = fs::path(t.fileName()).parent_path() / path;
    std::error_code ec;
    if (text.empty() || !fs::is_regular_file(path, ec)) {
        t.fail(key, "\"" + text + "\"",
               std::string("a readable ") + what + " profile file (CSV with columns y_m," + column +
                   "; a relative path is taken from the folder of " + t.fileName() + ")");
    }
    return std::make_shared<const ProfileCurve>(ProfileCurve::readCsv(path.string(), column));
}

/// Keys that belong to the other geometry are refused rather than silently ignored.
void refuseOtherGeometryKeys(TomlTable& t, const std::vector<std::string>& keys, const char* geometry) {
    for (const auto& k : keys)
        if (t.has(k))
            t.fail(k, "(given)", std::string("no ") + k + " with geometry = \"" + geometry + "\"");
}

} // namespace

ContactModelSpec readContactModelSpec(TomlTable& t) {
    ContactModelSpec s;
    const std::string source =
        t.choice("contact_constant", "zhai_worn", {"zhai_conical", "zhai_worn", "hertz_ellipse"});
    s.contactConstant = source == "zhai_conical" ? ContactConstantSource::ZhaiConical
                        : source == "zhai_worn"  ? ContactConstantSource::ZhaiWorn
                                                 : ContactConstantSource::HertzEllipse;
    // Wheel and rail steels have E ≈ 2.1e11 Pa, G ≈ 8e10 Pa; a value a decade off is most
    // likely a unit slip (GPa or MPa typed as Pa), so the ranges stop there.
    s.youngModulus = t.number("youngs_modulus", s.youngModulus, Range::closed(2e10, 2e12));
    s.poissonRatio = t.number("poisson_ratio", s.poissonRatio, Range::halfOpen(0.0, 0.5));
    s.creepPoissonRatio = t.number("creep_poisson_ratio", s.creepPoissonRatio, Range::closed(0.0, 0.5));
    s.shearModulus = t.number("shear_modulus", s.youngModulus / (2.0 * (1.0 + s.creepPoissonRatio)),
                              Range::closed(1e10, 1e12));
    s.saturation.enabled = t.boolean("saturation", false);
    s.saturation.friction = t.number("friction", s.saturation.friction, {0.0, 2.0, true, false});
    // km/h, as every speed a user gives; converted once here.
    s.creepMinSpeed = t.number("creep_min_speed_kmh", 20.0, Range::closed(0.0, 500.0)) / 3.6;

    const std::string geometry = t.choice("geometry", "equivalent_cone", {"equivalent_cone", "profiles"});
    if (geometry == "equivalent_cone") {
        s.geometry = TreadGeometry::EquivalentCone;
        refuseOtherGeometryKeys(t, {"wheel_profile", "rail_profile", "rail_cant"}, "equivalent_cone");
        // Equivalent conicities of freight wheelsets lie between 0 (cylindrical) and about 0.5
        // (worn hollow treads); a negative one has no meaning for a symmetric wheelset.
        s.conicity = t.number("conicity", s.conicity, Range::closed(0.0, 0.5));
        // Rail crowns are 0.2–0.6 m (R300, R500); worn heads flatten to a few metres. Below
        // 5 cm or beyond 5 m is most likely millimetres typed as metres, or the reverse.
        s.railCrownRadius = t.number("rail_crown_radius", s.railCrownRadius, Range::closed(0.05, 5.0));
    } else {
        s.geometry = TreadGeometry::Profiles;
        refuseOtherGeometryKeys(t, {"conicity", "rail_crown_radius"}, "profiles");
        s.wheelProfile = readProfile(t, "wheel_profile", "dr_m", "wheel");
        s.railProfile = readProfile(t, "rail_profile", "z_m", "rail");
        // Rail cant 1:20 (0.05 rad) is the steepest in use, 1:40 the common one, 0 a vertical rail.
        s.railCant = t.number("rail_cant", s.railCant, Range::closed(0.0, 0.1));
    }
    // Wheel flanges are about 27–30 mm high above the tread; 0.1 m is far past any flange.
    s.derailmentLateral =
        t.number("derailment_lateral_displacement", s.derailmentLateral, {0.0, 0.1, true, false});
    s.maxLossOfContact = t.number("max_loss_of_contact_time", s.maxLossOfContact, {0.0, 10.0, true, false});
    t.finish();
    return s;
}

ContactModelSpec readTrackContactModel(const std::string& trackFile) {
    TomlTable root = TomlTable::parseFile(trackFile);
    std::optional<TomlTable> table = root.optionalTable("contact");
    if (!table) return ContactModelSpec{};
    return readContactModelSpec(*table);
}

ContactCurvatures equivalentConeCurvatures(const ContactModelSpec& spec, double rollingRadius) {
    ContactCurvatures k;
    // 2A, docs/reference/contact-tables.md §2.4
    k.wheelRolling = std::cos(std::atan(spec.conicity)) / rollingRadius;
    k.wheelLateral = 0.0; // conical tread: straight generator
    k.railRolling = 0.0;  // straight rail
    k.railLateral = 1.0 / spec.railCrownRadius;
    return k;
}

WheelRailPlacement profilePlacement(const ContactModelSpec& spec, double wheelRadius,
                                    double tapeCircleOffset, double railCentreOffset) {
    WheelRailPlacement p;
    p.nominalRollingRadius = wheelRadius;
    p.tapeCircleOffset = tapeCircleOffset;
    p.railCentreOffset = railCentreOffset;
    p.railCant = spec.railCant;
    return p;
}

ContactCurvatures centredCurvatures(const ContactModelSpec& spec, double wheelRadius,
                                    double tapeCircleOffset, double railCentreOffset) {
    if (spec.geometry == TreadGeometry::EquivalentCone) return equivalentConeCurvatures(spec, wheelRadius);
    WheelRailPlacement p = profilePlacement(spec, wheelRadius, tapeCircleOffset, railCentreOffset);
    p.maxDisplacement = p.step; // one displacement is all G needs: a table of three
    return ContactGeometryTable(*spec.wheelProfile, *spec.railProfile, p).solve(0.0).curvatures;
}

double contactConstantOf(const ContactModelSpec& spec, double wheelRadius,
                         const ContactCurvatures& centredCurvatures) {
    switch (spec.contactConstant) {
    case ContactConstantSource::ZhaiConical:
        return zhaiContactConstant(wheelRadius, TreadType::Conical);
    case ContactConstantSource::ZhaiWorn:
        return zhaiContactConstant(wheelRadius, TreadType::Worn);
    case ContactConstantSource::HertzEllipse:
        return calcHertzEllipse(centredCurvatures, 0.0, spec.steel(), spec.steel()).contactConstant;
    }
    return 0.0;
}

std::string describeContactConstant(const ContactModelSpec& spec) {
    switch (spec.contactConstant) {
    case ContactConstantSource::ZhaiConical: return "Zhai, conical tread";
    case ContactConstantSource::ZhaiWorn: return "Zhai, worn tread";
    case ContactConstantSource::HertzEllipse: return "Hertz ellipse of the centred wheelset";
    }
    return "";
}

std::string describeTreadGeometry(const ContactModelSpec& spec) {
    std::ostringstream o;
    if (spec.geometry == TreadGeometry::EquivalentCone) {
        o << "equivalent cone, conicity " << spec.conicity << ", rail crown radius "
          << spec.railCrownRadius << " m";
    } else {
        o << "profiles " << fs::path(spec.wheelProfile->name()).filename().string() << " on "
          << fs::path(spec.railProfile->name()).filename().string() << ", rail cant "
          << spec.railCant << " rad";
    }
    return o.str();
}

} // namespace trackbed::contact
