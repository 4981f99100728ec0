// The extension module _trackbed, wrapped by the package trackbed (python/trackbed/__init__.py).
// Bad input raises trackbed.InputError (a ValueError) with the command line's message.
#include "bindings.h"

#include "common/input_error.h"

namespace py = pybind11;

namespace trackbed::python {

py::object toPython(const nlohmann::json& value) {
    return py::module_::import("json").attr("loads")(value.dump());
}

} // namespace trackbed::python

PYBIND11_MODULE(_trackbed, m) {
    m.doc() = "trackbed's C++ entry points; use the package trackbed (docs/python.md)";
    m.attr("version") = TRACKBED_VERSION;
    py::register_exception<trackbed::InputError>(m, "InputError", PyExc_ValueError);
    trackbed::python::bindDescribe(m);
    trackbed::python::bindRun(m);
    trackbed::python::bindResults(m);
}
