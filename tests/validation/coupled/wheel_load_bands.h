// Wheel loads of a coupled run, selected by where each wheel is along the track, and their
// standard deviation in frequency bands: for comparing the track off the FE section with the
// section itself.
//
// Inputs are a case's wheel_loads.csv (time_s, ws<i>_left_kN, ws<i>_right_kN, …) and its
// summary.json; wheel positions are x = front_axle_x0 + v t + (the wheelset's offset behind the
// front wheelset), offsets from the vehicle description the case ran (vehicles/consist.h).
// Frame: track x (m); loads in kN; frequencies in Hz.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace trackbed::testing {

struct WheelLoadBand {
    double lowHz = 0.0, highHz = 0.0;
};

struct WheelLoadBandStatistics {
    std::vector<double> std;      ///< kN, per band: RMS of the band-passed load
    double maxLoad = 0.0;         ///< kN
    long samples = 0;             ///< (wheel, time) samples selected
    long lost = 0;                ///< of which with zero load (contact lost)
    double firstLossX = 0.0;      ///< x (m) of the first lost sample (NaN if none)
};

/// The FE section of a finished case (from its summary.json): start, end, blend length (m).
struct SectionRange {
    double start = 0.0, end = 0.0, blend = 0.0;
    /// Blend weight 1: every wheel load on the section alone.
    bool on(double x) const { return x >= start + blend && x <= end - blend; }
    /// Blend weight 0 with the full irregularity: past the section, or in the last metre
    /// before it (the irregularity fades in until 1 m before the section, docs/coupling.md).
    bool off(double x) const { return x >= end || (x >= start - 1.0 && x <= start); }
};
SectionRange sectionRange(const std::string& caseDir);

/// Offsets (m, ≤ 0) of every wheelset behind the front one, front to back, for `cars` cars of
/// the vehicle file.
std::vector<double> wheelsetOffsets(const std::string& vehicleFile, int cars);

/// Statistics of the samples whose wheel position x satisfies `select`; the whole record of
/// every wheel is band-passed first.
WheelLoadBandStatistics wheelLoadBandStatistics(const std::string& caseDir,
                                                const std::vector<WheelLoadBand>& bands,
                                                const std::function<bool(double x)>& select);

} // namespace trackbed::testing
