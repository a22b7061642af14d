// The SVG writer and the plots built on it: escaping, the data -> pixel map of a panel
// (affine in log10 w and in dB, the oracle for the Bode points), non-finite points left
// out, the value-set and ANF plots drawing what they are given, and the Nyquist plot's
// far-field map and disk-margin geometry.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "algebra/errors.h"
#include "io/format.h"
#include "io/plots.h"
#include "io/svg.h"
#include "nyquist_check.h"
#include "svg_marks.h"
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
  // |G| = 0 (-inf dB) is an exact zero, drawn at the floor; a NaN is left out.
  BodeSeries s{"notch", {1.0, 10.0, 100.0, 1000.0}, {cplx(1.0, 0.0), cplx(0.0, 0.0), cplx(0.1, 0.0), cplx(NAN, 0.0)}};
  const std::string svg = svg_bode("notch", {s}, {{"S", 10.0, 10.0, -100.0}, {"M", 1.0, 100.0, -40.0}});
  EXPECT_EQ(polyline_points(svg, 0).size(), 3u);
  EXPECT_EQ(count(svg, "<path d='M"), 1u);              // the S marker
  EXPECT_EQ(count(svg, "stroke-dasharray='5,3'"), 1u);  // the M line
  EXPECT_NE(svg.find("spec limits"), std::string::npos);
}

// Exact zeros (the DOB's internal model gives |G_d^y(j w_i)| ~ 1e-30, -600 dB) set a
// floor 20 dB below the lowest magnitude of the curves without zeros; the DOB's curve is
// cut there (its zeros and its deep notch sides), the other curves keep their scale.
// Oracle: the pixel map of the plot itself (0, -20 and -40 dB of the other curve) and
// the floor's value computed here.
TEST(Svg, ExactZerosAreDrawnAtAFloor) {
  const std::vector<double> w{1.0, 10.0, 100.0, 1000.0};
  BodeSeries dob{"DOB", w, {cplx(0.5, 0.0), cplx(1e-30, 0.0), cplx(0.0, 0.0), cplx(1e-4, 0.0)}};  // 1e-4: -80 dB
  BodeSeries other{"RGESO", w, {cplx(1.0, 0.0), cplx(0.1, 0.0), cplx(0.01, 0.0), cplx(0.1, 0.0)}};  // 0, -20, -40 dB
  const std::string svg = svg_bode("compare", {dob, other});
  const auto floors = test::svg_groups(svg, "zero-floor");
  ASSERT_EQ(floors.size(), 1u) << svg;
  EXPECT_TRUE(test::Close(std::stod(floors[0].data.at("floor-db")), -40.0 - kZeroFloorGapDb, 1e-12));
  const auto a = polyline_points(svg, 0), b = polyline_points(svg, 2);  // magnitudes of DOB, RGESO
  ASSERT_EQ(a.size(), 4u);
  ASSERT_EQ(b.size(), 4u);
  // The floor is as far below -40 dB as -40 dB is below -20 dB (both 20 dB).
  EXPECT_NEAR(a[1].second - b[2].second, b[2].second - b[1].second, 0.02);
  EXPECT_NEAR(a[2].second, a[1].second, 1e-9);
  EXPECT_NEAR(a[3].second, a[1].second, 1e-9);  // -80 dB is below the floor: cut there
  ASSERT_EQ(floors[0].lines.size(), 1u);
  EXPECT_NEAR(floors[0].lines[0].y1, a[1].second, 0.011);
  // The other curve's 40 dB span is a good part of the 220-pixel panel (it would be 15
  // pixels under a -600 dB axis).
  EXPECT_GT(b[2].second - b[0].second, 0.5 * 220);
  // Nothing to clip: no floor.
  EXPECT_TRUE(test::svg_groups(svg_bode("one", {other}), "zero-floor").empty());
}

