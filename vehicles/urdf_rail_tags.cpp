#include "vehicles/urdf_rail_tags.h"

#include "common/input_error.h"

#include <tinyxml.h>

#include <cerrno>
#include <cstdlib>
#include <set>
#include <sstream>

namespace trackbed::vehicles::detail {
namespace {

// What the project reads. Elements under <visual>/<collision>/<material> are urdfdom's
// business (they carry no dynamics) and are not inspected further.
const std::map<std::string, std::set<std::string>> kAttributes = {
    {"robot", {"name", "version", "xmlns:rail"}},
    {"link", {"name"}},
    {"inertial", {}},
    {"origin", {"xyz", "rpy"}},
    {"mass", {"value"}},
    {"inertia", {"ixx", "iyy", "izz", "ixy", "ixz", "iyz"}},
    {"joint", {"name", "type"}},
    {"parent", {"link"}},
    {"child", {"link"}},
    {"rail:vehicle", {"type", "axle_load_t", "length", "fixed_axle_spacing", "bogie_centre_distance"}},
    {"rail:wheelset", {"link", "radius", "profile", "contact_half_spacing"}},
    {"rail:suspension", {"stage", "parent", "child", "at", "kx", "ky", "kz", "cx", "cy", "cz"}},
};
const std::map<std::string, std::set<std::string>> kChildren = {
    {"robot", {"link", "joint", "material", "rail:vehicle", "rail:wheelset", "rail:suspension"}},
    {"link", {"inertial", "visual", "collision"}},
    {"inertial", {"origin", "mass", "inertia"}},
    {"joint", {"parent", "child", "origin"}},
};

std::string joinSet(const std::set<std::string>& names) {
    std::ostringstream out;
    bool first = true;
    for (const auto& n : names) {
        out << (first ? "" : ", ") << n;
        first = false;
    }
    return out.str();
}

std::string describe(const TiXmlElement& e) {
    std::string d = "<" + std::string(e.Value());
    if (const char* name = e.Attribute("name")) d += " name=\"" + std::string(name) + "\"";
    else if (const char* link = e.Attribute("link")) d += " link=\"" + std::string(link) + "\"";
    return d + ">";
}

[[noreturn]] void fail(const std::string& file, const TiXmlElement& e, const std::string& key,
                       const std::string& value, const std::string& expected) {
    InputLocation where{file, e.Row(), describe(e) + (key.empty() ? "" : " " + key)};
    throw InputError(where, value, expected);
}

void checkElement(const std::string& file, const TiXmlElement& e) {
    const std::string tag = e.Value();
    auto attrs = kAttributes.find(tag);
    if (attrs != kAttributes.end()) {
        for (const TiXmlAttribute* a = e.FirstAttribute(); a; a = a->Next()) {
            if (!attrs->second.count(a->Name()))
                fail(file, e, a->Name(), a->ValueStr(),
                     "no such attribute; allowed: " + joinSet(attrs->second));
        }
    }
    auto children = kChildren.find(tag);
    if (children == kChildren.end()) return;
    for (const TiXmlElement* c = e.FirstChildElement(); c; c = c->NextSiblingElement()) {
        if (!children->second.count(c->Value()))
            fail(file, *c, "", "unknown element inside <" + tag + ">",
                 "one of " + joinSet(children->second));
        checkElement(file, *c);
    }
}

std::string required(const std::string& file, const TiXmlElement& e, const char* key) {
    const char* v = e.Attribute(key);
    if (!v) fail(file, e, key, "(missing)", "the attribute to be given");
    return v;
}

double parseNumber(const std::string& file, const TiXmlElement& e, const char* key,
                   const std::string& text) {
    const char* begin = text.c_str();
    char* end = nullptr;
    errno = 0;
    double x = std::strtod(begin, &end);
    while (end && *end == ' ') ++end;
    if (end == begin || *end != '\0' || errno == ERANGE)
        fail(file, e, key, "\"" + text + "\"", "a number");
    return x;
}

double number(const std::string& file, const TiXmlElement& e, const char* key, bool positive,
              bool nonNegative) {
    double x = parseNumber(file, e, key, required(file, e, key));
    if (positive && !(x > 0)) fail(file, e, key, formatValue(x), "a positive number");
    if (nonNegative && !(x >= 0)) fail(file, e, key, formatValue(x), "a number >= 0");
    return x;
}

std::array<double, 3> triple(const std::string& file, const TiXmlElement& e, const char* key) {
    std::istringstream in(required(file, e, key));
    std::array<double, 3> v{};
    std::string word;
    for (int i = 0; i < 3; ++i) {
        if (!(in >> word)) fail(file, e, key, "\"" + std::string(e.Attribute(key)) + "\"", "three numbers \"x y z\"");
        v[i] = parseNumber(file, e, key, word);
    }
    if (in >> word) fail(file, e, key, "\"" + std::string(e.Attribute(key)) + "\"", "three numbers \"x y z\"");
    return v;
}

} // namespace

RailTags readRailTags(const std::string& urdfText, const std::string& file) {
    TiXmlDocument doc;
    doc.Parse(urdfText.c_str());
    if (doc.Error()) {
        throw InputError(InputLocation{file, doc.ErrorRow(), "XML"}, doc.ErrorDesc(),
                         "well-formed XML");
    }
    const TiXmlElement* robot = doc.RootElement();
    if (!robot || std::string(robot->Value()) != "robot")
        throw InputError(InputLocation{file, robot ? robot->Row() : 0, "root element"},
                         robot ? robot->Value() : "(none)", "<robot>");
    checkElement(file, *robot);

    RailTags tags;
    bool haveVehicle = false;
    for (const TiXmlElement* e = robot->FirstChildElement(); e; e = e->NextSiblingElement()) {
        const std::string tag = e->Value();
        if (tag == "link") {
            tags.linkLine[required(file, *e, "name")] = e->Row();
        } else if (tag == "joint") {
            tags.jointLine[required(file, *e, "name")] = e->Row();
            // Every body is mobilized from the car frame with six DOF (the wheelsets' spin is
            // removed by their rail:wheelset tag), so "floating" is the one meaningful type.
            std::string type = required(file, *e, "type");
            if (type != "floating")
                fail(file, *e, "type", type,
                     "floating (bodies move freely relative to the car frame; suspension "
                     "elements connect them)");
        } else if (tag == "rail:vehicle") {
            if (haveVehicle) fail(file, *e, "", "a second <rail:vehicle>", "exactly one");
            haveVehicle = true;
            auto& v = tags.vehicle;
            v.type = required(file, *e, "type");
            if (v.type != "trailer" && v.type != "motor")
                fail(file, *e, "type", v.type, "trailer or motor");
            v.axleLoadTonnes = number(file, *e, "axle_load_t", true, false);
            v.length = number(file, *e, "length", true, false);
            v.fixedAxleSpacing = number(file, *e, "fixed_axle_spacing", true, false);
            v.bogieCentreDistance = number(file, *e, "bogie_centre_distance", true, false);
            v.line = e->Row();
        } else if (tag == "rail:wheelset") {
            WheelsetTag w;
            w.link = required(file, *e, "link");
            w.radius = number(file, *e, "radius", true, false);
            w.profile = required(file, *e, "profile");
            if (w.profile.empty()) fail(file, *e, "profile", "\"\"", "a profile name");
            w.contactHalfSpacing = number(file, *e, "contact_half_spacing", true, false);
            w.line = e->Row();
            tags.wheelsets.push_back(w);
        } else if (tag == "rail:suspension") {
            SuspensionTag s;
            s.stage = required(file, *e, "stage");
            if (s.stage != "primary" && s.stage != "secondary")
                fail(file, *e, "stage", s.stage, "primary or secondary");
            s.parent = required(file, *e, "parent");
            s.child = required(file, *e, "child");
            s.at = triple(file, *e, "at");
            const char* k[] = {"kx", "ky", "kz"};
            const char* c[] = {"cx", "cy", "cz"};
            for (int i = 0; i < 3; ++i) {
                s.stiffness[i] = number(file, *e, k[i], false, true);
                s.damping[i] = number(file, *e, c[i], false, true);
            }
            if (!(s.stiffness[2] > 0))
                fail(file, *e, "kz", formatValue(s.stiffness[2]),
                     "a positive vertical stiffness (the element carries static load)");
            s.line = e->Row();
            tags.suspensions.push_back(s);
        }
    }
    if (!haveVehicle)
        throw InputError(InputLocation{file, robot->Row(), "<robot>"}, "no <rail:vehicle> element",
                         "one <rail:vehicle type=\"trailer|motor\" axle_load_t length "
                         "fixed_axle_spacing bogie_centre_distance/>");
    return tags;
}

} // namespace trackbed::vehicles::detail
