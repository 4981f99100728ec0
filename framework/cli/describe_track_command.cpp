// `trackbed describe track FILE [--json]`: the layers of a track description, and the size
// and quality of its mesh: nodes, elements, free DOFs, worst scaled Jacobian and aspect
// ratio. With --reduce the reduced model is loaded from the cache (or built, minutes, and
// cached) through the track coupling plugin, as a run would, and its size is reported;
// otherwise reduced_dof is null (the size is known only once a reduction exists).
#include "framework/cli/commands.h"

#include "common/writable_folder.h"
#include "framework/describe/track_facts.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <memory>
#include <string>

namespace trackbed::cli {

namespace {

struct DescribeTrackOptions {
    std::string file;
    bool json = false;
    bool reduce = false;
    std::string coupling; ///< the coupling that reduces the model (--coupling)
    std::string cache = "trackbed-out/cache";
    std::vector<double> probeDepths;
};

const char* baseText(const track::TrackMesh& mesh) { return mesh.baseFixed ? "fixed" : "viscous-spring"; }

// The same as text: a table of the layers, then the mesh, reduction and damping.
void printDescription(const std::string& file, const track::TrackDescription& track,
                      const track::TrackMesh& mesh, const track::DofMap& dofs,
                      const nlohmann::json& out, bool reduced) {
    std::printf("track %s: %.2f m long, %d sleepers\n", file.c_str(), track.modelLength,
                track.sleeperCount());
    std::printf("%-20s %8s %10s %9s %9s %7s %10s %6s %7s %9s\n", "layer", "top (m)", "thick (m)",
                "top w (m)", "bot w (m)", "slope", "E (MPa)", "nu", "rho", "elements");
    for (const auto& l : out["layers"])
        std::printf("%-20s %8.2f %10.2f %9.2f %9.2f %7.2f %10.1f %6.2f %7.0f %9zu\n",
                    l["name"].get<std::string>().c_str(), l["top_depth_m"].get<double>(),
                    l["thickness_m"].get<double>(), l["top_width_m"].get<double>(),
                    l["bottom_width_m"].get<double>(), l["slope_1_to_n"].get<double>(),
                    l["youngs_modulus_Pa"].get<double>() / 1e6, l["poisson_ratio"].get<double>(),
                    l["density_kg_m3"].get<double>(), l["elements"].get<size_t>());
    std::printf("nodes %zu, hexahedra %zu (sleepers %zu), rail beams %zu, fasteners %zu\n",
                mesh.nodes.size(), mesh.hexahedra.size(),
                out["element_counts"]["sleeper_hexahedra"].get<size_t>(), railBeamCount(mesh),
                mesh.fasteners.size());
    if (reduced) {
        const auto& r = out["reduced_model"];
        std::printf("free DOF %d (%s base: %zu nodes); reduced DOF %ld (%ld dynamic, up to "
                    "%.0f Hz; %s)\n",
                    dofs.count, baseText(mesh), mesh.baseNodes.size(), r["reduced_dof"].get<long>(),
                    r["dynamic_coordinates"].get<long>(), r["max_dynamic_frequency_Hz"].get<double>(),
                    r["origin"].get<std::string>().c_str());
    } else {
        std::printf("free DOF %d (%s base: %zu nodes); reduced DOF: not built (--reduce)\n",
                    dofs.count, baseText(mesh), mesh.baseNodes.size());
    }
    std::printf("mesh quality: min scaled Jacobian %.3f, max aspect ratio %.1f\n",
                mesh.minScaledJacobian, mesh.maxAspectRatio);
    if (track.damping.constantRatio > 0.0)
        std::printf("constant-ratio damping %.4g on every reduced coordinate; absorbing cut faces %s\n",
                    track.damping.constantRatio, track.boundaries.absorbingCutFaces ? "on" : "off");
    else
        std::printf("Rayleigh damping alpha %.4g 1/s, beta %.4g s; absorbing cut faces %s\n",
                    track.damping.alpha, track.damping.beta,
                    track.boundaries.absorbingCutFaces ? "on" : "off");
}

void runDescribe(const DescribeTrackOptions& o) {
    if (o.reduce) prepareWritableFolder("--cache", o.cache, FolderCreation::Later);
    TrackDescribeRequest request;
    request.file = o.file;
    request.reduce = o.reduce;
    request.coupling = o.coupling;
    request.cache = o.cache;
    request.probeDepths = o.probeDepths;
    const TrackFacts t = calcTrackFacts(request);
    if (o.json) std::printf("%s\n", t.json.dump(2).c_str());
    else printDescription(o.file, t.track, t.mesh, t.dofs, t.json, o.reduce);
}
} // namespace

void addDescribeTrackCommand(CLI::App& describe) {
    auto o = std::make_shared<DescribeTrackOptions>();
    CLI::App* cmd = describe.add_subcommand("track", "Layers, mesh size and quality of a track");
    cmd->add_option("file", o->file, "track description (.toml)")->required();
    cmd->add_flag("--json", o->json, "print JSON");
    cmd->add_flag("--reduce", o->reduce,
                  "load the reduced model from the cache, or build it (minutes) and cache it");
    cmd->add_option("--coupling", o->coupling,
                    "with --reduce: the coupling whose model is reduced (trackbed list)");
    cmd->add_option("--cache", o->cache, "reduced-model cache folder (default trackbed-out/cache)");
    cmd->add_option("--probes", o->probeDepths,
                    "probe depths (m) under the centreline and the left rail, as a run's probes")
        ->delimiter(',');
    cmd->callback([o] { runDescribe(*o); });
}

} // namespace trackbed::cli
