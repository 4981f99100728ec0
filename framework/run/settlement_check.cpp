// The settlement over the design life (docs/settlement.md): the traffic of a settlement input
// (settlement_input.h) on the cases it names, the Li–Selig plastic strain of every counted
// soil layer (li_selig_settlement.h) from the computed maximum deviator stress σ1 − σ3 at each
// probe depth (σzz stands in where a case of the traffic has no stress tensor), integrated
// over depth line by line.
#include "framework/run/code_check_families.h"

#include "common/input_error.h"
#include "framework/run/li_selig_settlement.h"
#include "framework/run/settlement_input.h"
#include "track/track_description.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace trackbed {

namespace {

/// What σ_d is, said in every result: the computed deviator, or σzz standing in for it.
const char* const kTrueDeviatorNote =
    "sigma_d is the computed maximum deviator stress sigma_1 - sigma_3 of the train-induced "
    "stress tensor at each probe depth (stress_state.max_deviator_kPa; no self-weight)";
const char* const kDeviatorNote =
    "sigma_d is the computed maximum sigma_zz at each probe depth (a case of the traffic "
    "carries no stress tensor: a quasi-static case or another coupling): it stands in for the deviator stress sigma_1 - sigma_3, which it "
    "overestimates where the train's lateral stresses are compressive and underestimates "
    "where they are tensile (docs/settlement.md, \"sigma_zz for the deviator\")";

std::string loadSpeed(double t, double kmh) { return formatValue(t) + " t at " + formatValue(kmh) + " km/h"; }

/// The soil layers below the formation surface, top down, with their depths.
std::vector<SettlementLayer> soilLayers(const track::TrackDescription& track) {
    std::vector<SettlementLayer> out;
    double top = 0.0;
    for (size_t i = 1; i < track.layers.size(); ++i) { // layers[0], the ballast, is above
        out.push_back({track.layers[i].name, top, top + track.layers[i].thickness, nullptr, 0.0});
        top += track.layers[i].thickness;
    }
    out.push_back({"foundation", top, top + track.foundation.thickness, nullptr, 0.0});
    return out;
}

std::vector<std::string> layerNames(const track::TrackDescription& track) {
    std::vector<std::string> names;
    for (const SettlementLayer& l : soilLayers(track)) names.push_back(l.name);
    return names;
}

/// Per lateral offset: depth → the envelope (largest) σzz over the cases of one traffic share.
using Envelope = std::map<double, std::map<double, double>>;

/// The points of an envelope: per lateral offset, its depths.
std::vector<std::pair<double, std::vector<double>>> pointsOf(const Envelope& e) {
    std::vector<std::pair<double, std::vector<double>>> out;
    for (const auto& [y, byDepth] : e) {
        std::vector<double> depths;
        for (const auto& kv : byDepth) depths.push_back(kv.first);
        out.emplace_back(y, depths);
    }
    return out;
}

/// The points every case must share: those of the first case read.
struct SharedPoints {
    const ResultsCase* from = nullptr;
    std::vector<std::pair<double, std::vector<double>>> points;
};

Envelope envelopeOf(const std::vector<const ResultsCase*>& cases, SharedPoints& shared,
                    std::map<double, std::string>& labels, bool deviator) {
    Envelope env;
    for (const ResultsCase* c : cases) {
        Envelope one;
        for (const ProbeLine& line : probeLines(c->summary, c->summaryFile, deviator)) {
            labels[line.lateral] = line.label;
            for (const DepthStress& p : line.profile) one[line.lateral][p.depth] = p.stress;
        }
        if (!shared.from) shared = {c, pointsOf(one)};
        if (pointsOf(one) != shared.points)
            throw InputError(InputLocation{c->summaryFile, 0, "probes"}, "other probe depths or lateral offsets",
                             "the probes of " + shared.from->id +
                                 " (every case the traffic names is read at the same points)");
        for (const auto& [y, byDepth] : one)
            for (const auto& [z, s] : byDepth) env[y][z] = std::max(env[y][z], s);
    }
    return env;
}

nlohmann::json profileJson(const SettlementResult& r, const std::vector<SettlementLayer>& layers) {
    nlohmann::json out = nlohmann::json::array();
    for (const StrainPoint& p : r.profile) {
        nlohmann::json d = nlohmann::json::array();
        for (double s : p.deviator) d.push_back(s / 1e3);
        out.push_back({{"depth_m", p.depth}, {"layer", layers[p.layer].name}, {"sigma_d_kPa", d},
                       {"strain_percent", p.strain * 100.0}});
    }
    return out;
}

} // namespace

