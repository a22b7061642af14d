// Repeated roots (Polynomial::root_clusters), the grid rules of make_grid, the end and
// asymptote rules of compute_margins and the merged-sample peak scan.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "lti/frequency_response.h"
#include "observer/analysis.h"
#include "test_util.h"
#include "vcm_fixture.h"

namespace rgeso {
namespace {

using test::Close;

// Polynomials built from known roots: every k-fold root comes back as one value with
// multiplicity k, to ~eps (a k-fold root computed one by one is off by ~eps^(1/k)).
TEST(RepeatedRoots, ClustersAreRecognisedAndPolished) {
  struct Cs {
    std::vector<cplx> roots;
    std::vector<int> multiplicities;  // of the distinct roots, same order as first appearance
  };
  const cplx c1(-1.0, 2.0), c2(-3.0, 40.0);
  const std::vector<Cs> cases = {
      {{-10.0, -10.0, -10.0}, {3}},
      {{-50.0, -50.0, -50.0, -50.0, -10.0, -10.0, -10.0}, {4, 3}},
      {{-2.0, -2.0, -7.0, 3.0}, {2, 1, 1}},
      {{c1, std::conj(c1), c1, std::conj(c1), -5.0}, {2, 2, 1}},
      {{c2, std::conj(c2), -1e3, -1e3, -1e3, -1e-2}, {1, 1, 3, 1}},
      {{-712.19, -712.19, -712.19, -100.0, -100.0}, {3, 2}},
  };
  for (const auto& cs : cases) {
    const Polynomial p = Polynomial::from_roots(cs.roots, 2.5);
    const auto cl = p.root_clusters();
    std::vector<cplx> distinct;
    for (const cplx& r : cs.roots)
      if (std::none_of(distinct.begin(), distinct.end(), [&](const cplx& d) { return d == r; })) distinct.push_back(r);
    ASSERT_EQ(cl.size(), distinct.size());
    for (std::size_t i = 0; i < distinct.size(); ++i) {
      auto it = std::min_element(cl.begin(), cl.end(), [&](const auto& a, const auto& b) {
        return std::abs(a.value - distinct[i]) < std::abs(b.value - distinct[i]);
      });
      // 1e-12: a few ulps times the conditioning of the (now simple) root of p^(k-1).
      EXPECT_TRUE(Close(it->value, distinct[i], 1e-12)) << "root " << distinct[i];
      EXPECT_EQ(it->multiplicity, cs.multiplicities[i]) << "root " << distinct[i];
      if (distinct[i].imag() == 0.0) {
        EXPECT_EQ(it->value.imag(), 0.0) << "a real repeated root must come back real";
      }
    }
    EXPECT_EQ(p.roots().size(), cs.roots.size());
  }
}

// Distinct roots that are close but resolvable stay distinct.
TEST(RepeatedRoots, CloseDistinctRootsStaySeparate) {
  for (double rel : {1e-2, 1e-3, 1e-4}) {
    const std::vector<cplx> r = {-10.0, -10.0 * (1 + rel), -10.0 * (1 + 2 * rel), -3.0};
    const auto cl = Polynomial::from_roots(r).root_clusters();
    ASSERT_EQ(cl.size(), 4u) << rel;
    for (const cplx& x : r) {
      auto it = std::min_element(cl.begin(), cl.end(), [&](const auto& a, const auto& b) { return std::abs(a.value - x) < std::abs(b.value - x); });
      EXPECT_EQ(it->multiplicity, 1);
      // Conditioning of a root at distance d from its neighbours: ~eps |r| / d^2.
      EXPECT_TRUE(Close(it->value, x, 1e-14 / (rel * rel) + 1e-13));
    }
  }
}

// Seeded random property: products of (s - r)^k with random r and k; every distinct
// root within 1e-7 (two triple roots 2 % apart limit the conditioning of each to ~1e-9)
// and with its multiplicity.
TEST(RepeatedRoots, RandomProducts) {
  const auto seed = static_cast<unsigned>(test::test_seed(20261214));
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> logmag(-1.0, 3.0);
  std::uniform_int_distribution<int> mult(1, 3), count(1, 3);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<cplx> roots, distinct;
    std::vector<int> ks;
    const int nd = count(rng);
    for (int i = 0; i < nd; ++i) {
      const cplx r(-std::pow(10.0, logmag(rng)), 0.0);
      const int k = mult(rng);
      distinct.push_back(r);
      ks.push_back(k);
      for (int j = 0; j < k; ++j) roots.push_back(r);
    }
    const auto cl = Polynomial::from_roots(roots).root_clusters();
    for (std::size_t i = 0; i < distinct.size(); ++i) {
      int total = 0;
      for (const auto& c : cl)
        if (std::abs(c.value - distinct[i]) <= 1e-6 * std::abs(distinct[i])) {
          total += c.multiplicity;
          EXPECT_TRUE(Close(c.value, distinct[i], 1e-7)) << "seed " << seed << " trial " << trial;
        }
      // Two random roots may coincide closely enough to be merged; count the total.
      int expected = 0;
      for (std::size_t j = 0; j < distinct.size(); ++j)
        if (std::abs(distinct[j] - distinct[i]) <= 1e-6 * std::abs(distinct[i])) expected += ks[j];
      EXPECT_EQ(total, expected) << "seed " << seed << " trial " << trial << " root " << distinct[i];
    }
  }
}

// make_grid: no point outside the base span, local points only for lightly damped
// features, points closer than the merge tolerance merged.
TEST(GridRules, LocalPointsOnlyForLightlyDampedAndInsideTheBaseSpan) {
  // A well damped "pair" (a repeated real root computed as a pair with a tiny
  // imaginary part, half-width = omega) must not add points near 0 rad/s.
  const std::vector<FrequencyFeature> f = {{10.0, 10.0}, {100.0, 0.0}, {50.0, 0.05}};
  const auto g = make_grid(f);
  const double lo = 10.0 / 100.0, hi = 100.0 * 100.0;
  EXPECT_TRUE(Close(g.front(), lo, 1e-12));
  EXPECT_TRUE(Close(g.back(), hi, 1e-12));
  for (std::size_t i = 1; i < g.size(); ++i) EXPECT_GT(g[i], g[i - 1] * (1.0 + kGridMergeTolerance));
  // Lightly damped feature: its local points are there (50 +- 0.1 half-width).
  EXPECT_TRUE(std::binary_search(g.begin(), g.end(), 50.0 + 0.1 * 0.05));
  EXPECT_TRUE(std::binary_search(g.begin(), g.end(), 50.0 - 0.1 * 0.05));
  // Well damped: only w and w (1 +- 0.05); 10 - 0.1 * 10 = 9 is not added.
  EXPECT_TRUE(std::binary_search(g.begin(), g.end(), 10.0));
  EXPECT_FALSE(std::binary_search(g.begin(), g.end(), 9.0));
  // Two copies of one frequency an ulp apart become one point.
  const double w = 123.456;
  const auto g2 = make_grid({{w, 0.0}, {std::nextafter(w, 1e3), 0.0}, {std::nextafter(std::nextafter(w, 1e3), 1e3), 0.0}});
  EXPECT_EQ(std::count_if(g2.begin(), g2.end(), [&](double x) { return std::abs(x - w) <= 1e-9 * w; }), 1);
}

// A run of samples on the event at an end of the samples is not a crossing: L = -1/s^2
// has sin(arg L) = 0 everywhere and no crossing of the negative real axis at any w > 0
// (the phase is -180 deg throughout); nor is Im L = 0 of a real-gain loop a crossing at
// the ends.
TEST(CrossingRules, OnEventRunsAtTheEndsAreNoCrossings) {
  const Response L = [](double w) { const cplx s(0, w); return 4.0 / (s * s); };
  const auto s = sample_adaptive(L, make_grid({{1.0, 0.0}}));
  const Margins m = compute_margins(L, s);
  EXPECT_TRUE(m.phase_crossings.empty());
  EXPECT_FALSE(m.gain_margin_db.has_value());
  ASSERT_EQ(m.gain_crossings.size(), 1u);
  EXPECT_TRUE(Close(m.gain_crossings[0].frequency, 2.0, 1e-13));
}

// With the asymptote, a crossing below the supplied samples is found: L = k/s with the
// gain crossing at w = k far below the features' grid.
TEST(CrossingRules, AsymptoteFindsCrossingsBelowTheGrid) {
  for (double k : {1e-4, 1e-7}) {
    const Response L = [k](double w) { const cplx s(0, w); return k * 10.0 / (s * (s + 10.0)); };
    const auto s = sample_adaptive(L, make_grid({{10.0, 0.0}}));
    const Margins without = compute_margins(L, s);
    EXPECT_TRUE(without.gain_crossings.empty());
    const LowFrequencyAsymptote low{1, k};
    const Margins m = compute_margins(L, s, &low);
    ASSERT_EQ(m.gain_crossings.size(), 1u) << k;
    // |L(jw)| = 1: k^2 100 = w^2 (w^2 + 100).
    const double wc = std::sqrt(200.0 * k * k / (100.0 + std::sqrt(1e4 + 400.0 * k * k)));  // no cancellation
    EXPECT_TRUE(Close(m.gain_crossings[0].frequency, wc, 1e-12));
    EXPECT_TRUE(m.phase_crossings.empty());
  }
}

// The loop of the issue (controller.bandwidth with n = 3: K from (s + 10)^3, a triple
// root) through the library: no phase crossing, GM null.
TEST(CrossingRules, IssueConfigHasNoPhaseCrossing) {
  LoopStructure st;
  st.plant_num = Polynomial::from_descending({5000.0});
  st.plant_den = Polynomial::from_descending({1.0, 100.0, 2400.0, 0.0});
  st.b0 = 5000.0;
  st.n = 3;
  st.q = 3;
  st.k = controller_gains_from_bandwidth(3, 10.0, 0.0);
  st.observer = ObserverType::geso;
  st.n_o = 0;
  st.m = 1;
  ObserverDesign d;
  d.omega_o = 50.0;
  const ClosedLoop loop(st, d);
  for (const Margins& m : {analyse(loop).margins, loop_margins(loop)}) {
    EXPECT_FALSE(m.gain_margin_db.has_value());
    EXPECT_TRUE(m.phase_crossings.empty()) << m.phase_crossings.front().frequency;
  }
  // The repeated root of K + s^3 = (s + 10)^3 is recognised: one real value, three times.
  const auto cl = (Polynomial(st.k) + Polynomial::monomial(3)).root_clusters();
  ASSERT_EQ(cl.size(), 1u);
  EXPECT_EQ(cl[0].multiplicity, 3);
  EXPECT_EQ(cl[0].value, cplx(-10.0, 0.0));
}

// Low-frequency double integrators (m = 2 on a plant without an integrator, m = 1 on one
// with an integrator): no phase crossing entry below the base grid.
TEST(CrossingRules, DoubleIntegratorLoopsHaveNoSpuriousLowCrossing) {
  for (int variant = 0; variant < 2; ++variant) {
    LoopStructure st = test::vcm_structure(ObserverType::geso, 0, variant == 0 ? 2 : 1);
    if (variant == 1) st.plant_den = Polynomial({0.0, test::kP1, 1.0});
    ObserverDesign d;
    d.omega_o = 900.0;
    const ClosedLoop loop(st, d);
    const LowFrequencyAsymptote low = low_frequency_asymptote(loop);
    EXPECT_EQ(low.integrators, 2);
    const LoopAnalysis a = analyse(loop);
    for (const auto& c : a.margins.phase_crossings) EXPECT_GE(c.frequency, a.grid.front()) << variant;
    for (const auto& c : a.margins.phase_crossings) EXPECT_GT(c.gain_margin_db, -200.0) << variant;
  }
}

// Peak scan: two samples one ulp apart at a peak's side must not hide the peak.
// |G| = 1/|s^2 + 2 z s + 1| has its maximum 1/(2 z sqrt(1 - z^2)) at sqrt(1 - 2 z^2).
TEST(PeakRules, NearDuplicateSamplesDoNotHideThePeak) {
  const double z = 0.01;
  const Response g = [z](double w) { const cplx s(0, w); return 1.0 / (s * s + 2 * z * s + 1.0); };
  const double wp = std::sqrt(1 - 2 * z * z), peak = 1 / (2 * z * std::sqrt(1 - z * z));
  // Samples: ..., a, b, b+ulp, c with the peak between a and b and |G(b)| > |G(a)|.
  for (double off : {0.3, 0.5, 0.7}) {
    const double h = 0.004;
    const double a = wp - off * h, b = wp + (1 - off) * h;
    std::vector<Sample> s;
    for (double w : {0.5, 0.8, a, b, std::nextafter(b, 2.0), b + h, 1.5, 3.0}) s.push_back({w, g(w)});
    // Make the ulp pair's values tie the wrong way (rounding noise).
    s[4].g = s[3].g * (1.0 + 1e-15);
    const Peak p = peak_gain(g, s);
    EXPECT_TRUE(Close(p.gain, peak, 1e-12)) << off;
    EXPECT_TRUE(Close(p.frequency, wp, 1e-6)) << off;
  }
}

}  // namespace
}  // namespace rgeso
