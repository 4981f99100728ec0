// The probe tensors of a block of samples (plugins/track_subgrade/probe_tensor_batch.h)
// against the reduced model's own rows, sample by sample, on the small test track's reduced
// model: probes inside one layer take their strain from a compliance found from the rows,
// which must be the layer's isotropic compliance; probes on a layer interface keep their rows.
#include "plugins/track_subgrade/probe_tensor_batch.h"
#include "plugins/track_subgrade/reduced_model_source.h"

#include "track/assembly.h"
#include "track/model_reduction.h"

#include <gtest/gtest.h>

#include <random>

namespace trackbed::track_subgrade {
namespace {

const std::string kTrack = std::string(TRACKBED_SOURCE_DIR) + "/tests/data/small-track.toml";

class ProbeTensorBatchTest : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        const track::TrackDescription desc = track::readTrackDescription(kTrack);
        // 0.0 and 0.7 m: the tops of the bedding surface and underlayer (interfaces of two
        // materials); 0.35 and 1.6 m inside the bedding surface and underlayer.
        const std::vector<ProbeSpec> probes = {{0.0, 0.0, -1.0, "i0"},
                                               {0.35, 0.0, -1.0, "in1"},
                                               {0.7, 0.75, -1.0, "i2"},
                                               {1.6, 0.75, -1.0, "in3"}};
        const track::FullModel full = track::buildFullModel(desc, placeProbes(desc, probes));
        // Two small blocks keep the test at seconds; the relation tested holds for any basis.
        track::ReductionSettings settings;
        settings.krylovBlocks = 2;
        settings.krylovBlockSize = 40;
        model_ = new track::ReducedModel(track::reduceModel(full, settings));
        desc_ = new track::TrackDescription(desc);
    }
    static void TearDownTestSuite() {
        delete model_;
        delete desc_;
    }
    static track::ReducedModel* model_;
    static track::TrackDescription* desc_;
};
track::ReducedModel* ProbeTensorBatchTest::model_ = nullptr;
track::TrackDescription* ProbeTensorBatchTest::desc_ = nullptr;

TEST_F(ProbeTensorBatchTest, BlocksEqualTheRowsSampleBySample) {
    const track::ReducedModel& m = *model_;
    const int nd = m.dynamicCount;
    ProbeTensorBatch batch(m, nd);
    ASSERT_TRUE(batch.hasTensors());
    // The two probes inside a layer by compliance, the two on interfaces by their rows.
    EXPECT_EQ(batch.probesByCompliance(), 2);

    std::mt19937 gen(3);
    std::normal_distribution<double> n(0.0, 1.0);
    const Eigen::Index nf = m.quasiStaticProbeStress.cols();
    // 150 samples: more than the buffer's first capacity (64), so it grows once.
    const int samples = 150;
    std::vector<Eigen::VectorXd> q(samples), f(samples);
    for (int k = 0; k < samples; ++k) {
        q[k] = Eigen::VectorXd::NullaryExpr(nd, [&] { return 1e-4 * n(gen); });
        f[k] = Eigen::VectorXd::NullaryExpr(nf, [&] { return 1e5 * n(gen); });
        batch.add(q[k], f[k]);
    }
    EXPECT_EQ(batch.pending(), samples);
    Eigen::MatrixXd stress, strain;
    batch.complete(stress, strain);
    EXPECT_EQ(batch.pending(), 0);
    ASSERT_EQ(stress.cols(), samples);
    for (int k = 0; k < samples; ++k) {
        const Eigen::VectorXd s =
            m.probeStressRows.leftCols(nd) * q[k] + m.quasiStaticProbeStress * f[k];
        const Eigen::VectorXd e =
            m.probeStrainRows.leftCols(nd) * q[k] + m.quasiStaticProbeStrain * f[k];
        // Both sides are sums of ~10³ products of O(1)-conditioned rows: agreement to 1e-10
        // relative is round-off; the compliance's own least-squares residual is below 1e-9
        // (probe_tensor_batch.cpp), so a wrong compliance or a column out of order shows as O(1).
        EXPECT_LT((stress.col(k) - s).norm(), 1e-10 * s.norm()) << "sample " << k;
        EXPECT_LT((strain.col(k) - e).norm(), 1e-9 * e.norm()) << "sample " << k;
    }
}

TEST_F(ProbeTensorBatchTest, ComplianceInsideALayerIsTheLayersIsotropicCompliance) {
    // Probe "in1" lies in the bedding surface layer: ε = C σ with Hooke's law for E, ν
    // (engineering shear, γ = 2(1+ν)/E τ).
    const double E = desc_->layers.at(1).material.youngsModulus,
                 nu = desc_->layers.at(1).material.poissonRatio;
    const track::ReducedModel& m = *model_;
    ProbeTensorBatch batch(m, m.dynamicCount);
    Eigen::VectorXd q = Eigen::VectorXd::Zero(m.dynamicCount);
    const Eigen::VectorXd f = Eigen::VectorXd::Constant(m.quasiStaticProbeStress.cols(), 1e5);
    q[0] = 1e-4;
    batch.add(q, f);
    Eigen::MatrixXd stress, strain;
    batch.complete(stress, strain);
    const Eigen::Matrix<double, 6, 1> s = stress.col(0).segment<6>(6);
    const double tr = s[0] + s[1] + s[2];
    Eigen::Matrix<double, 6, 1> hooke;
    for (int i = 0; i < 3; ++i) hooke[i] = ((1 + nu) * s[i] - nu * tr) / E;
    for (int i = 3; i < 6; ++i) hooke[i] = 2 * (1 + nu) * s[i] / E;
    // Double round-off over the reduction's products: 1e-9 of the strain's size.
    EXPECT_LT((strain.col(0).segment<6>(6) - hooke).norm(), 1e-9 * hooke.norm());
}

} // namespace
} // namespace trackbed::track_subgrade
