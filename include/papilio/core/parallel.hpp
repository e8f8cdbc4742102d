#pragma once
// A minimal parallel loop (the tuner, the benchmark, the fill's per-gap cross-check): jobs 0..n_jobs-1 are pulled by
// `n_threads` workers (std::thread) from a shared counter. Jobs must write disjoint results.
#include <cstddef>
#include <functional>

namespace papilio {

// Worker threads to use: `requested`, or the hardware's count when 0 (at least 1).
std::size_t thread_count(std::size_t requested);

// Runs job(i) for every i in [0, n_jobs); returns when all are done. Exceptions in a job terminate.
// Called from inside a job, it runs serially on that worker (no nested thread explosion).
void parallel_for(std::size_t n_jobs, std::size_t n_threads, const std::function<void(std::size_t)>& job);

}  // namespace papilio
