// The parts of the extension _trackbed, one file each (python/CMakeLists.txt).
#pragma once

#include <nlohmann/json.hpp>
#include <pybind11/pybind11.h>

namespace trackbed::python {

/// A JSON value as the Python objects json.loads makes of it (dict, list, str, float, …).
pybind11::object toPython(const nlohmann::json& value);

void bindDescribe(pybind11::module_& m); ///< describe_vehicle, describe_track
void bindRun(pybind11::module_& m);      ///< run_scenario, run_case
void bindResults(pybind11::module_& m);  ///< read_table, output_formats

} // namespace trackbed::python
