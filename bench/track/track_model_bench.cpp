// bench_track_model — size and build cost of the full-order track–subgrade model.
//
// Run:   bench_track_model [TRACK.toml] [--static]
// (default: tracks/heavy-haul.toml of the source tree). Prints the mesh size, the time to
// mesh, to assemble, optionally to factorise K and solve one 30 t axle at mid-length, the
// peak resident memory, and one JSON line at the end with the same figures.
#include "common/entry_point.h"
#include "track/assembly.h"
#include "track/embankment_mesher.h"
#include "track/static_response.h"
#include "track/track_description.h"

#include <nlohmann/json.hpp>

#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>

namespace {
double seconds(std::chrono::steady_clock::time_point a) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - a).count();
}
double peakMemoryMiB() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return static_cast<double>(u.ru_maxrss) / 1024.0; // ru_maxrss is in KiB on Linux
}
} // namespace

int main(int argc, char** argv) {
    using namespace trackbed::track;
    std::string path = std::string(TRACKBED_SOURCE_DIR) + "/tracks/heavy-haul.toml";
    bool runStatic = false;
    for (int i = 1; i < argc; ++i) {
        if (std::strcmp(argv[i], "--static") == 0) runStatic = true;
        else path = argv[i];
    }
    return trackbed::runEntryPoint("bench_track_model", [&] {
        // 1. Read the description.
        const TrackDescription track = readTrackDescription(path);
        // 2. Mesh.
        auto t0 = std::chrono::steady_clock::now();
        const TrackMesh mesh = buildTrackMesh(track);
        const double meshTime = seconds(t0);
        // 3. Assemble (with one probe per depth of interest under the centreline at mid-length).
        std::vector<ProbePoint> probes;
        for (double depth : {0.0, 0.7, 3.0, 9.0})
            probes.push_back({depth, 0.0, 0.5 * track.modelLength, "centreline"});
        t0 = std::chrono::steady_clock::now();
        const FullModel model = assembleFullModel(mesh, track, probes);
        const double assemblyTime = seconds(t0);
        std::printf("track            %s\n", path.c_str());
        std::printf("nodes            %zu (%d cross-section nodes x %d planes + sleepers + rails)\n",
                    mesh.nodes.size(), mesh.crossSectionNodeCount, mesh.xPlaneCount);
        std::printf("elements         %zu hexahedra, %zu beams, %zu fasteners\n",
                    mesh.hexahedra.size(), 2 * (mesh.rails[0].nodes.size() - 1),
                    mesh.fasteners.size());
        std::printf("dof              %d\n", model.dofCount);
        std::printf("nnz(K)           %ld\n", static_cast<long>(model.stiffness.nonZeros()));
        std::printf("mesh quality     min scaled Jacobian %.3f, max aspect ratio %.2f\n",
                    mesh.minScaledJacobian, mesh.maxAspectRatio);
        std::printf("mesh time        %.3f s\n", meshTime);
        std::printf("assembly time    %.3f s\n", assemblyTime);
        nlohmann::json j = {{"bench", "track_model"},
                            {"track", path},
                            {"dof", model.dofCount},
                            {"nodes", mesh.nodes.size()},
                            {"hexahedra", mesh.hexahedra.size()},
                            {"nnz_stiffness", model.stiffness.nonZeros()},
                            {"mesh_s", meshTime},
                            {"assembly_s", assemblyTime}};
        if (runStatic) {
            // 4. One 30 t axle (147.15 kN per wheel) at mid-length.
            const double x = 0.5 * track.modelLength, wheel = 30e3 * 9.81 / 2.0;
            const Eigen::VectorXd f = wheelLoadVector(model, {{0, x, wheel}, {1, x, wheel}});
            t0 = std::chrono::steady_clock::now();
            const Eigen::VectorXd u = solveStatic(model, f);
            const double solveTime = seconds(t0);
            const Eigen::VectorXd s = model.probeStressZZ * u;
            std::printf("factor+solve     %.3f s\n", solveTime);
            std::printf("rail deflection  %.3f mm\n", -1e3 * railVerticalDisplacement(model, 0, x, u));
            for (size_t p = 0; p < probes.size(); ++p)
                std::printf("sigma_zz  %4.1f m  %8.2f kPa (compression +)\n", probes[p].depth,
                            -s[p] / 1e3);
            j["factor_solve_s"] = solveTime;
            j["rail_deflection_mm"] = -1e3 * railVerticalDisplacement(model, 0, x, u);
            j["sigma_zz_bedding_surface_kPa"] = -s[0] / 1e3;
        }
        const double peak = peakMemoryMiB();
        std::printf("peak memory      %.0f MiB\n", peak);
        j["peak_memory_MiB"] = peak;
        std::printf("%s\n", j.dump().c_str());
        return 0;
    });
}
