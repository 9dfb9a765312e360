#pragma once
// Independent jobs 0..n-1 (the rope planners' restarts and seedings) spread
// over a few worker threads, lowest index first; each job learns its
// worker's number so it can use that worker's scratch state.

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <thread>
#include <vector>

namespace covernet::core {

// threads workers (0: one per core), never more than there are jobs, at least one.
inline unsigned worker_count(unsigned threads, std::size_t jobs) {
  const unsigned workers = threads != 0 ? threads : std::max(1u, std::thread::hardware_concurrency());
  return static_cast<unsigned>(std::max<std::size_t>(1, std::min<std::size_t>(workers, jobs)));
}

// Runs job(worker, i) for i in [0, jobs) on `workers` threads (worker 0 is the caller's).
template <class Job>
void parallel_jobs(unsigned workers, std::size_t jobs, const Job& job) {
  std::atomic<std::size_t> next{0};
  const auto work = [&](unsigned worker) {
    for (std::size_t i = next++; i < jobs; i = next++) job(worker, i);
  };
  std::vector<std::thread> pool;
  for (unsigned w = 1; w < workers; ++w) pool.emplace_back(work, w);
  work(0);
  for (auto& t : pool) t.join();
}

}  // namespace covernet::core