nlohmann::json calcSettlementCheck(const ResultsFolder& folder, const std::string& inputFile) {
    const ResultsCase* first = nullptr;
    for (const ResultsCase& c : folder.cases)
        if (c.ok()) {
            first = &c;
            break;
        }
    if (!first)
        throw InputError(InputLocation{folder.dir, 0, ""}, "(no finished case)",
                         "a results folder with finished cases for the settlement's traffic");
    // The soil layers' names are the same on every track description (track_description.h).
    const SettlementInput in = readSettlementInput(inputFile, layerNames(track::readTrackDescription(first->summary.track)));

    // The cases of each traffic share, all on the track of the first one.
    std::string available;
    for (const ResultsCase& c : folder.cases)
        if (c.ok()) available += (available.empty() ? "" : ", ") + loadSpeed(c.summary.axleLoadT, c.summary.speedKmh);
    std::vector<std::vector<const ResultsCase*>> casesOf;
    const ResultsCase* trackOf = nullptr;
    for (const TrafficShare& share : in.mix) {
        std::vector<const ResultsCase*> matched;
        for (const ResultsCase& c : folder.cases)
            if (c.ok() && c.summary.axleLoadT == share.axleLoadT && c.summary.speedKmh == share.speedKmh) {
                if (!trackOf) trackOf = &c;
                if (c.summary.track != trackOf->summary.track)
                    throw InputError(InputLocation{c.summaryFile, 0, "track"}, c.summary.track,
                                     "the track of " + trackOf->id + " (" + trackOf->summary.track +
                                         "): the traffic's cases are read on one track");
                matched.push_back(&c);
            }
        if (matched.empty())
            throw InputError(share.where, loadSpeed(share.axleLoadT, share.speedKmh),
                             "the axle load and speed of a finished case in " + folder.dir + ": " + available);
        casesOf.push_back(matched);
    }
    std::vector<SettlementLayer> layers = soilLayers(track::readTrackDescription(trackOf->summary.track));

    for (SettlementLayer& l : layers)
        for (const LayerSoil& s : in.layers)
            if (s.layer == l.name) {
                l.soil = findLiSeligSoil(s.soil);
                l.compressiveStrength = s.compressiveStrength;
            }

    // The computed deviator where every case of the traffic has it; else σzz for all of them
    // (one measure across the shares, so that their equivalent cycles add up).
    bool deviator = true;
    for (const auto& matched : casesOf)
        for (const ResultsCase* c : matched) deviator = deviator && hasDeviatorStress(c->summary);
    // The envelope of each share's cases, all read at the same points.
    SharedPoints shared;
    std::map<double, std::string> labels;
    std::vector<Envelope> envelopes;
    std::vector<double> cycles;
    nlohmann::json mix = nlohmann::json::array();
    for (size_t j = 0; j < in.mix.size(); ++j) {
        envelopes.push_back(envelopeOf(casesOf[j], shared, labels, deviator));
        cycles.push_back(axlePasses(in, in.mix[j]));
        nlohmann::json ids = nlohmann::json::array();
        for (const ResultsCase* c : casesOf[j]) ids.push_back(c->id);
        mix.push_back({{"axle_load_t", in.mix[j].axleLoadT}, {"speed_kmh", in.mix[j].speedKmh},
                       {"share", in.mix[j].share}, {"axle_passes", cycles.back()}, {"cases", ids}});
    }

    nlohmann::json lines = nlohmann::json::array();
    std::vector<std::pair<double, std::string>> order(labels.begin(), labels.end());
    std::stable_sort(order.begin(), order.end(),
                     [](const auto& a, const auto& b) { return std::abs(a.first) < std::abs(b.first); });
    for (const auto& [lateral, label] : order) {
        std::vector<DepthDeviators> profile;
        for (const auto& [z, s0] : envelopes.front()[lateral]) {
            (void)s0;
            DepthDeviators d{z, {}};
            for (Envelope& e : envelopes) d.deviator.push_back(e[lateral][z]);
            profile.push_back(d);
        }
        const SettlementResult r = calcLiSeligSettlement(layers, profile, cycles);
        nlohmann::json perLayer = nlohmann::json::array();
        for (size_t i = 0; i < layers.size(); ++i)
            perLayer.push_back({{"name", layers[i].name},
                                {"counted", layers[i].soil != nullptr},
                                {"settlement_mm", r.layers[i].settlement * 1e3},
                                {"integrated_from_m", r.layers[i].integratedFrom},
                                {"integrated_to_m", r.layers[i].integratedTo},
                                {"uncovered_m", r.layers[i].uncovered}});
        double uncoveredCounted = 0.0;
        for (size_t i = 0; i < layers.size(); ++i)
            if (layers[i].soil) uncoveredCounted += r.layers[i].uncovered;
        lines.push_back({{"label", label},
                         {"lateral_m", lateral},
                         {"settlement_mm", r.settlement * 1e3},
                         {"settlement_margin_mm", (in.allowableSettlement - r.settlement) * 1e3},
                         {"settlement_pass", r.settlement <= in.allowableSettlement},
                         {"max_strain_percent", r.maxStrain * 100.0},
                         {"max_strain_depth_m", r.maxStrainDepth},
                         {"strain_margin_percent", (in.allowableStrain - r.maxStrain) * 100.0},
                         {"strain_pass", r.maxStrain <= in.allowableStrain},
                         {"counted_layers_uncovered_m", uncoveredCounted},
                         {"layers", perLayer},
                         {"profile", profileJson(r, layers)}});
    }

    nlohmann::json soils = nlohmann::json::array();
    for (const SettlementLayer& l : layers) {
        nlohmann::json e{{"name", l.name}, {"top_m", l.top}, {"bottom_m", l.bottom}};
        if (l.soil) {
            e["soil"] = l.soil->name;
            e["a_percent"] = l.soil->aPercent;
            e["b"] = l.soil->b;
            e["m"] = l.soil->m;
            e["compressive_strength_kPa"] = l.compressiveStrength / 1e3;
        } else {
            e["soil"] = nullptr;
        }
        soils.push_back(e);
    }
    return {{"file", in.file},
            {"model", "Li and Selig (1996): eps_p (%) = a (sigma_d/sigma_s)^m N^b, per layer; "
                      "several loads by equivalent cycles"},
            {"track", trackOf->summary.track},
            {"mgt_per_year", in.mgtPerYear},
            {"years", in.years},
            {"cycles", "N = share x MGT per year x years x 1e6 / axle load (t): one cycle per axle pass"},
            {"deviator_stress", deviator ? kTrueDeviatorNote : kDeviatorNote},
            {"mix", mix},
            {"layers", soils},
            {"limits", {{"allowable_strain_percent", in.allowableStrain * 100.0},
                        {"allowable_settlement_mm", in.allowableSettlement * 1e3},
                        {"source", "Li and Selig (1998) design criteria as recalled, not checked in the "
                                   "paper's text (docs/reference/settlement-models.md §3)"}}},
            {"lines", lines}};
}

void checkSettlementTraffic(const std::string& inputFile, const std::string& trackFile,
                            const std::vector<std::pair<double, double>>& loadSpeeds) {
    const SettlementInput in = readSettlementInput(inputFile, layerNames(track::readTrackDescription(trackFile)));
    std::string available;
    for (const auto& [t, kmh] : loadSpeeds) available += (available.empty() ? "" : ", ") + loadSpeed(t, kmh);
    for (const TrafficShare& share : in.mix) {
        const bool run = std::any_of(loadSpeeds.begin(), loadSpeeds.end(), [&](const auto& c) {
            return c.first == share.axleLoadT && c.second == share.speedKmh;
        });
        if (!run)
            throw InputError(share.where, loadSpeed(share.axleLoadT, share.speedKmh),
                             "the axle load and speed of a case the run makes: " + available);
    }
}

} // namespace trackbed
