// `trackbed describe track FILE [--json]`: the layers of a track description, and the size
// and quality of its mesh: nodes, elements, free DOFs, worst scaled Jacobian and aspect
// ratio. reduced_dof is null here: the reduced size is known only once a reduction is built.
#include "framework/cli/commands.h"

#include "track/assembly.h"
#include "track/embankment_mesher.h"
#include "track/track_description.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <memory>
#include <string>

namespace trackbed::cli {

namespace {
void runDescribe(const std::string& file, bool json) {
    using namespace trackbed::track;
    const TrackDescription track = readTrackDescription(file);
    const TrackMesh mesh = buildTrackMesh(track);
    const DofMap dofs = numberDofs(mesh);

    nlohmann::json layers = nlohmann::json::array();
    double zTop = track.ballastTop();
    auto layerJson = [&](const std::string& name, const ElasticMaterial& m, double thickness,
                         double topWidth, double bottomWidth, double slope) {
        const auto it = mesh.elementSets.find(name);
        layers.push_back({{"name", name},
                          {"top_depth_m", 0.0 - zTop + 0.0},
                          {"thickness_m", thickness},
                          {"top_width_m", topWidth},
                          {"bottom_width_m", bottomWidth},
                          {"slope_1_to_n", slope},
                          {"youngs_modulus_Pa", m.youngsModulus},
                          {"poisson_ratio", m.poissonRatio},
                          {"density_kg_m3", m.density},
                          {"elements", it == mesh.elementSets.end() ? 0 : it->second.size()}});
        zTop -= thickness;
    };
    for (const Layer& l : track.layers)
        layerJson(l.name, l.material, l.thickness, l.topWidth, l.bottomWidth(), l.slope);
    layerJson("foundation", track.foundation.material, track.foundation.thickness,
              track.foundation.width, track.foundation.width, 0.0);

    const size_t beams = 2 * (mesh.rails[0].nodes.size() - 1);
    nlohmann::json out = {
        {"track", file},
        {"model_length_m", track.modelLength},
        {"sleepers", track.sleeperCount()},
        {"nodes", mesh.nodes.size()},
        {"elements", mesh.hexahedra.size() + beams + mesh.fasteners.size()},
        {"element_counts",
         {{"hexahedra", mesh.hexahedra.size()},
          {"sleeper_hexahedra", mesh.elementSets.count("sleeper") ? mesh.elementSets.at("sleeper").size() : 0},
          {"rail_beams", beams},
          {"fasteners", mesh.fasteners.size()}}},
        {"dof", dofs.count},
        {"reduced_dof", nullptr},
        {"layers", layers},
        {"mesh_quality",
         {{"min_scaled_jacobian", mesh.minScaledJacobian}, {"max_aspect_ratio", mesh.maxAspectRatio}}},
        {"rayleigh", {{"alpha_per_s", track.damping.alpha}, {"beta_s", track.damping.beta}}},
        {"absorbing_cut_faces", track.boundaries.absorbingCutFaces},
        {"base_nodes_fixed", mesh.baseNodes.size()},
        {"cut_face_nodes", mesh.cutFaceNodes.size()}};
    if (json) {
        std::printf("%s\n", out.dump(2).c_str());
        return;
    }
    std::printf("track %s: %.2f m long, %d sleepers\n", file.c_str(), track.modelLength,
                track.sleeperCount());
    std::printf("%-20s %8s %10s %9s %9s %7s %10s %6s %7s %9s\n", "layer", "top (m)", "thick (m)",
                "top w (m)", "bot w (m)", "slope", "E (MPa)", "nu", "rho", "elements");
    for (const auto& l : layers)
        std::printf("%-20s %8.2f %10.2f %9.2f %9.2f %7.2f %10.1f %6.2f %7.0f %9zu\n",
                    l["name"].get<std::string>().c_str(), l["top_depth_m"].get<double>(),
                    l["thickness_m"].get<double>(), l["top_width_m"].get<double>(),
                    l["bottom_width_m"].get<double>(), l["slope_1_to_n"].get<double>(),
                    l["youngs_modulus_Pa"].get<double>() / 1e6, l["poisson_ratio"].get<double>(),
                    l["density_kg_m3"].get<double>(), l["elements"].get<size_t>());
    std::printf("nodes %zu, hexahedra %zu (sleepers %zu), rail beams %zu, fasteners %zu\n",
                mesh.nodes.size(), mesh.hexahedra.size(),
                out["element_counts"]["sleeper_hexahedra"].get<size_t>(), beams, mesh.fasteners.size());
    std::printf("free DOF %d (base fixed: %zu nodes); reduced DOF: not built\n", dofs.count,
                mesh.baseNodes.size());
    std::printf("mesh quality: min scaled Jacobian %.3f, max aspect ratio %.1f\n",
                mesh.minScaledJacobian, mesh.maxAspectRatio);
    std::printf("Rayleigh damping alpha %.4g 1/s, beta %.4g s; absorbing cut faces %s\n",
                track.damping.alpha, track.damping.beta,
                track.boundaries.absorbingCutFaces ? "on" : "off");
}
} // namespace

void addDescribeTrackCommand(CLI::App& describe) {
    auto file = std::make_shared<std::string>();
    auto json = std::make_shared<bool>(false);
    CLI::App* cmd = describe.add_subcommand("track", "Layers, mesh size and quality of a track");
    cmd->add_option("file", *file, "track description (.toml)")->required();
    cmd->add_flag("--json", *json, "print JSON");
    cmd->callback([file, json] { runDescribe(*file, *json); });
}

} // namespace trackbed::cli