// The marks of MATLAB's `margin` on L = K / (s + 1)^3, K = 4: phase crossing at
// w_p = sqrt(3) with GM = 20 log10(8 / K); gain crossing at w_g = sqrt(K^(2/3) - 1) with
// PM = 180 - 3 atan(w_g) deg (analytic). The marks sit where the curves are.
TEST(Svg, MarginsMarkEveryCrossingOnTheCurves) {
  const double K = 4.0, wp = std::sqrt(3.0), wg = std::sqrt(std::pow(K, 2.0 / 3.0) - 1.0);
  const double gm = 20 * std::log10(8.0 / K), pm = 180.0 - 3.0 * std::atan(wg) * 180.0 / M_PI;
  BodeSeries L{"L", {}, {}};
  std::vector<double> w;
  for (int i = 0; i <= 80; ++i) w.push_back(std::pow(10.0, -2.0 + 0.05 * i));
  w.push_back(wp);
  w.push_back(wg);
  std::sort(w.begin(), w.end());
  for (double x : w) {
    L.w.push_back(x);
    L.g.push_back(K / std::pow(cplx(1.0, x), 3));
  }
  BodeMargins m;
  m.gain_crossings.push_back({wg, pm});
  m.phase_crossings.push_back({wp, gm});
  const std::string svg = svg_bode("L", {L}, {}, m);
  const auto mag = polyline_points(svg, 0), ph = polyline_points(svg, 1);
  ASSERT_EQ(mag.size(), w.size());
  const std::size_t ig = static_cast<std::size_t>(std::find(w.begin(), w.end(), wg) - w.begin());
  const std::size_t ip = static_cast<std::size_t>(std::find(w.begin(), w.end(), wp) - w.begin());
  // The reference lines: 0 dB on the magnitude panel, -180 deg on the phase panel.
  const auto ref = test::svg_groups(svg, "margin-reference");
  ASSERT_EQ(ref.size(), 1u);
  ASSERT_GE(ref[0].lines.size(), 2u);
  const double y0db = ref[0].lines[0].y1;
  EXPECT_NEAR(mag[ig].second, y0db, 0.011);  // |L(j w_g)| = 1
  const auto gains = test::svg_groups(svg, "gain-crossing");
  ASSERT_EQ(gains.size(), 1u);
  EXPECT_TRUE(test::Close(std::stod(gains[0].data.at("frequency")), wg, 1e-11));
  EXPECT_TRUE(test::Close(std::stod(gains[0].data.at("margin")), pm, 1e-11));
  ASSERT_EQ(gains[0].lines.size(), 3u);  // dashed in both panels, the PM segment
  for (const auto& l : gains[0].lines) EXPECT_NEAR(l.x1, mag[ig].first, 0.011);
  EXPECT_TRUE(gains[0].lines[0].dashed && gains[0].lines[1].dashed && !gains[0].lines[2].dashed);
  // The PM segment runs from the -180 deg line to the phase curve.
  bool on_minus_180 = false;
  for (std::size_t k = 1; k < ref[0].lines.size(); ++k) on_minus_180 |= std::abs(ref[0].lines[k].y1 - gains[0].lines[2].y1) < 0.011;
  EXPECT_TRUE(on_minus_180);
  EXPECT_NEAR(gains[0].lines[2].y2, ph[ig].second, 0.011);
  EXPECT_NE(gains[0].body.find("PM = " + format_number(pm, "%.4g") + " deg"), std::string::npos) << gains[0].body;
  const auto phases = test::svg_groups(svg, "phase-crossing");
  ASSERT_EQ(phases.size(), 1u);
  EXPECT_TRUE(test::Close(std::stod(phases[0].data.at("frequency")), wp, 1e-11));
  EXPECT_TRUE(test::Close(std::stod(phases[0].data.at("margin")), gm, 1e-11));
  ASSERT_EQ(phases[0].lines.size(), 3u);
  for (const auto& l : phases[0].lines) EXPECT_NEAR(l.x1, mag[ip].first, 0.011);
  EXPECT_NEAR(phases[0].lines[2].y1, y0db, 0.011);           // from 0 dB
  EXPECT_NEAR(phases[0].lines[2].y2, mag[ip].second, 0.011);  // to |L(j w_p)| = -GM
  EXPECT_NE(phases[0].body.find("GM = " + format_number(gm, "%.4g") + " dB"), std::string::npos);
  // Without margins, no marks.
  EXPECT_TRUE(test::svg_groups(svg_bode("L", {L}), "gain-crossing").empty());
}

