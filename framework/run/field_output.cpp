#include "framework/api/field_output.h"

#include "common/input_error.h"

#include <cmath>

namespace trackbed {

namespace {
// outputRate / rate within this of a whole number counts as whole: it absorbs the rounding of
// rates written in decimal (1000 / 3 Hz), and no intended ratio is that close to another.
constexpr double kWholeTolerance = 1e-9;
} // namespace

ParameterSpec fieldOutputParameter() {
    return {kFieldOutputKey, ParameterSpec::Type::Number, "0", 0, 1e5, {},
            "rate (Hz) of the VTK field snapshots of a dynamic case (fields.pvd, fields/*.vtu: "
            "displacement, velocity, acceleration and stress on the track model's field planes); "
            "0: none. At most output_rate_hz and a whole fraction of it",
            "Hz"};
}

void checkFieldOutput(double rateHz, double outputRateHz, const std::string& caseId) {
    if (rateHz == 0.0) return;
    const InputLocation where{"case " + caseId, 0, kFieldOutputKey};
    const std::string output = "output_rate_hz = " + formatValue(outputRateHz) + " Hz";
    if (!(rateHz > 0.0) || !std::isfinite(rateHz))
        throw InputError(where, formatValue(rateHz), "0 (no fields) or a positive rate in Hz");
    if (rateHz > outputRateHz * (1 + kWholeTolerance))
        throw InputError(where, formatValue(rateHz),
                         "a rate at most " + output + " (a snapshot at most every output sample)");
    const double k = outputRateHz / rateHz;
    if (std::abs(k - std::round(k)) > kWholeTolerance * k)
        throw InputError(where, formatValue(rateHz),
                         "a rate that divides " + output + " into whole output intervals: " +
                             formatValue(outputRateHz) + " / k Hz for a whole k (" +
                             formatValue(outputRateHz / 2) + ", " + formatValue(outputRateHz / 4) +
                             ", " + formatValue(outputRateHz / 10) + " Hz …)");
}

long fieldOutputStride(double rateHz, double outputRateHz) {
    return rateHz > 0.0 ? std::lround(outputRateHz / rateHz) : 0;
}

} // namespace trackbed
