#include <papilio/core/parallel.hpp>

#include <algorithm>
#include <atomic>
#include <thread>
#include <vector>

namespace papilio {

namespace {
// Set on the workers of a parallel_for: a nested one runs its jobs on the calling worker instead
// of multiplying threads (the benchmark runs fills in parallel, each fill would start its own).
thread_local bool t_in_worker = false;
thread_local std::size_t t_thread_limit = 0;  // ThreadLimit in force on this thread, 0 = none
}  // namespace

std::size_t thread_count(std::size_t requested) {
  const std::size_t n = requested > 0 ? requested : std::max<std::size_t>(1, std::thread::hardware_concurrency());
  return t_thread_limit > 0 ? std::min(n, t_thread_limit) : n;
}

ThreadLimit::ThreadLimit(std::size_t max_threads) : m_outer(t_thread_limit) { t_thread_limit = max_threads; }
ThreadLimit::~ThreadLimit() { t_thread_limit = m_outer; }

void parallel_for(std::size_t n_jobs, std::size_t n_threads, const std::function<void(std::size_t)>& job) {
  n_threads = t_in_worker ? 1 : std::min(thread_count(n_threads), n_jobs);
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    const bool was = t_in_worker;
    t_in_worker = true;
    for (std::size_t i = next++; i < n_jobs; i = next++) job(i);
    t_in_worker = was;
  };
  if (n_threads <= 1) {
    for (std::size_t i = 0; i < n_jobs; ++i) job(i);
    return;
  }
  std::vector<std::thread> threads;
  for (std::size_t t = 1; t < n_threads; ++t) threads.emplace_back(worker);
  worker();
  for (auto& t : threads) t.join();
}

void parallel_blocks(std::size_t n, std::size_t block, const std::function<void(std::size_t, std::size_t)>& block_job) {
  block = std::max<std::size_t>(1, block);
  parallel_for((n + block - 1) / block, 0,
               [&](std::size_t b) { block_job(b * block, std::min(n, (b + 1) * block)); });
}

}  // namespace papilio
