#pragma once
// Two doubles side by side, by GCC's and Clang's vector extension (SSE2 on x86-64, NEON on
// arm64): the polygon poses and separations read two vertices or faces at a time.
#include <cstdint>
#include <cstring>

namespace oh {

using Double2 = double __attribute__((vector_size(16)));
using UInt2 = uint64_t __attribute__((vector_size(16)));  ///< a Double2's bits, lane by lane

inline Double2 broadcast2(double x) { return Double2{x, x}; }

/// Unaligned: p[0] and p[1].
inline Double2 load2(const double* p)
{
    Double2 v;
    std::memcpy(&v, p, sizeof v);
    return v;
}

inline void store2(double* p, Double2 v) { std::memcpy(p, &v, sizeof v); }

/// Lane by lane: a where a < b, else b (one minpd).
inline Double2 min2(Double2 a, Double2 b) { return a < b ? a : b; }
inline Double2 max2(Double2 a, Double2 b) { return a > b ? a : b; }

} // namespace oh
