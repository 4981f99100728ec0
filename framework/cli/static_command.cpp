// `trackbed static FILE --wheel-load X_M:KN [...] [--probes D1,D2,…] [--probe-x X] [--json]`:
// static response of the full-order track–subgrade model to vertical wheel loads (KN on
// each rail at X_M). Prints σzz (kPa, compression positive) and uz (mm, up positive) at the
// probe depths (below the top of the bedding surface) under the centreline and under each
// rail, at x = --probe-x (default: the first wheel load's position), and the rails'
// deflection under each load (mm, downward positive). --field FILE.vtu also writes the
// static field on the field planes of a run's snapshots (track/field_set.h, docs/fields.md),
// the cross-section at --probe-x.
#include "framework/cli/commands.h"

#include "common/input_error.h"
#include "common/writable_folder.h"
#include "framework/run/vtk_field_series.h"
#include "track/assembly.h"
#include "track/field_set.h"
#include "track/static_response.h"
#include "track/track_description.h"
#include "track/wheel_load_spec.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

namespace trackbed::cli {

namespace {
struct StaticOptions {
    std::string file;
    std::vector<std::string> wheelLoads;
    std::string probes = "0,0.7,3,9";
    double probeX = -1.0;
    bool probeXGiven = false;
    bool json = false;
    std::string field; ///< .vtu of the static field; empty: none
};

/// The static field at the model's field points (compression positive, as the probes).
void writeStaticField(const std::string& path, const track::FullModel& model, const Eigen::VectorXd& u) {
    const track::FieldPoints& f = model.fieldPoints;
    FieldGeometry g;
    for (const Eigen::Vector3d& p : f.points) g.points.push_back({p.x(), p.y(), p.z()});
    g.quads = f.quads;
    g.quadLayer = f.quadLayer;
    g.layerNames = f.layerNames;
    g.description = "static field on the centreline and left-rail planes and the section at x = " +
                    formatValue(f.sectionX) + " m (docs/fields.md)";
    const Eigen::VectorXd d = model.fieldDisplacement * u, s = -(model.fieldStress * u),
                          szz = -(model.fieldStressZZ * u);
    FieldSample sample;
    sample.displacement.assign(d.data(), d.data() + d.size());
    sample.stress.assign(s.data(), s.data() + s.size());
    sample.sigmaZZ.assign(szz.data(), szz.data() + szz.size());
    writeFieldVtu(path, g, sample);
}

void runStatic(const StaticOptions& o) {
    using namespace trackbed::track;
    if (!o.field.empty()) {
        if (o.field.size() < 4 || o.field.compare(o.field.size() - 4, 4, ".vtu") != 0)
            throw InputError(InputLocation{"command line", 0, "--field"}, "\"" + o.field + "\"",
                             "a file name ending in .vtu (VTK XML unstructured grid)");
        prepareFolderForFile("--field", o.field, FolderCreation::Later);
    }
    const TrackDescription track = readTrackDescription(o.file);
    const std::vector<WheelLoad> loads = parseWheelLoads(o.wheelLoads);
    const std::vector<double> depths = parseDepthList(o.probes);
    const double x = o.probeXGiven ? o.probeX : loads.front().x;
    if (x < 0 || x > track.modelLength) {
        throw InputError(InputLocation{"command line", 0, "--probe-x"}, formatValue(x),
                         "a position in [0, " + formatValue(track.modelLength) + "] m");
    }
    for (const WheelLoad& l : loads) {
        if (l.x < 0 || l.x > track.modelLength) {
            throw InputError(InputLocation{"command line", 0, "--wheel-load"}, formatValue(l.x),
                             "a position in [0, " + formatValue(track.modelLength) + "] m");
        }
    }
    struct Where {
        double y;
        const char* name;
    };
    const Where lines[3] = {{0.0, "centreline"},
                            {track.rail.lateralPosition, "left rail"},
                            {-track.rail.lateralPosition, "right rail"}};
    std::vector<ProbePoint> probes;
    for (double depth : depths)
        for (const Where& w : lines) probes.push_back({depth, w.y, x, w.name});

    FieldSetSpec fields;
    fields.enabled = !o.field.empty();
    const FullModel model = buildFullModelWithFields(track, probes, fields);
    const Eigen::VectorXd u = solveStatic(model, wheelLoadVector(model, loads));
    if (fields.enabled) {
        prepareFolderForFile("--field", o.field, FolderCreation::Now);
        writeStaticField(o.field, model, u);
    }
    const Eigen::VectorXd szz = model.probeStressZZ * u;
    const Eigen::VectorXd disp = model.probeDisplacement * u;

    nlohmann::json out;
    out["track"] = o.file;
    out["dof"] = model.dofCount;
    out["probe_x_m"] = x;
    nlohmann::json jl = nlohmann::json::array();
    for (const WheelLoad& l : loads)
        jl.push_back({{"rail", l.rail == 0 ? "left" : "right"}, {"x_m", l.x}, {"kN", l.force / 1e3}});
    out["wheel_loads"] = jl;
    nlohmann::json jp = nlohmann::json::array();
    for (size_t p = 0; p < probes.size(); ++p) {
        jp.push_back({{"depth_m", probes[p].depth},
                      {"lateral_m", probes[p].lateral},
                      {"label", probes[p].label},
                      {"sigma_zz_kPa", -szz[p] / 1e3},
                      {"uz_mm", disp[3 * p + 2] * 1e3}});
    }
    out["probes"] = jp;
    nlohmann::json jr = nlohmann::json::array();
    for (const WheelLoad& l : loads) {
        jr.push_back({{"rail", l.rail == 0 ? "left" : "right"},
                      {"x_m", l.x},
                      {"deflection_mm", -1e3 * railVerticalDisplacement(model, l.rail, l.x, u)}});
    }
    out["rail_deflection_mm"] = jr;
    if (fields.enabled) {
        out["field_file"] = o.field;
        out["field_points"] = model.fieldPoints.points.size();
    }

    if (o.json) {
        std::printf("%s\n", out.dump(2).c_str());
        return;
    }
    std::printf("static response of %s (%d DOF)\n", o.file.c_str(), model.dofCount);
    if (fields.enabled)
        std::printf("  field: %s (%zu points)\n", o.field.c_str(), model.fieldPoints.points.size());
    for (const WheelLoad& l : loads)
        std::printf("  wheel load %.2f kN on the %s rail at x = %.3f m\n", l.force / 1e3,
                    l.rail == 0 ? "left" : "right", l.x);
    std::printf("\nat x = %.3f m; sigma_zz compression positive, uz up positive\n", x);
    std::printf("%9s  %-11s %10s %14s %10s\n", "depth (m)", "line", "y (m)", "sigma_zz (kPa)",
                "uz (mm)");
    for (size_t p = 0; p < probes.size(); ++p)
        std::printf("%9.3f  %-11s %10.4f %14.3f %10.4f\n", probes[p].depth, probes[p].label.c_str(),
                    probes[p].lateral, -szz[p] / 1e3, disp[3 * p + 2] * 1e3);
    std::printf("\nrail deflection (mm, downward positive)\n");
    for (const auto& r : jr)
        std::printf("  %-5s rail at x = %.3f m: %.4f\n", r["rail"].get<std::string>().c_str(),
                    r["x_m"].get<double>(), r["deflection_mm"].get<double>());
}
} // namespace

void addStaticCommand(CLI::App& app) {
    auto opt = std::make_shared<StaticOptions>();
    CLI::App* cmd = app.add_subcommand(
        "static", "Static response of the full-order track model to vertical wheel loads");
    cmd->add_option("file", opt->file, "track description (.toml)")->required();
    cmd->add_option("--wheel-load", opt->wheelLoads,
                    "X_M:KN — a load of KN kN on each rail at X_M m (repeatable)")
        ->required();
    cmd->add_option("--probes", opt->probes, "depths below the bedding surface, m (D1,D2,…)");
    cmd->add_option("--probe-x", opt->probeX, "x of the probes (default: the first wheel load)");
    cmd->add_flag("--json", opt->json, "print JSON");
    cmd->add_option("--field", opt->field,
                    "also write the static field (displacement, stress) on the field planes to this .vtu "
                    "(docs/fields.md)");
    cmd->callback([opt, cmd] {
        opt->probeXGiven = cmd->count("--probe-x") > 0;
        runStatic(*opt);
    });
}

} // namespace trackbed::cli
