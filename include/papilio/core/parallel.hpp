#pragma once
// A minimal parallel loop (the tuner, the benchmark, the fill's per-gap cross-check): jobs 0..n_jobs-1 are pulled by
// `n_threads` workers (std::thread) from a shared counter. Jobs must write disjoint results.
#include <cstddef>
#include <functional>

namespace papilio {

// Worker threads to use: `requested`, or the hardware's count when 0 (at least 1); never more
// than the calling thread's ThreadLimit when one is in force.
std::size_t thread_count(std::size_t requested);

// Caps the threads every parallel loop started from this thread may use (0 = no cap), until
// destroyed: a caller that runs several captures side by side (Python threads, a batch) keeps
// each one's loops from multiplying threads. Nested limits restore the outer one.
class ThreadLimit {
 public:
  explicit ThreadLimit(std::size_t max_threads);
  ~ThreadLimit();
  ThreadLimit(const ThreadLimit&) = delete;
  ThreadLimit& operator=(const ThreadLimit&) = delete;

 private:
  std::size_t m_outer;
};

// Runs job(i) for every i in [0, n_jobs); returns when all are done. Exceptions in a job terminate.
// Called from inside a job, it runs serially on that worker (no nested thread explosion).
void parallel_for(std::size_t n_jobs, std::size_t n_threads, const std::function<void(std::size_t)>& job);

// Frames per block of a per-frame loop: large enough that a block costs far more than handing it
// to a thread, small enough that two cores share a 1M-frame capture evenly.
inline constexpr std::size_t k_frames_per_block = 65536;

// parallel_for over [0, n) cut into blocks of `block` items (the last may be shorter):
// block_job(first, end) for each, on every core. For per-frame loops whose iterations are
// independent; a single block runs inline (parallel_for starts no thread for one job).
void parallel_blocks(std::size_t n, std::size_t block, const std::function<void(std::size_t, std::size_t)>& block_job);

}  // namespace papilio