TEST(Plots, MarginsTitleIsMatlabs) {
  Margins m;
  m.gain_margin_db = -10.849;
  m.gain_margin_frequency = 948.21;
  m.phase_margin_deg = 81.214;
  m.crossover_frequency = 5079.9;
  EXPECT_EQ(margins_title(m), "GM = -10.85 dB (at 948.2 rad/s), PM = 81.21 deg (at 5080 rad/s)");
  EXPECT_EQ(margins_title(Margins{}), "GM = Inf, PM = Inf");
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

// Issue 27, defect 3: a trace 1e-14 s long drew half a million x ticks (an absolute
// tolerance of 1e-9 past the end of the axis), three 177 MB SVGs.
TEST(Svg, TicksOfTinyAndHugeRangesStayFew) {
  for (const auto& [lo, hi] : std::vector<std::pair<double, double>>{{0.0, 1e-14}, {1e17, 1e17 + 64.0}, {-1e-300, 1e-300},
                                                                      {0.0, 1.0}, {-5e3, 7e9}}) {
    LineSeries s{"s", {lo, hi}, {lo, hi}, false};
    PlotAxes ax;
    const std::string svg = svg_lines(ax, {s});
    EXPECT_LT(svg.size(), 20000u) << lo << " .. " << hi;
    EXPECT_LE(count(svg, "stroke='#ddd'"), 2u * 12u) << lo << " .. " << hi;  // grid lines: at most 12 per axis
    EXPECT_GE(count(svg, "stroke='#ddd'"), 2u) << lo << " .. " << hi;
  }
}

// A line of a million points is drawn with at most kMaxPolylinePoints, keeping in each
// pixel column the lowest and the highest point (the oracle: the extremes per column
// computed here from the input).
TEST(Svg, LongLinesAreThinnedToTheirPixelColumns) {
  std::vector<std::pair<double, double>> px;
  const std::size_t n = 1000000;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) / static_cast<double>(n);
    px.push_back({70.0 + 560.0 * t, 200.0 + 100.0 * std::sin(2000.0 * t) + (i == 500000 ? -150.0 : 0.0)});  // a spike
  }
  const auto thin = svg::thin_polyline(px);
  EXPECT_LE(thin.size(), svg::kMaxPolylinePoints);
  std::map<int, std::pair<double, double>> extremes_in, extremes_out;  // column -> (min y, max y)
  auto add = [](std::map<int, std::pair<double, double>>& m, const std::pair<double, double>& p) {
    auto [it, fresh] = m.try_emplace(static_cast<int>(std::floor(p.first)), p.second, p.second);
    it->second.first = std::min(it->second.first, p.second);
    it->second.second = std::max(it->second.second, p.second);
  };
  for (const auto& p : px) add(extremes_in, p);
  for (const auto& p : thin) add(extremes_out, p);
  EXPECT_EQ(extremes_out, extremes_in);
  EXPECT_EQ(thin.front(), px.front());
  EXPECT_EQ(thin.back(), px.back());
  // Through svg_lines: the written line keeps the limit.
  LineSeries s{"long", {}, {}, false};
  for (std::size_t i = 0; i < n; ++i) {
    s.x.push_back(static_cast<double>(i));
    s.y.push_back(std::sin(0.001 * static_cast<double>(i)));
  }
  EXPECT_LE(polyline_points(svg_lines(PlotAxes{}, {s}), 0).size(), svg::kMaxPolylinePoints);
  // Within the limit a line is written whole.
  LineSeries shorter{"short", {}, {}, false};
  for (int i = 0; i < 3000; ++i) {
    shorter.x.push_back(i);
    shorter.y.push_back(std::sin(0.01 * i));
  }
  EXPECT_EQ(polyline_points(svg_lines(PlotAxes{}, {shorter}), 0).size(), 3000u);
  // A curve that does not advance along x is cut by stride, the last point kept.
  std::vector<std::pair<double, double>> still(10000, {100.0, 1.0});
  for (std::size_t i = 0; i < still.size(); ++i) still[i] = {100.0 + (i % 2), static_cast<double>(i)};
  const auto cut = svg::thin_polyline(still);
  EXPECT_LE(cut.size(), svg::kMaxPolylinePoints);
  EXPECT_EQ(cut.back(), still.back());
}

