// The grid of a gain table: row-major indices (last axis fastest), shards, cells and
// their corners, the multilinear interpolation (exact on multilinear functions, the
// analytic oracle; clamped outside) and the basin-jump rule.
#include <gtest/gtest.h>

#include <set>

#include "algebra/errors.h"
#include "table/grid.h"
#include "test_util.h"

namespace rgeso::table {
namespace {

Grid grid_3x2x4() { return Grid({{1.0, 2.0, 4.0}, {10.0, 20.0}, {-1.0, 0.0, 0.5, 3.0}}); }

TEST(GridIndex, RowMajorLastAxisFastest) {
  const Grid g = grid_3x2x4();
  ASSERT_EQ(g.size(), 24u);
  std::size_t expected = 0;
  // Nested loops with the last axis innermost enumerate the indices in order.
  for (std::size_t a = 0; a < 3; ++a)
    for (std::size_t b = 0; b < 2; ++b)
      for (std::size_t c = 0; c < 4; ++c, ++expected) {
        EXPECT_EQ(g.index({a, b, c}), a * 8 + b * 4 + c);
        EXPECT_EQ(g.index({a, b, c}), expected);
        EXPECT_EQ(g.multi_index(expected), (std::vector<std::size_t>{a, b, c}));
        EXPECT_EQ(g.point(expected), (std::vector<double>{g.axes()[0][a], g.axes()[1][b], g.axes()[2][c]}));
      }
}

TEST(GridIndex, RejectsBadAxes) {
  EXPECT_THROW(Grid({}), InvalidArgument);
  EXPECT_THROW(Grid({{1.0, 2.0}, {}}), InvalidArgument);
  EXPECT_THROW(Grid({{1.0, 1.0}}), InvalidArgument);  // not strictly increasing
  EXPECT_THROW(Grid({{2.0, 1.0}}), InvalidArgument);
}

TEST(Shards, CoverEveryIndexExactlyOnce) {
  for (std::size_t count : {1u, 7u, 24u})
    for (int n = 1; n <= 5; ++n) {
      std::multiset<std::size_t> all;
      for (int k = 1; k <= n; ++k)
        for (std::size_t i : shard_indices(count, k, n)) {
          EXPECT_EQ(i % static_cast<std::size_t>(n), static_cast<std::size_t>(k - 1));
          all.insert(i);
        }
      ASSERT_EQ(all.size(), count);
      for (std::size_t i = 0; i < count; ++i) EXPECT_EQ(all.count(i), 1u);
    }
}

TEST(Shards, ParseAcceptsOnlyKOverN) {
  int k = 0, n = 0;
  parse_shard("3/3", k, n);
  EXPECT_EQ(k, 3);
  EXPECT_EQ(n, 3);
  parse_shard("1/1", k, n);
  EXPECT_EQ(k, 1);
  for (const char* bad : {"0/3", "4/3", "3", "a/3", "1/0", "-1/3", "1/3/4", "", "/3", "1/"}) {
    try {
      parse_shard(bad, k, n);
      ADD_FAILURE() << bad << " accepted";
    } catch (const InvalidArgument& e) {
      EXPECT_EQ(e.field(), "table.shard");
    }
  }
}

TEST(Cells, CornersAndMidpoints) {
  const Grid g = grid_3x2x4();
  const auto cells = g.cells();
  ASSERT_EQ(cells.size(), 2u * 1u * 3u);
  // The cell at (1, 0, 2): corners differ by one breakpoint on each axis.
  const std::vector<std::size_t> cell{1, 0, 2};
  const auto corners = g.corners(cell);
  ASSERT_EQ(corners.size(), 8u);
  std::set<std::size_t> expected;
  for (std::size_t a : {1u, 2u})
    for (std::size_t b : {0u, 1u})
      for (std::size_t c : {2u, 3u}) expected.insert(g.index({a, b, c}));
  EXPECT_EQ(std::set<std::size_t>(corners.begin(), corners.end()), expected);
  EXPECT_EQ(g.midpoint(cell), (std::vector<double>{3.0, 15.0, 1.75}));
  // An axis with one breakpoint is fixed: cells live in the others.
  const Grid h({{5.0}, {0.0, 1.0, 2.0}});
  ASSERT_EQ(h.cells().size(), 2u);
  EXPECT_EQ(h.corners(h.cells()[1]).size(), 2u);
  EXPECT_EQ(h.midpoint(h.cells()[1]), (std::vector<double>{5.0, 1.5}));
  EXPECT_TRUE(Grid(std::vector<std::vector<double>>{{5.0}}).cells().empty());
}

TEST(Interpolation, ExactOnMultilinearFunctionsClampedOutside) {
  const Grid g = grid_3x2x4();
  // f is multilinear (affine in each coordinate): multilinear interpolation reproduces
  // it exactly inside every cell.
  auto f = [](double x, double y, double z) { return 1.5 - 2.0 * x + 0.25 * y + 3.0 * z + 0.5 * x * y - 0.75 * x * y * z; };
  std::vector<double> v(g.size());
  for (std::size_t i = 0; i < g.size(); ++i) {
    const auto p = g.point(i);
    v[i] = f(p[0], p[1], p[2]);
  }
  for (const auto& x : std::vector<std::vector<double>>{{1.3, 12.0, -0.4}, {3.9, 19.0, 2.9}, {2.0, 10.0, 0.0}, {4.0, 20.0, 3.0}})
    EXPECT_TRUE(test::Close(g.interpolate(v, x), f(x[0], x[1], x[2]), 1e-13, 1e-12));
  // Outside: each coordinate clamped to the nearest end breakpoint.
  EXPECT_TRUE(test::Close(g.interpolate(v, {0.0, 25.0, -5.0}), f(1.0, 20.0, -1.0), 1e-13, 1e-12));
  EXPECT_TRUE(test::Close(g.interpolate(v, {9.0, 12.0, 7.0}), f(4.0, 12.0, 3.0), 1e-13, 1e-12));
  // At a cell's midpoint the weights are all 1/2^d: the mean of the corners.
  const std::vector<std::size_t> cell{0, 0, 1};
  double mean = 0.0;
  for (std::size_t i : g.corners(cell)) mean += v[i] / 8.0;
  EXPECT_TRUE(test::Close(g.interpolate(v, g.midpoint(cell)), mean, 1e-14));
}

TEST(BasinJump, RatioOfCornerValues) {
  EXPECT_FALSE(basin_jump({1.0, 9.9, 5.0}, 10.0));
  EXPECT_TRUE(basin_jump({1.0, 10.1}, 10.0));
  EXPECT_TRUE(basin_jump({1e6, 2.0, 1e6, 1e6}, 10.0));
  EXPECT_FALSE(basin_jump({3.0}, 10.0));
}

}  // namespace
}  // namespace rgeso::table
