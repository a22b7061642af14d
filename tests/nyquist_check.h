// The checks of a Nyquist plot written by io::svg_nyquist (nyquist.svg of margins, tune,
// compare; nyquist_sampled.svg of export), for the io and cli tests: the marks read back
// from their SVG groups (svg_marks.h) against the report's modulus margin and disk
// margin and against the plot's own curve data. Needs GoogleTest.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <sstream>
#include <string>
#include <vector>

#include "svg_marks.h"
#include "test_util.h"

namespace rgeso::test {

// The "re,im re,im ..." of a data-points attribute.
inline std::vector<std::complex<double>> svg_complex_points(const std::string& data) {
  std::vector<std::complex<double>> out;
  std::istringstream in(data);
  std::string tok;
  while (in >> tok) {
    const std::size_t c = tok.find(',');
    out.push_back({std::stod(tok.substr(0, c)), std::stod(tok.substr(c + 1))});
  }
  return out;
}

inline double svg_number(const SvgGroup& g, const std::string& key) {
  EXPECT_TRUE(g.data.count(key)) << "data-" << key << " missing";
  return g.data.count(key) ? std::stod(g.data.at(key)) : NAN;
}

// The marks of `svg` against the report's modulus margin (min |1 + L|) and, when
// `alpha` is given (> 0), its disk margin; otherwise the plot's own data-alpha is checked
// against the curve only. Oracles: the curve's points (the distance from -1 of every
// one, the touch of the disk), and the exclusion disk computed here from alpha as the
// Apollonius circle |1 - L| = (2 / alpha) |1 + L| (its points on the real axis
// (alpha + 2)/(alpha - 2) and (alpha - 2)/(alpha + 2)), not from the writer's formula.
inline void expect_nyquist_marks(const std::string& svg, double modulus_margin, double alpha = -1.0) {
  const std::complex<double> minus_one(-1.0, 0.0);
  const auto critical = svg_groups(svg, "critical-point");
  ASSERT_EQ(critical.size(), 1u);
  EXPECT_EQ(critical[0].data.at("re"), "-1");
  EXPECT_EQ(critical[0].data.at("im"), "0");
  const auto curves = svg_groups(svg, "nyquist-curve");
  ASSERT_EQ(curves.size(), 1u);
  const auto pts = svg_complex_points(curves[0].data.at("points"));
  ASSERT_GT(pts.size(), 100u);
  ASSERT_LE(pts.size(), 3000u);
  // The closest point: at the reported distance from -1, which is the modulus margin.
  const auto closest = svg_groups(svg, "closest-point");
  ASSERT_EQ(closest.size(), 1u);
  const std::complex<double> c(svg_number(closest[0], "re"), svg_number(closest[0], "im"));
  EXPECT_TRUE(Close(svg_number(closest[0], "distance"), modulus_margin, 1e-6));
  EXPECT_TRUE(Close(std::abs(c - minus_one), modulus_margin, 1e-6));  // 1/|S| and |1 + L|: rounding
  // No point of the curve is nearer -1 (written with 12 digits: 1e-9 relative), and the
  // nearest one is the marked point (it is among the curve's frequencies).
  double nearest = INFINITY;
  for (const auto& p : pts) nearest = std::min(nearest, std::abs(p - minus_one));
  EXPECT_GE(nearest, modulus_margin * (1.0 - 1e-9));
  EXPECT_TRUE(Close(nearest, modulus_margin, 1e-6));
  const auto circle = svg_groups(svg, "modulus-margin-circle");
  ASSERT_EQ(circle.size(), 1u);
  EXPECT_TRUE(Close(svg_number(circle[0], "radius"), modulus_margin, 1e-11));  // 12 digits
  EXPECT_EQ(svg_number(circle[0], "centre-re"), -1.0);
  EXPECT_EQ(svg_number(circle[0], "centre-im"), 0.0);
  // The disk margin's exclusion disk.
  const auto disk = svg_groups(svg, "disk-margin");
  ASSERT_EQ(disk.size(), 1u);
  const double a = svg_number(disk[0], "alpha");
  if (alpha > 0) {
    EXPECT_TRUE(Close(a, alpha, 1e-11));
  }
  ASSERT_GT(a, 0.0);
  ASSERT_LT(a, 2.0);  // every loop tested: a disk
  EXPECT_EQ(disk[0].data.at("kind"), "disk");
  const double x1 = (a + 2) / (a - 2), x2 = (a - 2) / (a + 2);
  const double centre = 0.5 * (x1 + x2), radius = 0.5 * std::abs(x1 - x2);
  EXPECT_TRUE(Close(svg_number(disk[0], "centre-re"), centre, 1e-11));
  EXPECT_TRUE(Close(svg_number(disk[0], "radius"), radius, 1e-11));
  EXPECT_EQ(svg_number(disk[0], "centre-im"), 0.0);
  EXPECT_LT(x1, -1.0);  // -1 lies inside the excluded disk
  EXPECT_GT(x2, -1.0);
  // The curve stays out of the disk and touches it (at the disk margin's frequency,
  // one of the curve's frequencies): alpha is 1/max|S - 1/2|, a refined maximum.
  double gap = INFINITY;
  for (const auto& p : pts) gap = std::min(gap, std::abs(p - centre) - radius);
  EXPECT_GE(gap, -1e-9 * radius);
  EXPECT_LE(gap, 1e-6 * radius);
  // The modulus circle lies inside the excluded disk or touches it from inside:
  // min|1 + L| >= alpha / (1 + alpha / 2) (docs/margins.md).
  EXPECT_GE(modulus_margin, a / (1 + a / 2) * (1 - 1e-9));
  const auto boundary = svg_groups(svg, "compression-boundary");
  ASSERT_EQ(boundary.size(), 1u);
  EXPECT_EQ(svg_number(boundary[0], "radius"), 2.0);
}

}  // namespace rgeso::test
