#pragma once
// A minimal parallel loop for the tuner and the benchmark: jobs 0..n_jobs-1 are pulled by
// `n_threads` workers (std::thread) from a shared counter. Jobs must write disjoint results.
#include <cstddef>
#include <functional>

namespace papilio::tune {

// Worker threads to use: `requested`, or the hardware's count when 0 (at least 1).
std::size_t thread_count(std::size_t requested);

// Runs job(i) for every i in [0, n_jobs); returns when all are done. Exceptions in a job terminate.
void parallel_for(std::size_t n_jobs, std::size_t n_threads, const std::function<void(std::size_t)>& job);

}  // namespace papilio::tune
