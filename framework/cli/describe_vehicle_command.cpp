// `trackbed describe vehicle FILE [--cars N] [--json]`: what a vehicle description builds in
// Simbody — bodies and DOF of an N-car train of it, masses, total weight, static wheel loads,
// and the bounce and pitch natural frequencies of car body and bogies. FILE is a path or the
// name of a description on the vehicle search path ("wagon-30t").
//
// Frequencies come from the built Simbody model of one car on the wheel stand-in, linearised
// about its static equilibrium (vehicles/natural_frequencies.h); they are per car (the model
// has no coupler forces, so the cars of a train do not interact). `modes` adds the car body's
// bounce, pitch, roll, sway and yaw with damping ratios, the friction wedges as their
// equivalent viscous damping at the sliding amplitude --amplitude (vehicles/car_body_modes.h).
#include "framework/cli/commands.h"

#include "framework/describe/vehicle_facts.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <memory>
#include <string>

namespace trackbed::cli {

namespace {

struct Options {
    std::string file;
    int cars = 1;
    bool json = false;
    double amplitude = trackbed::vehicles::kDefaultEquivalentAmplitude; ///< m
    std::string frictionLaw = "coulomb";
};

void printModes(const trackbed::vehicles::CarBodyModes& m) {
    std::printf("  car-body modes (linearised on the stand-in, wheelsets held across the track and in yaw;\n"
                "  friction wedges as %s equivalent damping at %g mm sliding amplitude):\n",
                toString(m.law), m.amplitude * 1e3);
    for (const auto& mode : m.modes) {
        if (mode.found)
            std::printf("    %-7s %7.3f Hz  damping ratio %7.3f %%\n", mode.name.c_str(), mode.frequencyHz,
                        100 * mode.dampingRatio);
        else
            std::printf("    %-7s (no oscillatory mode led by this coordinate)\n", mode.name.c_str());
    }
    if (m.frictionElements.empty()) return;
    std::printf("  friction elements (equivalent damping, kN·s/m, vertical / lateral, at each mode's frequency):\n");
    for (const auto& f : m.frictionElements) {
        std::printf("    %d %s bogie, %s, at (%g, %g, %g) m: spring force %.1f N, mean friction %.1f N\n      ", f.index,
                    f.bogie.c_str(), f.side.c_str(), f.at[0], f.at[1], f.at[2], f.springForce, f.meanFriction);
        for (size_t k = 0; k < m.modes.size(); ++k)
            std::printf("%s %.1f / %.1f%s", m.modes[k].name.c_str(), f.damping[k][0] / 1e3, f.damping[k][1] / 1e3,
                        k + 1 < m.modes.size() ? "; " : "\n");
    }
}

void describe(const Options& o) {
    using namespace trackbed::vehicles;
    const FrictionLinearisation law =
        o.frictionLaw == "element" ? FrictionLinearisation::Element : FrictionLinearisation::Coulomb;
    const VehicleFacts v = calcVehicleFacts(o.file, o.cars, o.amplitude, law);
    if (o.json) {
        std::printf("%s\n", vehicleFactsJson(v).dump(2).c_str());
        return;
    }
    const VehicleDescription& vehicle = v.vehicle;
    const CarNaturalFrequencies& f = v.frequencies;
    const std::vector<double>& loads = v.staticWheelLoads;
    const double totalMass = vehicle.totalMass() * o.cars;
    const double gravity = v.options.gravity;
    std::printf("%s (%s, %s car, axle load %g t) — %s\n", vehicle.name.c_str(), v.path.c_str(),
                toString(vehicle.type), vehicle.axleLoadTonnes, o.cars == 1 ? "1 car" : (std::to_string(o.cars) + " cars").c_str());
    std::printf("  bodies            %d (%d per car: car body, 2 bogies, 4 wheelsets; %d Simbody bodies)\n", v.bodies, 7,
                v.simbodyBodies);
    std::printf("  degrees of freedom %d (38 per car; the prescribed reference slider excluded)\n", v.dof);
    std::printf("  masses            car body %.1f kg, bogie %.1f kg, wheelset %.1f kg; car %.1f kg\n",
                vehicle.bodies[0].mass, vehicle.bodies[1].mass, vehicle.bodies[3].mass, vehicle.totalMass());
    std::printf("  total             %.1f kg, weight %.2f kN (g = %.2f m/s²)\n", totalMass,
                totalMass * gravity / 1000.0, gravity);
    std::printf("  static wheel loads (kN, front to back, left / right):\n");
    for (size_t i = 0; i + 1 < loads.size(); i += 2)
        std::printf("    car %zu wheelset %zu   %.3f / %.3f\n", i / 8 + 1, (i / 2) % 4 + 1, loads[i] / 1000.0,
                    loads[i + 1] / 1000.0);
    std::printf("  natural frequencies (Hz, linearised Simbody model of one car on the stand-in):\n");
    std::printf("    car body bounce %.3f, pitch %.3f; bogie bounce %.3f, pitch %.3f\n", f.carBodyBounce,
                f.carBodyPitch, f.bogieBounce, f.bogiePitch);
    printModes(v.modes);
}

} // namespace

void addDescribeVehicleCommand(CLI::App& describeApp) {
    auto options = std::make_shared<Options>();
    CLI::App* cmd = describeApp.add_subcommand(
        "vehicle", "Bodies, DOF, masses, static wheel loads and natural frequencies of a vehicle description");
    cmd->add_option("FILE", options->file, "vehicle URDF file, or a name on the vehicle search path")->required();
    cmd->add_option("--cars", options->cars, "number of identical cars in the train")
        ->check(CLI::Range(1, 1000))
        ->capture_default_str();
    cmd->add_flag("--json", options->json, "print one JSON object");
    // Bounds: below 1e-5 m the Coulomb equivalent exceeds any stick-band slope by far; above
    // 0.1 m the sliding leaves the springs' travel.
    cmd->add_option("--amplitude", options->amplitude,
                    "sliding amplitude (m) at which friction wedges enter the modes as equivalent viscous damping")
        ->check(CLI::Range(1e-5, 0.1))
        ->capture_default_str();
    cmd->add_option("--friction-law", options->frictionLaw,
                    "coulomb: ideal Coulomb friction's equivalent damping 4F/(pi omega X); element: the "
                    "regularised element's, as the runs integrate it")
        ->check(CLI::IsMember({"coulomb", "element"}))
        ->capture_default_str();
    cmd->callback([options] { describe(*options); });
}

} // namespace trackbed::cli
