// The fork-join loop of every area that spreads independent items over threads (the
// Monte Carlo runs of estimation, the intervals and members of robust). Callers make
// results independent of the thread count by writing item i's result into slot i and
// combining in index order.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

#include "algebra/errors.h"

namespace rgeso {

// threads == 0: the cores present (at least 1).
inline std::size_t resolve_threads(std::size_t threads) {
  if (threads > 0) return threads;
  return std::max(1u, std::thread::hardware_concurrency());
}

// How parallel_for starts a worker: a std::thread running `work` (tests substitute one
// that fails).
struct StartThread {
  template <class W>
  std::thread operator()(W& work) const { return std::thread(std::ref(work)); }
};

// fn(i) for every i in [0, n) on up to `threads` threads (the calling one included),
// items handed out in increasing order. The exception of the lowest failing index is
// rethrown once every thread has joined (items above it are no longer started). When the
// system refuses a worker thread (std::system_error from `start`), the workers already
// started are stopped and joined, and InvalidArgument(field, "thread k of N could not
// start ...") names the option that asked for the threads: never std::terminate.
template <class F, class Start = StartThread>
void parallel_for(std::size_t n, std::size_t threads, const std::string& field, F&& fn, Start start = {}) {
  threads = std::min(n, resolve_threads(threads));
  if (threads <= 1) {
    for (std::size_t i = 0; i < n; ++i) fn(i);
    return;
  }
  std::atomic<std::size_t> next{0};
  std::atomic<std::size_t> first_error{n};  // lowest failing index so far
  std::atomic<bool> stop{false};
  std::vector<std::exception_ptr> errors(n);
  auto work = [&] {
    for (std::size_t i = next++; i < n && !stop; i = next++) {
      if (i > first_error) return;
      try {
        fn(i);
      } catch (...) {
        errors[i] = std::current_exception();
        std::size_t e = first_error;
        while (i < e && !first_error.compare_exchange_weak(e, i)) {
        }
      }
    }
  };
  std::vector<std::thread> pool;
  pool.reserve(threads - 1);
  for (std::size_t t = 1; t < threads; ++t) {
    try {
      pool.push_back(start(work));
    } catch (const std::system_error& e) {
      stop = true;
      for (auto& th : pool) th.join();
      throw InvalidArgument(field, "thread " + std::to_string(t + 1) + " of " + std::to_string(threads) +
                                       " could not start (" + e.what() + "): the system allows fewer threads, ask for fewer");
    }
  }
  work();
  for (auto& th : pool) th.join();
  for (auto& e : errors)
    if (e) std::rethrow_exception(e);
}

}  // namespace rgeso
