// A minimal fork-join loop for the robust check: independent work items (frequency
// intervals, member pole computations) on up to J threads. Callers make results
// independent of J by writing item i's result into slot i and combining in index order.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <thread>
#include <vector>

namespace rgeso::robust {

// jobs <= 0: the cores present (at least 1).
inline int resolve_jobs(int jobs) {
  if (jobs > 0) return jobs;
  return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

// fn(i) for every i in [0, n), items handed out in increasing order. The exception of
// the lowest failing index is rethrown once every thread has joined.
template <class F>
void parallel_for(std::size_t n, int jobs, F&& fn) {
  const std::size_t threads = std::min<std::size_t>(n, static_cast<std::size_t>(resolve_jobs(jobs)));
  if (threads <= 1) {
    for (std::size_t i = 0; i < n; ++i) fn(i);
    return;
  }
  std::atomic<std::size_t> next{0};
  std::vector<std::exception_ptr> errors(n);
  auto work = [&] {
    for (std::size_t i = next++; i < n; i = next++) {
      try {
        fn(i);
      } catch (...) {
        errors[i] = std::current_exception();
      }
    }
  };
  std::vector<std::thread> pool;
  for (std::size_t t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  for (auto& e : errors)
    if (e) std::rethrow_exception(e);
}

}  // namespace rgeso::robust
