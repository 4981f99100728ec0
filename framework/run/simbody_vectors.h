// Copies between SimTK::Vector (contiguous or not) and plain double arrays: the run loop's
// integrators keep their state arithmetic in contiguous Eigen vectors and move data in and
// out of the SimTK::State once per evaluation.
#pragma once

#include <SimTKcommon.h>

#include <algorithm>

namespace trackbed {

/// out[0 .. v.size()) = v
inline void copyOut(const SimTK::Vector& v, double* out) {
    const int n = v.size();
    if (n == 0) return;
    if (v.hasContiguousData()) {
        const double* p = v.getContiguousScalarData();
        std::copy(p, p + n, out);
    } else {
        for (int i = 0; i < n; ++i) out[i] = v[i];
    }
}

/// v = in[0 .. v.size())
inline void copyIn(const double* in, SimTK::Vector& v) {
    const int n = v.size();
    if (n == 0) return;
    if (v.hasContiguousData()) {
        std::copy(in, in + n, v.updContiguousScalarData());
    } else {
        for (int i = 0; i < n; ++i) v[i] = in[i];
    }
}

} // namespace trackbed
