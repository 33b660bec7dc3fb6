#pragma once
// The loops of World::step on the threads, or as plain loops. An OpenMP region whose `if` is
// false still enters libgomp (a team of one, a futex wake at its end) and runs an outlined body
// that reads every array through a shared struct: about 5 % of a one-thread step. So the serial
// case never enters a region, and runs a copy of the body: the region takes the original's
// address, after which any store might change it and its captures would be reloaded each pass.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <omp.h>

namespace oh {

/// body(i) for i in [0, n): on `threads` threads in static chunks when `parallel`.
template <class Body>
inline void parallelFor(int64_t n, int threads, bool parallel, Body&& body)
{
    if (!parallel) {
        auto serial = body;
        for (int64_t i = 0; i < n; ++i) serial(i);
        return;
    }
#pragma omp parallel num_threads(threads)
    {
        auto local = body;  // each thread's own copy, for the same reason; the region's end is the barrier
#pragma omp for schedule(static) nowait
        for (int64_t i = 0; i < n; ++i) local(i);
    }
}

/// body(s) for s in [0, slices): slice s on thread s when `parallel` (a team smaller than asked
/// for takes the rest in turn), else one after the other.
template <class Body>
inline void parallelSlices(int slices, bool parallel, Body&& body)
{
    if (!parallel) {
        for (size_t s = 0; s < size_t(slices); ++s) body(s);
        return;
    }
#pragma omp parallel num_threads(slices)
    for (size_t s = size_t(omp_get_thread_num()); s < size_t(slices); s += size_t(omp_get_num_threads())) body(s);
}

/// first(s) for every slice s in [0, slices), then, once all are done, second(s) for each: as
/// parallelSlices, in one region with a barrier between (a second region costs a team start and
/// an end barrier more).
template <class First, class Second>
inline void parallelSlicesThen(int slices, bool parallel, First&& first, Second&& second)
{
    if (!parallel) {
        for (size_t s = 0; s < size_t(slices); ++s) first(s);
        for (size_t s = 0; s < size_t(slices); ++s) second(s);
        return;
    }
#pragma omp parallel num_threads(slices)
    {
        const size_t team = size_t(omp_get_num_threads());
        for (size_t s = size_t(omp_get_thread_num()); s < size_t(slices); s += team) first(s);
#pragma omp barrier
        for (size_t s = size_t(omp_get_thread_num()); s < size_t(slices); s += team) second(s);
    }
}

/// As parallelFor, for a body that returns true where it finds something wrong: the smallest
/// such i, or n when there is none (the same with any number of threads).
template <class Body>
inline int64_t parallelFirst(int64_t n, int threads, bool parallel, Body&& body)
{
    int64_t first = n;
    if (!parallel) {
        auto serial = body;
        for (int64_t i = 0; i < n; ++i)
            if (serial(i)) first = std::min(first, i);
        return first;
    }
#pragma omp parallel num_threads(threads) reduction(min : first)
    {
        auto local = body;
#pragma omp for schedule(static) nowait
        for (int64_t i = 0; i < n; ++i)
            if (local(i)) first = std::min(first, i);
    }
    return first;
}

} // namespace oh
