#include "wheel_load_bands.h"

#include "run_helpers.h"

#include "contact/band_pass.h"
#include "vehicles/consist.h"
#include "vehicles/vehicle_description.h"

#include <cmath>
#include <complex>
#include <limits>

namespace trackbed::testing {

SectionRange sectionRange(const std::string& caseDir) {
    const nlohmann::json tm = readJson(caseDir + "/summary.json").at("track_model");
    return {tm.at("section_start_m").get<double>(), tm.at("section_end_m").get<double>(),
            tm.at("blend_length_m").get<double>()};
}

std::vector<double> wheelsetOffsets(const std::string& vehicleFile, int cars) {
    const vehicles::VehicleDescription v = vehicles::loadVehicle(vehicleFile);
    const std::vector<double> centres = vehicles::uniformConsist(v, cars).carCentreOffsets();
    std::vector<double> wheelsetX;
    for (const auto& body : v.bodies)
        if (body.role == vehicles::BodyRole::Wheelset) wheelsetX.push_back(body.designPosition[0]);
    std::vector<double> out;
    for (double c : centres)
        for (double w : wheelsetX) out.push_back(c + w - (centres.front() + wheelsetX.front()));
    return out;
}

WheelLoadBandStatistics wheelLoadBandStatistics(const std::string& caseDir,
                                                const std::vector<WheelLoadBand>& bands,
                                                const std::function<bool(double x)>& select) {
    const nlohmann::json summary = readJson(caseDir + "/summary.json");
    const auto loads = readCsvColumns(caseDir + "/wheel_loads.csv");
    const std::vector<double>& t = loads.at("time_s");
    const double x0 = summary.at("front_axle_x0_m").get<double>();
    const double v = summary.at("speed_kmh").get<double>() / 3.6;
    const std::vector<double> offsets =
        wheelsetOffsets(summary.at("vehicle").get<std::string>(), summary.at("cars").get<int>());
    const double rate = static_cast<double>(t.size() - 1) / (t.back() - t.front());

    WheelLoadBandStatistics s;
    s.firstLossX = std::numeric_limits<double>::quiet_NaN();
    std::vector<double> sum(bands.size(), 0.0);
    for (size_t w = 0; w < offsets.size(); ++w) {
        for (const char* side : {"_left_kN", "_right_kN"}) {
            const std::vector<double>& p = loads.at("ws" + std::to_string(w + 1) + side);
            std::vector<std::vector<double>> filtered;
            for (const auto& b : bands) filtered.push_back(contact::bandPass(p, rate, b.lowHz, b.highHz));
            for (size_t i = 0; i < t.size(); ++i) {
                const double x = x0 + v * t[i] + offsets[w];
                if (!select(x)) continue;
                ++s.samples;
                for (size_t b = 0; b < bands.size(); ++b) sum[b] += filtered[b][i] * filtered[b][i];
                s.maxLoad = std::max(s.maxLoad, p[i]);
                if (p[i] <= 0.0) {
                    if (s.lost == 0) s.firstLossX = x;
                    ++s.lost;
                }
            }
        }
    }
    for (double v2 : sum) s.std.push_back(s.samples > 0 ? std::sqrt(v2 / s.samples) : 0.0);
    return s;
}

} // namespace trackbed::testing
