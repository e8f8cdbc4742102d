#include <papilio/tune/parallel.hpp>

#include <algorithm>
#include <atomic>
#include <thread>
#include <vector>

namespace papilio::tune {

std::size_t thread_count(std::size_t requested) {
  if (requested > 0) return requested;
  return std::max<std::size_t>(1, std::thread::hardware_concurrency());
}

void parallel_for(std::size_t n_jobs, std::size_t n_threads, const std::function<void(std::size_t)>& job) {
  n_threads = std::min(thread_count(n_threads), n_jobs);
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    for (std::size_t i = next++; i < n_jobs; i = next++) job(i);
  };
  if (n_threads <= 1) return worker();
  std::vector<std::thread> threads;
  for (std::size_t t = 1; t < n_threads; ++t) threads.emplace_back(worker);
  worker();
  for (auto& t : threads) t.join();
}

}  // namespace papilio::tune
