// read_table: a case folder's histories or wheel_loads, from results.h5 or the CSV files
// (framework/api/result_tables.h), as the column names and a NumPy array (rows × columns).
#include "bindings.h"

#include "common/input_error.h"
#include "framework/api/output_format.h"
#include "framework/api/result_tables.h"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

namespace py = pybind11;

namespace trackbed::python {

void bindResults(py::module_& m) {
    m.def(
        "read_table",
        [](const std::string& caseDir, const std::string& name) {
            if (name != "histories" && name != "wheel_loads")
                throw InputError(InputLocation{"read_table", 0, "name"}, "\"" + name + "\"",
                                 "histories or wheel_loads");
            ResultTable t;
            {
                py::gil_scoped_release release;
                t = readResultTable(caseDir, name);
            }
            py::array_t<double> values({t.rows(), t.names.size()});
            auto v = values.mutable_unchecked<2>();
            for (size_t c = 0; c < t.names.size(); ++c)
                for (size_t r = 0; r < t.rows(); ++r) v(static_cast<py::ssize_t>(r), static_cast<py::ssize_t>(c)) = t.columns[c][r];
            return py::make_tuple(t.names, values, t.source);
        },
        py::arg("case_dir"), py::arg("name"),
        "(column names, values rows x columns, the file read) of a case's table, from results.h5 "
        "when the folder has it, else NAME.csv.");
    m.def("output_formats", &availableOutputFormats, "The output_format values this build writes.");
}

} // namespace trackbed::python
