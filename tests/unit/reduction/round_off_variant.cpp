#include "round_off_variant.h"

#include <dlfcn.h>

#include <algorithm>
#include <numeric>
#include <random>
#include <vector>

namespace trackbed::track::testing {

FullModel renumberedModel(const FullModel& full, unsigned seed) {
    std::vector<int> to(static_cast<size_t>(full.dofCount));
    std::iota(to.begin(), to.end(), 0);
    std::mt19937 rng(seed);
    std::shuffle(to.begin(), to.end(), rng);
    Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> P(full.dofCount);
    for (int i = 0; i < full.dofCount; ++i) P.indices()[i] = to[static_cast<size_t>(i)];
    FullModel out = full;
    // DOF i becomes DOF to[i]: A ↦ P A Pᵀ for the square matrices, S ↦ S Pᵀ for recovery rows.
    out.stiffness = P * full.stiffness * P.transpose();
    out.mass = P * full.mass * P.transpose();
    out.extraDamping = P * full.extraDamping * P.transpose();
    out.probeStressZZ = full.probeStressZZ * P.transpose();
    out.probeStress = full.probeStress * P.transpose();
    out.probeStrain = full.probeStrain * P.transpose();
    out.probeDisplacement = full.probeDisplacement * P.transpose();
    for (auto& rail : out.rails)
        for (std::vector<int>* dofs : {&rail.uz, &rail.thetaY, &rail.uy, &rail.thetaZ})
            for (int& d : *dofs)
                if (d >= 0) d = to[static_cast<size_t>(d)];
    return out;
}

namespace {
// OpenBLAS's own entry points, looked up in the running process (CHOLMOD links the BLAS).
template <typename F>
F openBlasFunction(const char* name) {
    return reinterpret_cast<F>(dlsym(RTLD_DEFAULT, name));
}
} // namespace

int openBlasThreads() {
    const auto get = openBlasFunction<int (*)()>("openblas_get_num_threads");
    return get ? get() : 0;
}

void setOpenBlasThreads(int threads) {
    const auto set = openBlasFunction<void (*)(int)>("openblas_set_num_threads");
    if (set) set(threads);
}

} // namespace trackbed::track::testing
