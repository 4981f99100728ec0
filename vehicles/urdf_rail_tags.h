// The XML pass over a vehicle URDF (TinyXML 1): every element and attribute is checked
// against the set this project understands, joint types are checked, and the rail tags
// (rail:vehicle, rail:wheelset, rail:suspension; docs/vehicles.md) are read. urdfdom, which
// reads the standard part afterwards, ignores unknown tags silently; this pass is what makes
// a misspelt tag an error. Positions are in the car frame (see vehicle_description.h).
#pragma once

#include <array>
#include <map>
#include <string>
#include <vector>

namespace trackbed::vehicles::detail {

struct VehicleTag {
    std::string type;
    double axleLoadTonnes = 0, length = 0, fixedAxleSpacing = 0, bogieCentreDistance = 0;
    int line = 0;
};
struct WheelsetTag {
    std::string link, profile;
    double radius = 0, contactHalfSpacing = 0;
    int line = 0;
};
struct SuspensionTag {
    std::string stage, parent, child;
    std::array<double, 3> at{}, stiffness{}, damping{};
    int line = 0;
};
struct RailTags {
    VehicleTag vehicle;
    std::vector<WheelsetTag> wheelsets;
    std::vector<SuspensionTag> suspensions;
    std::map<std::string, int> linkLine;   ///< line of each <link name=…>
    std::map<std::string, int> jointLine;  ///< line of each <joint name=…>
};

/// Checks the document's elements and attributes and reads the rail tags.
/// Throws InputError("FILE:LINE: <element> attribute = value: expected …").
RailTags readRailTags(const std::string& urdfText, const std::string& file);

} // namespace trackbed::vehicles::detail
