// describe_vehicle, describe_track and describe_scenario: the objects `trackbed describe
// vehicle|track|scenario --json` prints, computed by the same functions (framework/describe/).
#include "bindings.h"

#include "common/input_error.h"
#include "framework/describe/scenario_facts.h"
#include "framework/describe/track_facts.h"
#include "framework/describe/vehicle_facts.h"

#include <pybind11/stl.h>

namespace py = pybind11;

namespace trackbed::python {

void bindDescribe(py::module_& m) {
    m.def(
        "describe_vehicle",
        [](const std::string& file, int cars, double amplitude, const std::string& frictionLaw) {
            if (cars < 1 || cars > 1000)
                throw InputError(InputLocation{"describe_vehicle", 0, "cars"}, std::to_string(cars),
                                 "a count in [1, 1000]");
            if (frictionLaw != "coulomb" && frictionLaw != "element")
                throw InputError(InputLocation{"describe_vehicle", 0, "friction_law"}, "\"" + frictionLaw + "\"",
                                 "coulomb or element");
            const auto law = frictionLaw == "element" ? vehicles::FrictionLinearisation::Element
                                                      : vehicles::FrictionLinearisation::Coulomb;
            nlohmann::json j;
            {
                py::gil_scoped_release release;
                j = vehicleFactsJson(calcVehicleFacts(file, cars, amplitude, law));
            }
            return toPython(j);
        },
        py::arg("file"), py::arg("cars") = 1, py::arg("amplitude") = vehicles::kDefaultEquivalentAmplitude,
        py::arg("friction_law") = "coulomb",
        "The vehicle description FILE (path or name) as `trackbed describe vehicle FILE --json`.");
    m.def(
        "describe_track",
        [](const std::string& file, bool reduce, const std::string& coupling, const std::string& cache,
           const std::vector<double>& probes) {
            TrackDescribeRequest request;
            request.file = file;
            request.reduce = reduce;
            request.coupling = coupling;
            request.cache = cache;
            request.probeDepths = probes;
            nlohmann::json j;
            {
                py::gil_scoped_release release;
                j = calcTrackFacts(request).json;
            }
            return toPython(j);
        },
        py::arg("file"), py::arg("reduce") = false, py::arg("coupling") = "", py::arg("cache") = "trackbed-out/cache",
        py::arg("probes") = std::vector<double>{},
        "The track description FILE as `trackbed describe track FILE --json` (reduce=True loads or "
        "builds the reduced model through `coupling`, as --reduce).");
    m.def(
        "describe_scenario", [](const std::string& name) { return toPython(scenarioFactsJson(name)); },
        py::arg("name"),
        "The parameters scenario NAME takes (type, default, unit, range or choices, meaning), as "
        "`trackbed describe scenario NAME --json`.");
}

} // namespace trackbed::python
