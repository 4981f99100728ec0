// Two builds of one reduced model that differ only in round-off, for the reproducibility tests
// (docs/reduction.md, "Reproducibility"):
// - renumberedModel: the same FullModel with its free DOFs in another order. CHOLMOD's
//   fill-reducing ordering, hence the order of every elimination, and the order of every sum
//   in the sparse and dense products change; the model itself does not.
// - the number of threads of the BLAS that CHOLMOD's supernodal factor and solves call (the
//   difference between two machines, or two loads of one): OpenBLAS splits its work by thread.
//
// No coordinates: a relabelling of the FullModel's free DOFs (track/full_model.h).
#pragma once

#include "track/full_model.h"

namespace trackbed::track::testing {

/// `full` with its free DOFs permuted by a random permutation drawn from `seed`: stiffness,
/// mass and extra damping, the probe recovery rows and the rails' DOF tables all follow.
FullModel renumberedModel(const FullModel& full, unsigned seed);

/// The BLAS thread count if the BLAS is OpenBLAS (found at run time), else 0.
int openBlasThreads();
/// Sets OpenBLAS's thread count; does nothing if the BLAS is not OpenBLAS.
void setOpenBlasThreads(int threads);

} // namespace trackbed::track::testing
