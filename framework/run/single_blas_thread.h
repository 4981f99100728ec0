// SingleBlasThread: while one exists, the BLAS (if it is OpenBLAS, found in the running
// process) computes on the calling thread only.
//
// A case's integration calls the BLAS on small products (the probe tensors of a block of
// samples): OpenBLAS's worker threads would then spin between calls, on the cores the other
// cases of a sweep (--jobs) or the other ranks of an MPI job are using, and the thread count
// would decide the products' round-off. The parallelism of a sweep is across cases; inside
// one case the BLAS runs on its own thread. The model's reduction (before any case runs) keeps
// the BLAS's own thread count. Nested and concurrent guards share one count: the first sets one
// thread, the last restores the count found.
#pragma once

namespace trackbed {

class SingleBlasThread {
public:
    SingleBlasThread();
    ~SingleBlasThread();
    SingleBlasThread(const SingleBlasThread&) = delete;
    SingleBlasThread& operator=(const SingleBlasThread&) = delete;
};

} // namespace trackbed
