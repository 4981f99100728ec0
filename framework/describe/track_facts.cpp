#include "framework/describe/track_facts.h"

#include "common/input_error.h"
#include "framework/api/track_coupling.h"
#include "framework/plugin/plugin_host.h"
#include "framework/run/process_model_store.h"

#include <cmath>

namespace trackbed {

size_t railBeamCount(const track::TrackMesh& mesh) { return 2 * (mesh.rails[0].nodes.size() - 1); }

namespace {

// The reduced model's sizes, as the coupled run gets them (same plugin, cache and settings).
nlohmann::json reducedSizes(const TrackDescribeRequest& o) {
    PluginHost& host = PluginHost::instance();
    host.loadAll();
    CouplingSetup setup;
    setup.trackFile = o.file;
    setup.cacheDir = o.cache;
    // Probes in the order the shipped study scenario lists them (all centreline, then all
    // under the left rail), so that the same depths find the same cached model.
    for (double d : o.probeDepths) setup.probes.push_back({d, 0.0, -1.0, "centreline"});
    for (double d : o.probeDepths) setup.probes.push_back({d, 0.75, -1.0, "under left rail"});
    auto coupling = host.registry().makeTrackCoupling(o.coupling);
    ProcessModelStore store;
    setup.models = &store;
    const PreparedTrack prepared = coupling->prepare(setup);
    const CouplingSummary s = coupling->summary();
    nlohmann::json out{{"coupling", o.coupling}, {"method", s.method}, {"hash", prepared.modelHash},
                       {"origin", s.origin}};
    for (const auto& kv : s.numbers) out[kv.first] = kv.second;
    // The names `trackbed describe track` has always printed.
    // A count: the coupling summary holds its numbers as doubles.
    if (out.contains("reduced_size")) out["reduced_dof"] = std::lround(out["reduced_size"].get<double>());
    return out;
}

// Each layer from the top, the foundation last: geometry, material, element count.
nlohmann::json layersJson(const track::TrackDescription& track, const track::TrackMesh& mesh) {
    using namespace trackbed::track;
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
    return layers;
}


// The description as --json prints it; reduced_dof stays null until a reduction is asked for.
nlohmann::json descriptionJson(const std::string& file, const track::TrackDescription& track,
                               const track::TrackMesh& mesh, const track::DofMap& dofs) {
    const size_t beams = railBeamCount(mesh);
    return {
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
        {"layers", layersJson(track, mesh)},
        {"mesh_quality",
         {{"min_scaled_jacobian", mesh.minScaledJacobian}, {"max_aspect_ratio", mesh.maxAspectRatio}}},
        {"rayleigh", {{"alpha_per_s", track.damping.alpha}, {"beta_s", track.damping.beta}}},
        {"constant_damping_ratio", track.damping.constantRatio},
        {"absorbing_cut_faces", track.boundaries.absorbingCutFaces},
        {"base", track.boundaries.fixedBase() ? "rigid" : "viscous_spring"},
        {"base_nodes_fixed", mesh.baseFixed ? mesh.baseNodes.size() : 0},
        {"cut_face_nodes", mesh.cutFaceNodes.size()}};
}

} // namespace

TrackFacts calcTrackFacts(const TrackDescribeRequest& request) {
    TrackFacts t;
    t.track = track::readTrackDescription(request.file);
    t.mesh = track::buildTrackMesh(t.track);
    t.dofs = track::numberDofs(t.mesh);
    t.json = descriptionJson(request.file, t.track, t.mesh, t.dofs);
    if (request.reduce) {
        if (request.coupling.empty())
            throw InputError(InputLocation{"command line", 0, "--coupling"}, "(not given)",
                             "the coupling whose model --reduce builds (trackbed list shows them)");
        const nlohmann::json r = reducedSizes(request);
        t.json["reduced_dof"] = r["reduced_dof"];
        t.json["reduced_model"] = r;
    }
    return t;
}

} // namespace trackbed
