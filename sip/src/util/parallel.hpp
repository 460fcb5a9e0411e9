// A parallel loop over independent items (private to sip): intervals, grid instants.
#pragma once

#include <functional>

namespace sipline::sip::detail {

// Runs f(i) for i in [0, count) on `threads` threads (0: hardware concurrency). Each i runs once;
// the first exception thrown by any f(i) is rethrown after every thread has joined.
void parallelFor(int count, int threads, const std::function<void(int)>& f);

// The thread count `threads` stands for (0: hardware concurrency, at least 1).
int resolveThreads(int threads);

}  // namespace sipline::sip::detail
