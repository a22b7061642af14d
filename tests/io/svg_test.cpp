// The SVG writer and the plots built on it: escaping, the data -> pixel map of a panel
// (affine in log10 w and in dB, the oracle for the Bode points), non-finite points left
// out, and the value-set and ANF plots drawing what they are given.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "io/plots.h"
#include "io/svg.h"
#include "test_util.h"

namespace rgeso::io {
namespace {

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

// The (x, y) pixel pairs of the k-th <polyline> of an SVG.
std::vector<std::pair<double, double>> polyline_points(const std::string& svg, std::size_t k) {
  std::size_t at = 0;
  for (std::size_t i = 0; i <= k; ++i) at = svg.find("<polyline", i ? at + 1 : 0);
  const std::size_t b = svg.find("points='", at) + 8, e = svg.find('\'', b);
  std::istringstream in(svg.substr(b, e - b));
  std::vector<std::pair<double, double>> pts;
  double x, y;
  char comma;
  while (in >> x >> comma >> y) pts.push_back({x, y});
  return pts;
}

TEST(Svg, EscapesText) {
  EXPECT_EQ(svg::escape("a<b & c>'d\""), "a&lt;b &amp; c&gt;&#39;d&quot;");
  svg::Document d(100, 50, "G<1> & L");
  const std::string s = d.finish();
  EXPECT_NE(s.find("G&lt;1&gt; &amp; L"), std::string::npos) << s;
  EXPECT_EQ(s.rfind("</svg>\n"), s.size() - 7);
}

TEST(Svg, PanelMapsLinearAndLogAxes) {
  const svg::Panel lin{100, 50, 400, 200, -1.0, 3.0, 10.0, 20.0, false};
  EXPECT_DOUBLE_EQ(lin.x(-1.0), 100.0);
  EXPECT_DOUBLE_EQ(lin.x(1.0), 300.0);
  EXPECT_DOUBLE_EQ(lin.y(10.0), 250.0);  // y grows upwards
  EXPECT_DOUBLE_EQ(lin.y(20.0), 50.0);
  const svg::Panel log{0, 0, 300, 100, 10.0, 1e4, 0.0, 1.0, true};
  EXPECT_TRUE(test::Close(log.x(100.0), 100.0, 1e-12));
  EXPECT_TRUE(test::Close(log.x(std::sqrt(10.0) * 1e3), 250.0, 1e-12));
}

TEST(Svg, BodePointsAreAffineInLogFrequencyAndDecibels) {
  // G(s) = 1/(s + 1): |G| = 1/sqrt(1 + w^2), phase -atan(w); 1e-2 .. 1e2 rad/s.
  BodeSeries s{"G", {}, {}};
  for (int i = 0; i <= 40; ++i) {
    const double w = std::pow(10.0, -2.0 + 0.1 * i);
    s.w.push_back(w);
    s.g.push_back(1.0 / cplx(1.0, w));
  }
  const std::string svg = svg_bode("first order", {s});
  const auto mag = polyline_points(svg, 0), ph = polyline_points(svg, 1);
  ASSERT_EQ(mag.size(), s.w.size());
  ASSERT_EQ(ph.size(), s.w.size());
  const std::size_t a = 0, b = 40;
  const double db_a = -10 * std::log10(1 + s.w[a] * s.w[a]), db_b = -10 * std::log10(1 + s.w[b] * s.w[b]);
  const double ph_a = -std::atan(s.w[a]) * 180 / M_PI, ph_b = -std::atan(s.w[b]) * 180 / M_PI;
  for (std::size_t i = 0; i < s.w.size(); ++i) {
    const double t = (std::log10(s.w[i]) - std::log10(s.w[a])) / (std::log10(s.w[b]) - std::log10(s.w[a]));
    EXPECT_NEAR(mag[i].first, mag[a].first + t * (mag[b].first - mag[a].first), 0.011) << i;
    EXPECT_NEAR(ph[i].first, mag[i].first, 1e-9) << i;  // both panels share the frequency axis
    const double db = -10 * std::log10(1 + s.w[i] * s.w[i]);
    EXPECT_NEAR(mag[i].second, mag[a].second + (db - db_a) / (db_b - db_a) * (mag[b].second - mag[a].second), 0.011) << i;
    const double deg = -std::atan(s.w[i]) * 180 / M_PI;
    EXPECT_NEAR(ph[i].second, ph[a].second + (deg - ph_a) / (ph_b - ph_a) * (ph[b].second - ph[a].second), 0.011) << i;
  }
  EXPECT_GT(mag[b].second, mag[a].second);  // -40 dB is lower on the page (larger pixel y) than 0 dB
}

TEST(Svg, NonFinitePointsAreLeftOutAndLimitsDrawn) {
  BodeSeries s{"notch", {1.0, 10.0, 100.0}, {cplx(1.0, 0.0), cplx(0.0, 0.0), cplx(0.1, 0.0)}};  // |G| = 0: -inf dB
  const std::string svg = svg_bode("notch", {s}, {{"S", 10.0, 10.0, -100.0}, {"M", 1.0, 100.0, -40.0}});
  EXPECT_EQ(polyline_points(svg, 0).size(), 2u);
  EXPECT_EQ(count(svg, "<path d='M"), 1u);              // the S marker
  EXPECT_EQ(count(svg, "stroke-dasharray='5,3'"), 1u);  // the M line
  EXPECT_NE(svg.find("spec limits"), std::string::npos);
}

TEST(Plots, ValueSetsDrawEveryHullAndZoomOnTheCriticalOnes) {
  // Squares of half-size 1 about 2 + 0j at 100 frequencies from 10 to 1000 rad/s; the
  // critical frequency 100 rad/s: the zoom draws those within 3 % of it.
  std::vector<robust::ValueSetSample> samples;
  int near = 0;
  for (int i = 0; i < 100; ++i) {
    robust::ValueSetSample v;
    v.v = 10.0 * std::pow(100.0, i / 99.0);
    v.hull.vertices = {{1, -1}, {3, -1}, {3, 1}, {1, 1}};
    v.margin = 1.0;
    samples.push_back(v);
    near += std::abs(v.v / 100.0 - 1.0) <= 0.03;
  }
  ASSERT_GT(near, 0);
  const std::string svg = value_set_svg(samples, 100.0, "VCM <paper> & co");
  EXPECT_EQ(count(svg, "<polygon"), 100u + static_cast<std::size_t>(near));
  EXPECT_NE(svg.find("VCM &lt;paper&gt; &amp; co"), std::string::npos);
  EXPECT_EQ(count(svg, "<clipPath"), 2u);
  EXPECT_EQ(count(svg, "<g clip-path"), count(svg, "</g>"));
  EXPECT_NE(svg.find("zoom: origin near 100 rad/s"), std::string::npos);
  // No samples: an empty but complete document.
  const std::string empty = value_set_svg({}, 100.0, "none");
  EXPECT_EQ(count(empty, "<polygon"), 0u);
  EXPECT_NE(empty.find("</svg>"), std::string::npos);
}

TEST(Plots, AnfTraceHasEstimateAndTruthPerFrequency) {
  estimation::Trace t{};
  t.method = estimation::Method::rlm;
  t.supervision = true;
  t.snr_db = 20.0;
  for (int k = 0; k < 5; ++k) {
    t.time.push_back(0.1 * k);
    t.estimates.push_back({150.0 + k, 420.0 - k, 600.0});
    t.truth.push_back({200.0, 400.0, 600.0});
  }
  const std::string svg = anf_trace_svg(t);
  EXPECT_EQ(count(svg, "<polyline"), 6u);
  for (const char* label : {"estimate 1", "true 1", "estimate 3", "true 3"}) EXPECT_NE(svg.find(label), std::string::npos);
  EXPECT_EQ(polyline_points(svg, 0).size(), 5u);
  estimation::CampaignResult r;
  r.traces = {t};
  const Files f = anf_trace_plots(r);
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f.begin()->first, "anf_trace_rlm.svg");
}

}  // namespace
}  // namespace rgeso::io
