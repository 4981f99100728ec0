#include "framework/cli/mpi_launch.h"

#include <cstdlib>
#include <string>

namespace trackbed::cli {

namespace {

int positiveFromEnvironment(const char* name) {
    const char* v = std::getenv(name);
    if (v == nullptr) return 0;
    char* end = nullptr;
    const long n = std::strtol(v, &end, 10);
    return (end != v && n > 0 && n < 1'000'000) ? static_cast<int>(n) : 0;
}

} // namespace

int launchedProcessCount() {
    // Open MPI's mpirun; MPICH's and Slurm's PMI; srun's own count (with PMIx it is the job's).
    for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_SIZE"}) {
        if (const int n = positiveFromEnvironment(name)) return n;
    }
    if (std::getenv("PMIX_RANK") != nullptr) {
        if (const int n = positiveFromEnvironment("SLURM_NTASKS")) return n;
    }
    return 1;
}

bool launchedByMpi() {
    for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMI_RANK", "PMIX_RANK"}) {
        if (std::getenv(name) != nullptr) return true;
    }
    return false;
}

} // namespace trackbed::cli
