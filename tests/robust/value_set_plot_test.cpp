// value_set_plot_frequencies: log-spaced over the certified span (clipped to [1, 1e5]
// rad/s), plus 21 frequencies within +-3 % of the critical one; sorted, unique.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "robust/value_set_plot.h"
#include "test_util.h"

namespace rgeso::robust {
namespace {

TEST(ValueSetPlot, SpanAndClusterAroundTheCriticalFrequency) {
  RobustResult r;
  r.coverage.low_end = 10.0;
  r.coverage.high_start = 1e4;
  r.critical_frequency = 406.0;
  const std::vector<double> v = value_set_plot_frequencies(r, 31);  // 10 per decade
  EXPECT_TRUE(std::is_sorted(v.begin(), v.end()));
  EXPECT_EQ(std::adjacent_find(v.begin(), v.end()), v.end());
  EXPECT_EQ(v.front(), 10.0);
  EXPECT_EQ(v.back(), 1e4);
  EXPECT_EQ(v.size(), 31u + 21u);  // no log point falls on the cluster
  int near = 0;
  for (double x : v)
    if (std::abs(x / 406.0 - 1.0) <= 0.03 + 1e-12) ++near;
  EXPECT_EQ(near, 21 + 1);  // the cluster and the log point 10^2.6 = 398.1 (1.9 % below)
  EXPECT_TRUE(std::binary_search(v.begin(), v.end(), 406.0));
}

TEST(ValueSetPlot, ClippedSpanAndFallback) {
  RobustResult r;
  r.coverage.low_end = 0.0;          // below 1 rad/s: starts at 1
  r.coverage.high_start = INFINITY;  // above 1e5 rad/s: ends at 1e5
  r.critical_frequency = NAN;        // no cluster
  std::vector<double> v = value_set_plot_frequencies(r, 6);
  ASSERT_EQ(v.size(), 6u);
  EXPECT_EQ(v.front(), 1.0);
  EXPECT_EQ(v.back(), 1e5);
  for (std::size_t i = 1; i < v.size(); ++i) EXPECT_TRUE(test::Close(v[i] / v[i - 1], 10.0, 1e-13));
  r.coverage.low_end = 500.0;  // empty span: [1, 1e4]
  r.coverage.high_start = 400.0;
  v = value_set_plot_frequencies(r, 5);
  ASSERT_EQ(v.size(), 5u);
  EXPECT_EQ(v.front(), 1.0);
  EXPECT_EQ(v.back(), 1e4);
}

}  // namespace
}  // namespace rgeso::robust
