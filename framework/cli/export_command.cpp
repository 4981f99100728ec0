// `trackbed export FILE --format vtk|inp [--wheel-load X_M:KN …] --out PATH`: the track's
// mesh for ParaView (.vtu: layer ids and, when wheel loads are given, the static
// displacement and element-centre stresses; with --modes N the N lowest mode shapes) or as
// Abaqus-format input that CalculiX runs as
// is (with a static step: the given wheel loads, by default one 30 t axle at mid-length).
#include "framework/cli/commands.h"

#include "common/input_error.h"
#include "common/writable_folder.h"
#include "track/assembly.h"
#include "track/eigen_solver.h"
#include "track/embankment_mesher.h"
#include "track/model_export.h"
#include "track/static_response.h"
#include "track/track_description.h"
#include "track/wheel_load_spec.h"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

namespace trackbed::cli {

namespace {
struct ExportOptions {
    std::string file, format, out;
    std::vector<std::string> wheelLoads;
    int modes = 0;
};

void runExport(const ExportOptions& o) {
    using namespace trackbed::track;
    prepareFolderForFile("--out", o.out, FolderCreation::Later);
    const TrackDescription track = readTrackDescription(o.file);
    std::vector<WheelLoad> loads = parseWheelLoads(o.wheelLoads);
    for (const WheelLoad& l : loads) {
        if (l.x < 0 || l.x > track.modelLength) {
            throw InputError(InputLocation{"command line", 0, "--wheel-load"}, formatValue(l.x),
                             "a position in [0, " + formatValue(track.modelLength) + "] m");
        }
    }
    const TrackMesh mesh = buildTrackMesh(track);
    // Every input is read: now the output's folder may appear.
    prepareFolderForFile("--out", o.out, FolderCreation::Now);
    if (o.format == "inp") {
        if (loads.empty()) {
            // One 30 t axle at mid-length: 30 000 kg × 9.81 m/s² / 2 per wheel.
            const double x = 0.5 * track.modelLength, wheel = 30e3 * 9.81 / 2;
            loads = {{0, x, wheel}, {1, x, wheel}};
        }
        writeAbaqusInput(o.out, mesh, track, loads);
    } else {
        const DofMap dofs = numberDofs(mesh);
        VtkFields fields;
        if (!loads.empty() || o.modes > 0) {
            const FullModel model = assembleFullModel(mesh, track, {});
            if (!loads.empty()) fields.displacement = solveStatic(model, wheelLoadVector(model, loads));
            if (o.modes > 0) {
                EigenPairs pairs = lowestEigenpairs(model.stiffness, model.mass, o.modes);
                fields.modeFrequenciesHz = pairs.frequenciesHz();
                fields.modes = std::move(pairs.vectors);
            }
        }
        writeVtk(o.out, mesh, track, dofs, fields);
    }
    std::printf("wrote %s (%zu nodes, %zu hexahedra)\n", o.out.c_str(), mesh.nodes.size(),
                mesh.hexahedra.size());
}
} // namespace

void addExportCommand(CLI::App& app) {
    auto opt = std::make_shared<ExportOptions>();
    CLI::App* cmd = app.add_subcommand("export", "Export the track mesh (VTK .vtu or Abaqus .inp)");
    cmd->add_option("file", opt->file, "track description (.toml)")->required();
    cmd->add_option("--format", opt->format, "vtk or inp")
        ->required()
        ->check(CLI::IsMember({"vtk", "inp"}));
    cmd->add_option("--wheel-load", opt->wheelLoads, "X_M:KN on each rail (repeatable)");
    cmd->add_option("--modes", opt->modes, "vtk: also the N lowest mode shapes of the full model")
        ->check(CLI::Range(0, 200));
    cmd->add_option("--out", opt->out, "output path")->required();
    cmd->callback([opt] { runExport(*opt); });
}

} // namespace trackbed::cli
