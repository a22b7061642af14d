// The fork-join loop shared by estimation and robust (algebra/parallel.h): every item
// once, the lowest failing item's exception, and a thread the system refuses ending in
// InvalidArgument naming the option (issue 27: 40 000 ANF threads ended in
// std::terminate, "terminate called without an active exception").
#include "algebra/parallel.h"

#include <gtest/gtest.h>

#include <atomic>
#include <memory>
#include <stdexcept>
#include <system_error>
#include <thread>
#include <vector>

namespace rgeso {
namespace {

TEST(ParallelFor, EveryItemRunsOnceWhateverTheThreadCount) {
  for (std::size_t threads : {0u, 1u, 2u, 7u, 64u}) {
    std::vector<int> hits(1000, 0);
    parallel_for(hits.size(), threads, "x.threads", [&](std::size_t i) { ++hits[i]; });
    for (std::size_t i = 0; i < hits.size(); ++i) ASSERT_EQ(hits[i], 1) << "item " << i << ", threads " << threads;
  }
}

TEST(ParallelFor, TheLowestFailingItemIsRethrown) {
  // Items 300 and 700 fail; whichever thread meets which first, 300 is reported.
  for (std::size_t threads : {1u, 4u}) {
    try {
      parallel_for(1000, threads, "x.threads", [](std::size_t i) {
        if (i == 300 || i == 700) throw std::runtime_error("item " + std::to_string(i));
      });
      FAIL() << "no exception";
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "item 300");
    }
  }
}

// Starts `allowed` threads, then fails as pthread_create does at the system's limit.
struct RefuseAfter {
  int allowed;
  std::shared_ptr<std::atomic<int>> started = std::make_shared<std::atomic<int>>(0);
  template <class W>
  std::thread operator()(W& work) const {
    if (*started >= allowed) throw std::system_error(std::make_error_code(std::errc::resource_unavailable_try_again));
    ++*started;
    return std::thread(std::ref(work));
  }
};

TEST(ParallelFor, ARefusedThreadIsAnErrorNamingTheOption) {
  const RefuseAfter start{3};
  std::atomic<int> ran{0};
  try {
    parallel_for(100000, 40000, "anf.threads", [&](std::size_t) { ++ran; }, start);
    FAIL() << "no exception";
  } catch (const InvalidArgument& e) {
    EXPECT_EQ(e.field(), "anf.threads");
    EXPECT_NE(e.rule().find("thread 5 of 40000 could not start"), std::string::npos) << e.rule();
  }
  EXPECT_EQ(*start.started, 3);  // those were joined (a joinable std::thread left would terminate)
}

}  // namespace
}  // namespace rgeso
