#include "framework/run/single_blas_thread.h"

#include <dlfcn.h>

#include <mutex>

namespace trackbed {

namespace {

// OpenBLAS's own entry points (openblas_config.h); absent from other BLAS libraries.
using GetThreads = int (*)();
using SetThreads = void (*)(int);

struct OpenBlas {
    GetThreads get = reinterpret_cast<GetThreads>(dlsym(RTLD_DEFAULT, "openblas_get_num_threads"));
    SetThreads set = reinterpret_cast<SetThreads>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"));
    bool found() const { return get != nullptr && set != nullptr; }
};

const OpenBlas& openBlas() {
    static const OpenBlas blas;
    return blas;
}

std::mutex guardMutex;
int guards = 0;
int savedThreads = 0;

} // namespace

SingleBlasThread::SingleBlasThread() {
    const OpenBlas& blas = openBlas();
    const std::lock_guard<std::mutex> lock(guardMutex);
    if (guards++ == 0 && blas.found()) {
        savedThreads = blas.get();
        if (savedThreads != 1) blas.set(1);
    }
}

SingleBlasThread::~SingleBlasThread() {
    const OpenBlas& blas = openBlas();
    const std::lock_guard<std::mutex> lock(guardMutex);
    if (--guards == 0 && blas.found() && savedThreads > 1) blas.set(savedThreads);
}

} // namespace trackbed
