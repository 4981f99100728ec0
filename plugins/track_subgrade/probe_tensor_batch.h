// ProbeTensorBatch: the probe stress and strain tensors of a block of output samples, as one
// matrix product per block instead of two matrix–vector products per sample.
//
// Per sample the tensors are σ = S_d q_d + S_qs f (rows of the reduced model, track/reduced_model.h:
// probeStressRows over the dynamic coordinates q_d plus quasiStaticProbeStress over the rail
// loads f) and likewise ε. With 216 probes and ~1 200 dynamic coordinates each product reads a
// 10 MB matrix per sample; a block of samples reads it once (BLAS dgemm). The strain needs no
// product of its own where a probe's strain rows are its compliance times its stress rows
// (a probe inside one material: ε = D⁻¹ σ at the same point, track/probe_recovery.cpp); the
// 6 × 6 compliance is found from the rows themselves, so that anisotropic or graded
// materials need nothing here. Probes on an interface of two materials (their tensor is the
// mean of both elements' values) keep their strain rows.
//
// Units and signs are the reduced model's: Pa and strain (engineering shear), tensile
// positive; Voigt order xx, yy, zz, yz, xz, xy.
#pragma once

#include "track/reduced_model.h"

#include <Eigen/Dense>

#include <vector>

namespace trackbed::track_subgrade {

class ProbeTensorBatch {
public:
    /// The rows of `model` over its first `dynamicCount` coordinates; an empty batch when the
    /// model has no tensor rows.
    ProbeTensorBatch(const track::ReducedModel& model, int dynamicCount);

    bool hasTensors() const { return stressRows_.rows() > 0; }
    /// Keeps one sample's dynamic coordinates and rail loads (sizes as the model's).
    void add(const Eigen::VectorXd& qd, const Eigen::VectorXd& railLoads);
    int pending() const { return pending_; }
    /// The tensors of the samples added since the last call, one column per sample, oldest
    /// first: stress and strain (6 · probes × pending). Empties the batch.
    void complete(Eigen::MatrixXd& stress, Eigen::MatrixXd& strain);

    /// Probes whose strain comes from their compliance (the rest from their own rows).
    int probesByCompliance() const { return static_cast<int>(compliance_.size()) - int(rowProbes_.size()); }

private:
    Eigen::MatrixXd stressRows_;                   ///< [S_d S_qs]: 6P × (nd + nf)
    Eigen::MatrixXd strainRows_;                   ///< the rows of the probes in rowProbes_
    std::vector<int> rowProbes_;                   ///< probes whose strain has its own rows
    std::vector<Eigen::Matrix<double, 6, 6>> compliance_; ///< per probe (zero for rowProbes_)
    Eigen::MatrixXd inputs_;                       ///< [q_d; f] per sample, (nd + nf) × capacity
    int dynamicCount_ = 0;
    int pending_ = 0;
};

} // namespace trackbed::track_subgrade
