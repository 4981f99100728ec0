// The report's ride section (engineering_sections.h): per dynamic case the largest of its
// car-body points' peak accelerations, Sperling's Wz and EN 12299's Cc (summary.json `ride`,
// docs/safety-and-ride.md "Ride"), each marked where the band it sums over reaches beyond the
// resolved band of the track under the wheels.
#include "framework/run/continuous_comfort.h"
#include "framework/run/engineering_sections.h"
#include "framework/run/report_markdown.h"

#include <cmath>
#include <sstream>

namespace trackbed {

namespace {

using namespace report_markdown;

/// The largest finite value of a ride point's field over the points; NaN when none has one.
double largest(const RideSummary& ride, double RidePoint::*field) {
    double m = NAN;
    for (const RidePoint& p : ride.points)
        if (std::isfinite(p.*field) && !(p.*field <= m)) m = p.*field;
    return m;
}

std::string marked(double v, bool beyond) { return number(v) + (beyond && std::isfinite(v) ? kBeyondMark : ""); }

} // namespace

std::string rideSection(const std::vector<CaseResult>& results) {
    std::ostringstream md;
    md << "## Ride\n\n";
    Table t;
    t.header = {"case",        "axle load (t)", "speed (km/h)", "longest record (s)", "peak vertical (m/s²)",
                "peak lateral (m/s²)", "Wz vertical", "Wz lateral", "Cc_z (m/s²)", "Cc_y (m/s²)",
                "resolved band (Hz)"};
    bool anyBeyond = false, anyMissing = false;
    double sperlingLow = 0.0, sperlingHigh = 0.0;
    for (const CaseResult& r : results) {
        if (!r.ok || !r.summary.ride) continue;
        const RideSummary& ride = *r.summary.ride;
        sperlingLow = ride.sperlingLowHz;
        sperlingHigh = ride.sperlingHighHz;
        const double band = bandNearRailHz(r.summary);
        // Peaks are unfiltered; Wz sums up to the top of its band; Cc's weightings pass up to
        // their band limit.
        const bool peakBeyond = beyondBand(INFINITY, band);
        const bool wzBeyond = beyondBand(ride.sperlingHighHz, band);
        const bool ccBeyond = beyondBand(kComfortBandHighHz, band);
        anyBeyond = anyBeyond || peakBeyond || wzBeyond || ccBeyond;
        const double wzV = largest(ride, &RidePoint::sperlingVertical), wzY = largest(ride, &RidePoint::sperlingLateral);
        const double ccZ = largest(ride, &RidePoint::comfortVertical), ccY = largest(ride, &RidePoint::comfortLateral);
        anyMissing = anyMissing || !std::isfinite(wzV) || !std::isfinite(wzY) || !std::isfinite(ccZ) ||
                     !std::isfinite(ccY);
        t.rows.push_back({r.summary.id, number(r.summary.axleLoadT), number(r.summary.speedKmh),
                          number(largest(ride, &RidePoint::recordLength)),
                          marked(largest(ride, &RidePoint::maxAbsVertical), peakBeyond),
                          marked(largest(ride, &RidePoint::maxAbsLateral), peakBeyond), marked(wzV, wzBeyond),
                          marked(wzY, wzBeyond), marked(ccZ, ccBeyond), marked(ccY, ccBeyond),
                          band > 0.0 ? number(band) : ""});
    }
    if (t.rows.empty()) {
        md << "No finished case carries ride results (quasi-static cases have none; docs/safety-and-ride.md).\n\n";
        return md.str();
    }
    md << "Per dynamic case, the largest over its car-body floor points (over each bogie centre of "
          "every car; each point's values: summary.json `ride.points`): the peak vertical and lateral "
          "accelerations an accelerometer on the floor reads (unfiltered), Sperling's ride index Wz "
          "(its harmonics in "
       << number(sperlingLow) << "–" << number(sperlingHigh)
       << " Hz) and EN 12299's continuous comfort Cc (the largest 5 s rms after the Wb and Wd "
          "weightings, band-limited at 0.4–"
       << number(kComfortBandHighHz)
       << " Hz). Each car's record starts when its last wheelset enters the evaluated zone. The "
          "resolved band is that of the case's shallowest centreline probe, the verified track "
          "response nearest the wheels.\n\n"
       << t.text() << '\n';
    if (anyMissing)
        md << "n/a: every record is shorter than the index needs (Wz " << number(1.0 / sperlingLow)
           << " s, Cc 5 s); running the train further past the probes lengthens the records.\n\n";
    if (anyBeyond) md << kBeyondNote << "\n\n";
    return md.str();
}

} // namespace trackbed