// The far field: |z| <= 2 as it is; beyond, every decade adds 0.5 to the radius, the angle
// kept, continuous at the boundary.
TEST(Nyquist, FarFieldIsCompressedByDecades) {
  for (double theta : {0.0, 0.7, 2.0, -3.0}) {
    const cplx u = std::polar(1.0, theta);
    EXPECT_EQ(nyquist_compress(1.5 * u), 1.5 * u);
    EXPECT_TRUE(test::Close(nyquist_compress(2.0 * (1 + 1e-12) * u), 2.0 * u, 1e-11));
    EXPECT_TRUE(test::Close(nyquist_compress(20.0 * u), 2.5 * u, 1e-14, 1e-14));
    EXPECT_TRUE(test::Close(nyquist_compress(2e5 * u), 4.5 * u, 1e-14, 1e-13));
  }
  EXPECT_FALSE(std::isfinite(nyquist_compress({INFINITY, 0.0}).real()));
}

// L = k / (s (s + 1)): the disk margin is alpha = 2 / sqrt(4 k + 1) at w = sqrt(k)
// (docs/margins.md, the analytic stationary point of |S - 1/2|), so the exclusion disk of
// alpha must pass through L(j sqrt(k)) and hold no other point of the curve; the
// modulus margin and its frequency come from a 10^6-point brute-force scan here. The
// integrator takes |L| to 2e8 at the lowest frequency: the far field's decades.
TEST(Nyquist, MarksOfAnAnalyticLoop) {
  const double k = 2.0;
  const auto L = [k](double w) { const cplx s(0.0, w); return k / (s * (s + 1.0)); };
  double mm = INFINITY, wm = 0.0;
  for (int i = 0; i <= 1000000; ++i) {
    const double w = std::pow(10.0, -2.0 + 4.0 * i / 1e6);
    if (std::abs(1.0 + L(w)) < mm) {
      mm = std::abs(1.0 + L(w));
      wm = w;
    }
  }
  std::vector<double> w;
  for (int i = 0; i <= 2000; ++i) w.push_back(std::pow(10.0, -8.0 + 11.0 * i / 2000.0));
  w.push_back(wm);
  w.push_back(std::sqrt(k));
  std::sort(w.begin(), w.end());
  std::vector<cplx> z;
  z.reserve(w.size());
  for (double x : w) z.push_back(L(x));
  NyquistMarks m;
  m.modulus_margin = mm;
  m.closest_frequency = wm;
  m.closest_point = L(wm);
  m.disk_alpha = 2.0 / std::sqrt(4.0 * k + 1.0);
  m.disk_frequency = std::sqrt(k);
  const std::string svg = svg_nyquist("L = 2 / (s (s + 1))", w, z, m);
  test::expect_nyquist_marks(svg, mm, m.disk_alpha);
  const DiskExclusion e = disk_exclusion(m.disk_alpha);
  EXPECT_TRUE(test::Close(std::abs(L(std::sqrt(k)) - e.centre), e.radius, 1e-13));
  // The decades beyond |L| = 2 are drawn and labelled up to the curve's 2e8.
  EXPECT_EQ(count(svg, ">|L| = 2e+07<"), 1u);
  EXPECT_THROW(svg_nyquist("", {1.0}, {}, m), InvalidArgument);
  EXPECT_THROW(svg_nyquist("", std::vector<double>(3001, 1.0), std::vector<cplx>(3001), m), InvalidArgument);
}

// The disk margin's exclusion region at its limits: alpha = 2 the half-plane Re L < 0,
// alpha = 0 nothing, alpha > 2 the outside of a circle about +1's side.
TEST(Nyquist, DiskExclusionAtItsLimits) {
  EXPECT_EQ(disk_exclusion(2.0).kind, DiskExclusion::Kind::half_plane);
  EXPECT_EQ(disk_exclusion(0.0).kind, DiskExclusion::Kind::none);
  const DiskExclusion out = disk_exclusion(3.0);
  EXPECT_EQ(out.kind, DiskExclusion::Kind::outside);
  // Its circle: |1 - L| = (2/3) |1 + L| on the real axis at L = 5 and L = 1/5.
  EXPECT_TRUE(test::Close(out.centre - out.radius, 0.2, 1e-15));
  EXPECT_TRUE(test::Close(out.centre + out.radius, 5.0, 1e-15));
}

}  // namespace
}  // namespace rgeso::io
