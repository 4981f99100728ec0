// libFuzzer target: a vehicle URDF with rail tags (parseVehicle) from arbitrary text. Either a
// checked description or an InputError; anything else is a bug.
#include "common/input_error.h"
#include "vehicles/vehicle_description.h"

#include <console_bridge/console.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    // urdfdom logs every rejected document; the log is not what is under test.
    console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_NONE);
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        const auto d = trackbed::vehicles::parseVehicle(text, "fuzz.urdf");
        // What buildTrain relies on (vehicle_description.h): 7 bodies, 4 wheelsets.
        if (d.bodies.size() != 7) std::abort();
        for (const auto& w : d.wheelsets)
            if (w.body < 3 || w.body > 6 || !(w.radius > 0)) std::abort();
        for (const auto& s : d.suspensions)
            if (s.parent < 0 || s.parent > 6 || s.child < 0 || s.child > 6) std::abort();
    } catch (const trackbed::InputError&) {
    }
    return 0;
}
