// EN 12299's continuous comfort Cc of a car-body floor acceleration record: the rms over the
// last 5 s of the acceleration weighted with Wb (vertical) or Wd (lateral), the weightings of
// ISO 2631-4 / ISO 2631-1 that EN 12299 uses (docs/safety-and-ride.md, "Ride"; sources and
// what was not checked: docs/reference/running-safety.md §6). The standard's mean comfort
// N_MV needs 5 min of record, more than a case holds, and is not computed.
// Units: m/s², s, Hz.
#pragma once

#include "framework/run/sperling_index.h"

#include <complex>
#include <vector>

namespace trackbed {

/// The upper band-limiting frequency (Hz) of both weightings (ISO 2631-1:1997 Annex A): the
/// band Cc holds content of.
constexpr double kComfortBandHighHz = 100.0;

/// The weighting's transfer function at `frequencyHz`: Wb for Vertical, Wd for Lateral.
std::complex<double> comfortWeighting(RideDirection direction, double frequencyHz);

/// The record passed through the weighting as a causal filter starting at rest (the record
/// zero-padded to twice its length and weighted in the frequency domain).
std::vector<double> comfortWeighted(const std::vector<double>& acceleration, double timeStep,
                                    RideDirection direction);

/// The rms of `weighted` over the `window` s ending at each sample from the first whole
/// window on (empty when the record is shorter than one window).
std::vector<double> runningRms(const std::vector<double>& weighted, double timeStep, double window = 5.0);

/// The largest Cc of a record: max of runningRms(comfortWeighted(·)); NaN when the record is
/// shorter than 5 s.
double maxContinuousComfort(const std::vector<double>& acceleration, double timeStep, RideDirection direction);

} // namespace trackbed
