// log_space / log_grid: exact ends, a constant ratio, and the point count of
// "per_decade points per decade".
#include <gtest/gtest.h>

#include <cmath>

#include "lti/log_grid.h"
#include "test_util.h"

namespace rgeso {
namespace {

TEST(LogGrid, EndsAreExactAndTheRatioIsConstant) {
  for (const auto& [lo, hi, n] : {std::tuple{1.0, 1e4, 5}, std::tuple{0.3, 7.0, 13}, std::tuple{2.0, 2.0, 3}}) {
    const std::vector<double> g = log_space(lo, hi, n);
    ASSERT_EQ(g.size(), static_cast<std::size_t>(n));
    EXPECT_EQ(g.front(), lo);
    EXPECT_EQ(g.back(), hi);
    const double ratio = std::pow(hi / lo, 1.0 / (n - 1));
    for (std::size_t i = 1; i < g.size(); ++i) EXPECT_TRUE(test::Close(g[i] / g[i - 1], ratio, 1e-13)) << i;
  }
  // 1 .. 1e4 in 5 points: the decades.
  const std::vector<double> d = log_space(1.0, 1e4, 5);
  for (int i = 0; i < 5; ++i) EXPECT_TRUE(test::Close(d[static_cast<std::size_t>(i)], std::pow(10.0, i), 1e-14));
  EXPECT_EQ(log_space(1.0, 10.0, 1).size(), 2u);  // at least the two ends
}

TEST(LogGrid, PointsPerDecade) {
  // Three decades at 10 per decade: 31 points, each a tenth of a decade apart.
  const std::vector<double> g = log_grid(10.0, 1e4, 10);
  ASSERT_EQ(g.size(), 31u);
  for (std::size_t i = 0; i < g.size(); ++i)
    EXPECT_TRUE(test::Close(g[i], std::pow(10.0, 1.0 + 0.1 * static_cast<double>(i)), 1e-13)) << i;
  // A part of a decade rounds up: 1 .. 2 at 10 per decade is ceil(3.01) + 1 = 5 points.
  EXPECT_EQ(log_grid(1.0, 2.0, 10).size(), 5u);
}

}  // namespace
}  // namespace rgeso
