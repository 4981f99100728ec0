// Field rows (track/field_set.h): which nodes the field set holds on the small test track's
// mesh; the reduction carries them with the probes' split (dynamic rows plus the quasi-static
// part) and meets full-order statics as the probes do; the settings' text of a model without
// fields is what it was before fields existed; the cache keeps them bit for bit and refuses
// rows of the wrong shape.
#include "track/embankment_mesher.h"
#include "track/field_set.h"
#include "track/model_definition.h"
#include "track/model_reduction.h"
#include "track/reduced_model_cache.h"
#include "track/sparse_solver.h"

#include "small_track_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <set>
#include <stdexcept>
#include <string>
#include <unistd.h>

namespace trackbed::track {
namespace {

// The stand-in has no mesh: its field is the probes' own recovery at the probes' points, which
// the reduction treats as it treats any field (a recovery matrix on the free DOFs).
FullModel standInWithFields() {
    testing::SmallTrackSettings s;
    s.length = 3.6;
    s.latticeWidth = 5;
    s.latticeDepth = 2;
    FullModel full = testing::makeSmallTrackModel(s);
    for (const ProbePoint& p : full.probes) full.fieldPoints.points.emplace_back(p.x, p.lateral, -p.depth);
    full.fieldPoints.quads = {{0, 1, 1, 0}};
    full.fieldPoints.quadLayer = {1};
    full.fieldPoints.layerNames = {"ballast", "bedding_surface"};
    full.fieldDisplacement = full.probeDisplacement;
    full.fieldStress = full.probeStress;
    full.fieldStressZZ = full.probeStressZZ;
    return full;
}

ReductionSettings withFields() {
    ReductionSettings s;
    s.krylovBlocks = 2;
    s.fields.enabled = true;
    return s;
}

double relativeError(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
    return (a - b).norm() / b.norm();
}

TEST(FieldSettings, TextWithoutFieldsIsUnchanged) {
    // The text before fields existed (commit 904a43a), verbatim: a model without fields keeps
    // its key text, so its cached files stay valid under the same model code.
    EXPECT_EQ(ReductionSettings{}.describe(),
              "krylovBlocks=6\nkrylovBlockSize=200\ndeflationTolerance=9.9999999999999995e-08\n"
              "dynamicCutoffHz=300\ncutoffGapWindow=0.050000000000000003\ndashpotBlocks=1\n"
              "shiftFrequenciesHz=\n");
    ReductionSettings fields;
    fields.fields.enabled = true;
    EXPECT_NE(fields.describe().find(fields.fields.describe()), std::string::npos);
    EXPECT_NE(reducedModelDefinition("track", ReductionSettings{}).key,
              reducedModelDefinition("track", fields).key);
}

TEST(FieldSet, PlanesOfTheSmallTrack) {
    const TrackDescription track =
        readTrackDescription(std::string(TRACKBED_SOURCE_DIR) + "/tests/data/small-track.toml");
    const TrackMesh mesh = buildTrackMesh(track);
    // A probe off the mesh planes: the section is the nearest plane (sleeper centre 6.3 m).
    const std::vector<ProbePoint> probes = {{0.7, 0.0, 6.31, ""}};
    FieldSetSpec spec;
    spec.enabled = true;
    spec.halfLength = 2.0;
    const FieldPoints f = selectFieldPoints(mesh, track, probes, spec);
    // Coordinates are compared to 1e-9 m: the mesher computes them, the planes are exact.
    const double tol = 1e-9;
    EXPECT_NEAR(f.sectionX, 6.3, tol);
    int centre = 0, rail = 0, section = 0;
    for (const Eigen::Vector3d& p : f.points) {
        const bool onSection = std::abs(p.x() - f.sectionX) < tol;
        const bool onCentre = std::abs(p.y()) < tol, onRail = std::abs(p.y() - track.rail.lateralPosition) < tol;
        EXPECT_TRUE(onSection || ((onCentre || onRail) && std::abs(p.x() - f.sectionX) <= 2.0 + tol))
            << p.transpose();
        section += onSection;
        centre += onCentre;
        rail += onRail;
    }
    // Every plane is there, the section whole (every solid node of its plane).
    int sectionNodes = 0;
    for (int n = 0; n < mesh.solidNodeCount; ++n) sectionNodes += std::abs(mesh.nodes[n].x() - 6.3) < tol;
    EXPECT_EQ(section, sectionNodes);
    EXPECT_GT(centre, 20);
    EXPECT_GT(rail, 20);
    // Every cell lies on one plane, and none is listed twice.
    std::set<std::array<int, 4>> seen;
    for (size_t q = 0; q < f.quads.size(); ++q) {
        Eigen::Vector3d lo = f.points[f.quads[q][0]], hi = lo;
        for (int i : f.quads[q]) {
            lo = lo.cwiseMin(f.points[i]);
            hi = hi.cwiseMax(f.points[i]);
        }
        const Eigen::Vector3d extent = hi - lo;
        EXPECT_TRUE(extent.x() < tol || extent.y() < tol) << "quad " << q;
        std::array<int, 4> key = f.quads[q];
        std::sort(key.begin(), key.end());
        EXPECT_TRUE(seen.insert(key).second) << "quad " << q;
        EXPECT_EQ(f.quadLayer[q] >= 0 && f.quadLayer[q] < kLayerCount, true);
    }
    EXPECT_GT(f.quads.size(), f.points.size() / 2);

    // The displacement rows of a node read that node's DOFs, and nothing else.
    FullModel model = assembleFullModel(mesh, track, probes);
    const DofMap dofs = numberDofs(mesh);
    buildFieldRows(mesh, track, dofs, spec, model);
    ASSERT_EQ(model.fieldDisplacement.rows(), 3 * static_cast<Eigen::Index>(f.points.size()));
    ASSERT_EQ(model.fieldStress.rows(), 6 * static_cast<Eigen::Index>(f.points.size()));
    Eigen::VectorXd u = Eigen::VectorXd::LinSpaced(dofs.count, 1.0, 2.0);
    const Eigen::VectorXd atNodes = model.fieldDisplacement * u;
    int checked = 0;
    for (int n = 0; n < mesh.solidNodeCount; ++n) {
        for (size_t i = 0; i < f.points.size(); ++i) {
            if ((mesh.nodes[n] - f.points[i]).norm() > tol) continue;
            for (int c = 0; c < 3; ++c) {
                const int dof = dofs.nodeDofs[n][c];
                EXPECT_DOUBLE_EQ(atNodes[3 * i + c], dof < 0 ? 0.0 : u[dof]);
            }
            ++checked;
        }
    }
    EXPECT_EQ(checked, static_cast<int>(f.points.size()));
}

TEST(FieldRows, StaticFieldEqualsFullOrderAsTheProbesDo) {
    const FullModel full = standInWithFields();
    const ReducedModel red = reduceModel(full, withFields());
    ASSERT_TRUE(red.hasFields());
    const int nd = red.dynamicCount;
    const Eigen::Index points = static_cast<Eigen::Index>(full.fieldPoints.points.size());
    ASSERT_EQ(red.fieldDisplacementRows.rows(), 3 * points);
    ASSERT_EQ(red.fieldDisplacementRows.cols(), nd);
    ASSERT_EQ(red.quasiStaticFieldStress.cols(), red.railDofCount());

    // Unit-free loads on both rails, as in the probes' test (test_model_reduction.cpp).
    Eigen::VectorXd F = Eigen::VectorXd::Zero(full.dofCount), P = Eigen::VectorXd::Zero(red.railDofCount());
    Eigen::VectorXd g = Eigen::VectorXd::Zero(red.size());
    Eigen::RowVectorXd row(red.size());
    for (int r = 0; r < 2; ++r) {
        const double x = red.railStart(r) + (0.3 + 0.2 * r) * (red.railEnd(r) - red.railStart(r));
        double a[4];
        const int k = red.railHermite(r, x, a);
        const double force = 1.5e5;
        const RailDofs& rd = full.rails[r];
        const int dofs[4] = {rd.uz[k], rd.thetaY[k], rd.uz[k + 1], rd.thetaY[k + 1]};
        const int idx[4] = {red.railDofIndex(r, k, 0), red.railDofIndex(r, k, 1),
                            red.railDofIndex(r, k + 1, 0), red.railDofIndex(r, k + 1, 1)};
        for (int j = 0; j < 4; ++j) {
            F[dofs[j]] -= force * a[j];
            P[idx[j]] -= force * a[j];
        }
        red.railVerticalRow(r, x, row.data());
        g -= force * row.transpose();
    }
    SparseCholesky chol;
    chol.factorize(full.stiffness);
    const Eigen::VectorXd u = chol.solve(F);
    const Eigen::VectorXd qd = g.cwiseQuotient(red.omegaSquared).head(nd);
    // The bound of the probes' split (test_model_reduction.cpp): the quasi-static part is the
    // exact flexibility minus the dynamic share, so round-off alone separates the two.
    const double tolerance = 1e-9;
    EXPECT_LT(relativeError(red.fieldDisplacementRows * qd + red.quasiStaticFieldDisplacement * P,
                            full.fieldDisplacement * u),
              tolerance);
    EXPECT_LT(relativeError(red.fieldStressRows * qd + red.quasiStaticFieldStress * P, full.fieldStress * u),
              tolerance);
    EXPECT_LT(relativeError(red.fieldStressZZRows * qd + red.quasiStaticFieldStressZZ * P,
                            full.fieldStressZZ * u),
              tolerance);
    // The field here is the probes' recovery: the rows are the probes' dynamic columns, built
    // through another product order (row blocks), so equal to round-off of the products.
    EXPECT_LT((red.fieldStressRows - red.probeStressRows.leftCols(nd)).norm(),
              1e-12 * red.probeStressRows.norm());
    EXPECT_LT((red.quasiStaticFieldStressZZ - red.quasiStaticProbeStressZZ).norm(),
              1e-12 * red.quasiStaticProbeStressZZ.norm());

    // Fields asked for but not built (or the other way round) is a caller's bug, refused.
    EXPECT_THROW(reduceModel(testing::makeSmallTrackModel(), withFields()), std::logic_error);
}

TEST(FieldRows, CacheKeepsThemAndRefusesWrongShapes) {
    const ReducedModel red = reduceModel(standInWithFields(), withFields());
    const std::string path =
        std::string(TRACKBED_BINARY_DIR) + "/field-rows-cache-" + std::to_string(::getpid()) + ".bin";
    saveReducedModel(red, path);
    CacheMiss why = CacheMiss::malformed;
    const auto loaded = loadReducedModel(path, red.hash, &why);
    ASSERT_TRUE(loaded.has_value()) << describe(why);
    // Raw doubles and integers written and read back: exact equality.
    EXPECT_EQ(loaded->fieldPoints.points, red.fieldPoints.points);
    EXPECT_EQ(loaded->fieldPoints.quads, red.fieldPoints.quads);
    EXPECT_EQ(loaded->fieldPoints.quadLayer, red.fieldPoints.quadLayer);
    EXPECT_EQ(loaded->fieldPoints.layerNames, red.fieldPoints.layerNames);
    EXPECT_EQ(loaded->fieldPoints.sectionX, red.fieldPoints.sectionX);
    EXPECT_EQ(loaded->fieldDisplacementRows, red.fieldDisplacementRows);
    EXPECT_EQ(loaded->fieldStressRows, red.fieldStressRows);
    EXPECT_EQ(loaded->fieldStressZZRows, red.fieldStressZZRows);
    EXPECT_EQ(loaded->quasiStaticFieldDisplacement, red.quasiStaticFieldDisplacement);
    EXPECT_EQ(loaded->quasiStaticFieldStress, red.quasiStaticFieldStress);
    EXPECT_EQ(loaded->quasiStaticFieldStressZZ, red.quasiStaticFieldStressZZ);

    ReducedModel wrong = red;
    wrong.fieldStressRows.conservativeResize(wrong.fieldStressRows.rows() - 1, Eigen::NoChange);
    saveReducedModel(wrong, path);
    EXPECT_FALSE(loadReducedModel(path, red.hash, &why));
    EXPECT_EQ(why, CacheMiss::malformed);
    wrong = red;
    wrong.fieldPoints.quads[0][2] = static_cast<int>(wrong.fieldPoints.points.size());
    saveReducedModel(wrong, path);
    EXPECT_FALSE(loadReducedModel(path, red.hash, &why));
    EXPECT_EQ(why, CacheMiss::malformed);
    std::remove(path.c_str());
}

} // namespace
} // namespace trackbed::track
