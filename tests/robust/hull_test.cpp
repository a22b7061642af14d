// Convex hull (Graham scan) and origin tests on hand-made point sets (analytic
// answers) and seeded random sets checked against brute-force invariants.
#include "robust/hull.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <random>

#include "test_util.h"

namespace rgeso::robust {
namespace {

// Seed and count overridable: RGESO_TEST_SEED, RGESO_TEST_COUNT.
using test::test_count;

double cross(cplx a, cplx b, cplx c) {
  const cplx u = b - a, v = c - a;
  return u.real() * v.imag() - u.imag() * v.real();
}

bool has_vertex(const Hull& h, cplx p) {
  for (const cplx& v : h.vertices)
    if (std::abs(v - p) < 1e-12) return true;
  return false;
}

TEST(ConvexHull, SquareWithInteriorAndEdgePoints) {
  // Corners of [0,2]^2, edge midpoints (collinear) and interior points: the hull is the
  // four corners, counter-clockwise from the lowest-leftmost.
  const std::vector<cplx> pts = {{1, 1}, {2, 2}, {0, 1}, {2, 0}, {1, 0}, {0, 0}, {0.5, 1.5}, {1, 2}, {0, 2}, {2, 1}};
  const Hull h = convex_hull(pts);
  ASSERT_EQ(h.kind, HullKind::polygon);
  ASSERT_EQ(h.vertices.size(), 4u);
  EXPECT_EQ(h.vertices[0], cplx(0, 0));
  EXPECT_EQ(h.vertices[1], cplx(2, 0));
  EXPECT_EQ(h.vertices[2], cplx(2, 2));
  EXPECT_EQ(h.vertices[3], cplx(0, 2));
}

TEST(ConvexHull, DuplicatesAreRemoved) {
  const std::vector<cplx> pts = {{1, 0}, {0, 1}, {1, 0}, {-1, 0}, {0, 1}, {-1, 0}, {1, 0}};
  const Hull h = convex_hull(pts);
  ASSERT_EQ(h.kind, HullKind::polygon);
  EXPECT_EQ(h.vertices.size(), 3u);
  for (cplx p : {cplx(1, 0), cplx(0, 1), cplx(-1, 0)}) EXPECT_TRUE(has_vertex(h, p)) << p;
}

TEST(ConvexHull, SinglePointAndItsDuplicates) {
  const Hull h = convex_hull({{3, -4}, {3, -4}, {3, -4}});
  ASSERT_EQ(h.kind, HullKind::point);
  ASSERT_EQ(h.vertices.size(), 1u);
  const OriginMargin m = origin_margin(h);
  EXPECT_DOUBLE_EQ(m.margin, 5.0);  // |3 - 4j|
  EXPECT_TRUE(excludes_origin(h, 1e-9));
  EXPECT_FALSE(excludes_origin(convex_hull({{0, 0}}), 0.0));
}

TEST(ConvexHull, CollinearPointsGiveASegment) {
  // Points on the line y = x + 1, shuffled: the hull is the segment between the extremes.
  const std::vector<cplx> pts = {{1, 2}, {-3, -2}, {0, 1}, {5, 6}, {2, 3}, {-3, -2}};
  const Hull h = convex_hull(pts);
  ASSERT_EQ(h.kind, HullKind::segment);
  ASSERT_EQ(h.vertices.size(), 2u);
  EXPECT_TRUE(has_vertex(h, {-3, -2}));
  EXPECT_TRUE(has_vertex(h, {5, 6}));
  // Distance of the origin to the line y = x + 1 is 1/sqrt(2) (the foot (-0.5, 0.5) is on the segment).
  EXPECT_NEAR(origin_margin(h).margin, 1.0 / std::sqrt(2.0), 1e-15);
  // A segment through the origin contains it.
  const Hull through = convex_hull({{-1, -1}, {2, 2}, {0.5, 0.5}});
  ASSERT_EQ(through.kind, HullKind::segment);
  EXPECT_NEAR(origin_margin(through).margin, 0.0, 1e-15);
  EXPECT_FALSE(excludes_origin(through, 0.0));
}

TEST(ConvexHull, CollinearOnTheFirstAndLastRayFromThePivot) {
  // The pivot (0,0) has collinear neighbours on its first ray (x axis) and on its last
  // ray (y axis): those middle points must not be vertices.
  const std::vector<cplx> pts = {{0, 0}, {1, 0}, {3, 0}, {2, 0}, {3, 3}, {0, 1}, {0, 3}, {0, 2}};
  const Hull h = convex_hull(pts);
  ASSERT_EQ(h.vertices.size(), 4u);
  for (cplx p : {cplx(0, 0), cplx(3, 0), cplx(3, 3), cplx(0, 3)}) EXPECT_TRUE(has_vertex(h, p)) << p;
}

TEST(OriginMargin, SignedDistanceAnalytic) {
  // Square [-1,1]^2: the origin is inside at distance 1 from the boundary.
  const Hull inside = convex_hull({{-1, -1}, {1, -1}, {1, 1}, {-1, 1}});
  EXPECT_NEAR(origin_margin(inside).margin, -1.0, 1e-15);
  EXPECT_FALSE(excludes_origin(inside, 0.0));
  // Square [1,2] x [-1,1]: outside at distance 1, nearest point (1, 0).
  const Hull outside = convex_hull({{1, -1}, {2, -1}, {2, 1}, {1, 1}});
  const OriginMargin m = origin_margin(outside);
  EXPECT_NEAR(m.margin, 1.0, 1e-15);
  EXPECT_NEAR(std::abs(m.nearest - cplx(1, 0)), 0.0, 1e-15);
  EXPECT_TRUE(excludes_origin(outside, 0.5));
  EXPECT_FALSE(excludes_origin(outside, 1.0));  // margin must exceed the tolerance
  // Triangle (3,4), (3,-4), (10,0): nearest point (3,0) on the left edge, distance 3.
  EXPECT_NEAR(origin_margin(convex_hull({{3, 4}, {3, -4}, {10, 0}})).margin, 3.0, 1e-14);
}

TEST(OriginMargin, OriginOnAnEdgeOrAVertex) {
  // The origin on the edge from (-1,0) to (1,0) of a triangle, and at a vertex.
  const Hull edge = convex_hull({{-1, 0}, {1, 0}, {0, 1}});
  EXPECT_NEAR(origin_margin(edge).margin, 0.0, 1e-15);
  EXPECT_FALSE(excludes_origin(edge, 0.0));
  const Hull vertex = convex_hull({{0, 0}, {1, 0}, {0, 1}});
  EXPECT_NEAR(origin_margin(vertex).margin, 0.0, 1e-15);
  EXPECT_FALSE(excludes_origin(vertex, 0.0));
  // The angular-gap criterion agrees: exactly pi on an edge.
  EXPECT_NEAR(largest_angular_gap({{-1, 0}, {1, 0}, {0, 1}}), M_PI, 1e-15);
}

TEST(ConvexHull, RejectsNonFinitePoints) {
  EXPECT_THROW(convex_hull({{1, 0}, {NAN, 0}}), std::invalid_argument);
}

// Invariants on seeded random point sets: the hull is convex and counter-clockwise,
// its vertices are input points, every input point is inside or on it, and the sign
// of the origin margin agrees with the angular-gap criterion (gap > pi <=> outside).
TEST(ConvexHull, RandomSetsSatisfyInvariants) {
  const std::uint64_t seed = test::test_seed(20240501);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_int_distribution<int> npts(1, 40);
  const int count = test_count(2000);
  for (int t = 0; t < count; ++t) {
    const int n = npts(rng);
    const cplx shift(u(rng) * 1.5, u(rng) * 1.5);
    std::vector<cplx> pts;
    for (int i = 0; i < n; ++i) {
      // Some sets on a lattice (collinear and duplicate points), others in general position.
      if (t % 3 == 0) pts.push_back(shift + cplx(std::round(u(rng) * 3) / 3, std::round(u(rng) * 3) / 3));
      else pts.push_back(shift + cplx(u(rng), u(rng)));
    }
    const Hull h = convex_hull(pts);
    const auto& v = h.vertices;
    const std::string where = "seed " + std::to_string(seed) + " case " + std::to_string(t);
    for (const cplx& p : v) {
      bool found = false;
      for (const cplx& q : pts) found = found || q == p;
      ASSERT_TRUE(found) << where;
    }
    if (v.size() >= 3) {
      for (std::size_t i = 0; i < v.size(); ++i)
        ASSERT_GT(cross(v[i], v[(i + 1) % v.size()], v[(i + 2) % v.size()]), 0.0) << where << ": not strictly convex";
      for (const cplx& p : pts)
        for (std::size_t i = 0; i < v.size(); ++i)
          ASSERT_GE(cross(v[i], v[(i + 1) % v.size()], p), -1e-12) << where << ": point outside the hull";
    }
    const double m = origin_margin(h).margin;
    const double gap = largest_angular_gap(pts);
    if (std::abs(m) > 1e-9 && std::abs(gap - M_PI) > 1e-9) {
      ASSERT_EQ(m > 0.0, gap > M_PI) << where << " margin " << m << " gap " << gap;
    }
    // Brute force: the distance to the hull is at most the distance to every input point.
    if (m > 0) {
      for (const cplx& p : pts) ASSERT_LE(m, std::abs(p) + 1e-12) << where;
    }
  }
}

}  // namespace
}  // namespace rgeso::robust
