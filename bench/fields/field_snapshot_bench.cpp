// bench_field_snapshot CACHE_FILE [--repeat N]: the cost of one field snapshot (docs/fields.md)
// on a cached reduced model with field rows (reduced-<hash>.bin, as a run with field_output
// writes it): the rows it holds and their bytes, the reconstruction of one snapshot (the same
// products as TrackSubgradeCoupling::sampleField, on random coordinates: the cost does not
// depend on their values) and the writing of its .vtu, apart; medians of N repetitions.
#include "framework/run/vtk_field_series.h"
#include "track/reduced_model_cache.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

} // namespace

int main(int argc, char** argv) {
    using namespace trackbed;
    if (argc < 2) {
        std::fprintf(stderr, "usage: bench_field_snapshot CACHE_FILE [--repeat N]\n");
        return 2;
    }
    const std::string path = argv[1];
    const int repeat = argc > 3 && std::string(argv[2]) == "--repeat" ? std::max(1, std::atoi(argv[3])) : 20;
    const std::string stem = std::filesystem::path(path).stem().string(); // reduced-<hash>
    const std::string hash = stem.substr(stem.find('-') + 1);
    track::CacheMiss why;
    const auto loaded = track::loadReducedModel(path, hash, &why);
    if (!loaded || !loaded->hasFields()) {
        std::fprintf(stderr, "%s: %s\n", path.c_str(), loaded ? "a model without field rows" : track::describe(why));
        return 2;
    }
    const track::ReducedModel& rm = *loaded;
    const Eigen::Index nd = rm.dynamicCount, points = static_cast<Eigen::Index>(rm.fieldPoints.points.size());
    const Eigen::Index rows = rm.fieldDisplacementRows.rows() + rm.fieldStressRows.rows() + rm.fieldStressZZRows.rows();
    const double rowBytes = 8.0 * rows * (nd + rm.railDofCount());

    FieldGeometry g;
    for (const auto& p : rm.fieldPoints.points) g.points.push_back({p.x(), p.y(), p.z()});
    g.quads = rm.fieldPoints.quads;
    g.quadLayer = rm.fieldPoints.quadLayer;
    g.description = "bench_field_snapshot";
    const Eigen::MatrixXd motion = Eigen::MatrixXd::Random(nd, 3);
    const Eigen::VectorXd loads = Eigen::VectorXd::Random(rm.railDofCount());
    const std::string out = (std::filesystem::temp_directory_path() / ("bench-field-" + hash + ".vtu")).string();
    std::vector<double> reconstruct, write;
    std::size_t bytes = 0;
    FieldSample s;
    for (int k = 0; k < repeat; ++k) {
        const auto t0 = Clock::now();
        const Eigen::MatrixXd u = rm.fieldDisplacementRows * motion;
        const Eigen::VectorXd u0 = u.col(0) + rm.quasiStaticFieldDisplacement * loads;
        const Eigen::VectorXd s6 = rm.fieldStressRows * motion.col(0) + rm.quasiStaticFieldStress * loads;
        const Eigen::VectorXd zz = rm.fieldStressZZRows * motion.col(0) + rm.quasiStaticFieldStressZZ * loads;
        s.displacement.assign(u0.data(), u0.data() + u0.size());
        s.velocity.assign(u.col(1).data(), u.col(1).data() + u.rows());
        s.acceleration.assign(u.col(2).data(), u.col(2).data() + u.rows());
        s.stress.assign(s6.data(), s6.data() + s6.size());
        s.sigmaZZ.assign(zz.data(), zz.data() + zz.size());
        const auto t1 = Clock::now();
        bytes = writeFieldVtu(out, g, s);
        const auto t2 = Clock::now();
        reconstruct.push_back(std::chrono::duration<double>(t1 - t0).count());
        write.push_back(std::chrono::duration<double>(t2 - t1).count());
    }
    std::filesystem::remove(out);
    std::printf("%s: %lld field points, %lld rows over %lld dynamic coordinates + %d rail DOFs = %.1f MB\n",
                path.c_str(), static_cast<long long>(points), static_cast<long long>(rows),
                static_cast<long long>(nd), rm.railDofCount(), rowBytes / 1e6);
    std::printf("one snapshot (median of %d): reconstruct %.2f ms, write %.2f ms (%zu bytes)\n", repeat,
                1e3 * median(reconstruct), 1e3 * median(write), bytes);
    nlohmann::json j{{"field_points", points},          {"rows", rows},
                     {"dynamic_coordinates", nd},       {"rail_dofs", rm.railDofCount()},
                     {"row_bytes", rowBytes},           {"reconstruct_s", median(reconstruct)},
                     {"write_s", median(write)},        {"vtu_bytes", bytes}};
    std::printf("%s\n", j.dump().c_str());
    return 0;
}
