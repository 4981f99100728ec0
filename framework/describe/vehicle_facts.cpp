#include "framework/describe/vehicle_facts.h"

#include "common/input_error.h"
#include "framework/plugin/search_paths.h"
#include "vehicles/consist.h"
#include "vehicles/static_loads.h"

#include <Simbody.h>

#include <filesystem>

namespace trackbed {

namespace {

std::string resolveVehicleFile(const std::string& given) {
    if (std::filesystem::exists(given)) return given;
    std::string name = std::filesystem::path(given).filename().string();
    if (name.size() > 5 && name.substr(name.size() - 5) == ".urdf") name.resize(name.size() - 5);
    for (const FoundFile& f : findFiles(vehicleSearchPath(), ".urdf"))
        if (f.name == name && !f.shadowed) return f.path;
    throw InputError(InputLocation{"command line", 0, "FILE"}, given,
                     "a vehicle URDF file or the name of one on the vehicle search path (see `trackbed list`)");
}

nlohmann::json modesJson(const vehicles::CarBodyModes& m) {
    nlohmann::json modes = nlohmann::json::array();
    for (const auto& mode : m.modes)
        modes.push_back({{"name", mode.name},
                         {"frequency_Hz", mode.found ? nlohmann::json(mode.frequencyHz) : nlohmann::json(nullptr)},
                         {"damping_ratio", mode.found ? nlohmann::json(mode.dampingRatio) : nlohmann::json(nullptr)},
                         {"energy_share", mode.found ? nlohmann::json(mode.energyShare) : nlohmann::json(nullptr)}});
    return modes;
}

nlohmann::json frictionElementsJson(const vehicles::CarBodyModes& m) {
    nlohmann::json elements = nlohmann::json::array();
    for (const auto& f : m.frictionElements) {
        nlohmann::json byMode = nlohmann::json::object();
        for (size_t k = 0; k < m.modes.size(); ++k)
            byMode[m.modes[k].name] = {{"vertical", f.damping[k][0]}, {"lateral", f.damping[k][1]}};
        elements.push_back({{"index", f.index},
                            {"bogie", f.bogie},
                            {"side", f.side},
                            {"at_m", f.at},
                            {"spring_force_N", f.springForce},
                            {"mean_friction_N", f.meanFriction},
                            {"equivalent_damping_Ns_per_m", byMode}});
    }
    return elements;
}

} // namespace

VehicleFacts calcVehicleFacts(const std::string& fileOrName, int cars, double amplitude,
                              vehicles::FrictionLinearisation law) {
    using namespace trackbed::vehicles;
    VehicleFacts v;
    v.path = resolveVehicleFile(fileOrName);
    v.vehicle = loadVehicle(v.path);
    v.cars = cars;
    const Consist consist = uniformConsist(v.vehicle, cars);

    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter(system);
    SimTK::GeneralForceSubsystem forces(system);
    const TrainModel train = buildTrain(system, matter, forces, consist, v.options);
    const SimTK::State& state = system.realizeTopology();
    v.dof = train.countFreeDof(state);
    v.bodies = 7 * cars; // massive bodies: car body, 2 bogies, 4 wheelsets per car
    v.simbodyBodies = matter.getNumBodies();
    v.staticWheelLoads = calcStaticWheelLoads(consist, v.options.gravity);
    v.frequencies = calcNaturalFrequencies(v.vehicle, v.options);
    v.modes = calcCarBodyModes(v.vehicle, amplitude, law, v.options);
    return v;
}

nlohmann::json vehicleFactsJson(const VehicleFacts& v) {
    const auto& vehicle = v.vehicle;
    const auto& f = v.frequencies;
    const double totalMass = vehicle.totalMass() * v.cars;
    nlohmann::json j;
    j["file"] = v.path;
    j["vehicle"] = vehicle.name;
    j["type"] = toString(vehicle.type);
    j["axle_load_t"] = vehicle.axleLoadTonnes;
    j["cars"] = v.cars;
    j["bodies"] = v.bodies;
    j["simbody_bodies"] = v.simbodyBodies;
    j["dof"] = v.dof;
    j["masses_kg"] = {{"car_body", vehicle.bodies[0].mass},
                      {"bogie", vehicle.bodies[1].mass},
                      {"wheelset", vehicle.bodies[3].mass},
                      {"car", vehicle.totalMass()}};
    j["total_mass_kg"] = totalMass;
    j["total_weight_kN"] = totalMass * v.options.gravity / 1000.0;
    nlohmann::json w = nlohmann::json::array();
    for (double p : v.staticWheelLoads) w.push_back(p / 1000.0);
    j["static_wheel_loads_kN"] = w;
    j["natural_frequencies_Hz"] = {{"car_body_bounce", f.carBodyBounce},
                                   {"car_body_pitch", f.carBodyPitch},
                                   {"bogie_bounce", f.bogieBounce},
                                   {"bogie_pitch", f.bogiePitch}};
    j["natural_frequencies_method"] =
        "linearisation of the Simbody model of one car on the wheel stand-in (k = " +
        formatValue(v.options.standInStiffness) + " N/m per wheel), undamped";
    j["modes"] = modesJson(v.modes);
    j["modes_method"] =
        "linearisation of the Simbody model of one car on the wheel stand-in with its damping; "
        "wheelsets held across the track and in yaw; frequency |lambda|/2pi, damping ratio "
        "-Re(lambda)/|lambda|; named by the car-body coordinate with the largest kinetic-energy share";
    j["equivalent_amplitude_m"] = v.modes.amplitude;
    j["friction_linearisation"] = toString(v.modes.law);
    j["friction_elements"] = frictionElementsJson(v.modes);
    return j;
}

} // namespace trackbed
