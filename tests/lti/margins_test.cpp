// Margins and peaks on loops with known answers, and the invariants they must obey.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "lti/frequency_response.h"
#include "lti/state_space.h"
#include "observer/analysis.h"
#include "vcm_fixture.h"

namespace rgeso {
namespace {

using test::Close;

Margins margins_of(const Response& L, std::vector<FrequencyFeature> f) {
  return compute_margins(L, sample_adaptive(L, make_grid(f)));
}

// L = K / (s (s + a)): |L| = 1 at w^2 = (-a^2 + sqrt(a^4 + 4 K^2)) / 2, PM = 90 - atan(w/a),
// no phase crossing (GM infinite, reported as none).
TEST(Margins, SecondOrderLoopAnalytic) {
  const double K = 400.0, a = 5.0;
  const Response L = [&](double w) { const cplx s(0, w); return K / (s * (s + a)); };
  const Margins m = margins_of(L, {{a, 0}});
  const double wc = std::sqrt((-a * a + std::sqrt(std::pow(a, 4) + 4 * K * K)) / 2);
  ASSERT_EQ(m.gain_crossings.size(), 1u);
  EXPECT_TRUE(Close(*m.crossover_frequency, wc, 1e-13));
  EXPECT_TRUE(Close(*m.phase_margin_deg, 90.0 - std::atan(wc / a) * 180 / M_PI, 1e-12));
  EXPECT_TRUE(Close(*m.delay_margin_s, (90.0 - std::atan(wc / a) * 180 / M_PI) * M_PI / 180 / wc, 1e-12));
  EXPECT_FALSE(m.gain_margin_db.has_value());
  EXPECT_TRUE(m.phase_crossings.empty());
}

// L = K / (s + 1)^3: phase crossing at w = sqrt(3) where |L| = K / 8, so GM = 20 log10(8/K).
TEST(Margins, ThirdOrderLoopAnalytic) {
  for (double K : {2.0, 4.0, 12.0}) {
    const Response L = [&](double w) { const cplx s(0, w); return K / std::pow(s + 1.0, 3); };
    const Margins m = margins_of(L, {{1.0, 0}});
    ASSERT_EQ(m.phase_crossings.size(), 1u);
    EXPECT_TRUE(Close(m.phase_crossings[0].frequency, std::sqrt(3.0), 1e-13));
    EXPECT_TRUE(Close(*m.gain_margin_db, 20 * std::log10(8.0 / K), 1e-12, 1e-12));
    // Gain crossover: (1 + w^2)^(3/2) = K.
    const double wc = std::sqrt(std::pow(K, 2.0 / 3.0) - 1.0);
    EXPECT_TRUE(Close(*m.crossover_frequency, wc, 1e-12));
    EXPECT_TRUE(Close(*m.phase_margin_deg, 180.0 - 3 * std::atan(wc) * 180 / M_PI, 1e-11, 1e-11));
  }
}

// |L| = 1 touched exactly: L = 2 z s / (s^2 + 2 z s + 1) has |L(j1)| = 1 and |L| < 1 elsewhere.
TEST(Margins, TangentialGainCrossingIsReported) {
  const double z = 0.05;
  const Response L = [&](double w) { const cplx s(0, w); return 2 * z * s / (s * s + 2 * z * s + 1.0); };
  const Margins m = margins_of(L, {{1.0, z}});
  ASSERT_EQ(m.gain_crossings.size(), 1u);
  EXPECT_TRUE(m.gain_crossings[0].tangential);
  EXPECT_NEAR(m.gain_crossings[0].frequency, 1.0, 1e-6);
}

// Invariants: GM(k L) = GM(L) - 20 log10 k; under s -> s/a the margins are unchanged and
// the frequencies scale by a. Checked on the VCM loop, which has four phase crossings.
TEST(Margins, GainAndFrequencyScalingInvariants) {
  const ClosedLoop loop(test::vcm_structure(), test::table4_design());
  const auto features = analysis_features(loop, closed_loop_poles(loop).poles);
  const Margins m0 = margins_of([&](double w) { return loop.loop(w); }, features);
  ASSERT_EQ(m0.phase_crossings.size(), 4u);
  for (double k : {0.5, 2.0}) {
    const Margins mk = margins_of([&](double w) { return k * loop.loop(w); }, features);
    ASSERT_EQ(mk.phase_crossings.size(), m0.phase_crossings.size());
    for (std::size_t i = 0; i < mk.phase_crossings.size(); ++i)
      EXPECT_TRUE(Close(mk.phase_crossings[i].gain_margin_db, m0.phase_crossings[i].gain_margin_db - 20 * std::log10(k), 1e-9, 1e-9));
  }
  for (double a : {0.01, 30.0}) {
    std::vector<FrequencyFeature> fa = features;
    for (auto& f : fa) {
      f.omega *= a;
      f.halfwidth *= a;
    }
    const Margins ma = margins_of([&](double w) { return loop.loop(w / a); }, fa);
    ASSERT_EQ(ma.phase_crossings.size(), m0.phase_crossings.size());
    EXPECT_TRUE(Close(*ma.crossover_frequency, a * *m0.crossover_frequency, 1e-10));
    EXPECT_TRUE(Close(*ma.phase_margin_deg, *m0.phase_margin_deg, 1e-10));
    EXPECT_TRUE(Close(*ma.gain_margin_db, *m0.gain_margin_db, 1e-10));
    EXPECT_TRUE(Close(*ma.delay_margin_s, *m0.delay_margin_s / a, 1e-10));
  }
}

// Residuals: |L(j W_k)| = 1 at every gain crossing, Im L = 0 and Re L < 0 at every phase
// crossing, for the VCM loop.
TEST(Margins, CrossingResidualsOnVcm) {
  const ClosedLoop loop(test::vcm_structure(), test::table4_design());
  const LoopAnalysis a = analyse(loop);
  for (const auto& c : a.margins.gain_crossings) EXPECT_NEAR(std::abs(loop.loop(c.frequency)), 1.0, 1e-12);
  for (const auto& c : a.margins.phase_crossings) {
    const cplx v = loop.loop(c.frequency);
    EXPECT_LT(std::abs(v.imag()), 1e-11 * std::abs(v));
    EXPECT_LT(v.real(), 0.0);
  }
}

// Narrow resonances (zeta_d down to 1e-3): every crossing a brute-force dense scan finds
// near the resonances is found, and no more.
TEST(Margins, CrossingsInNarrowResonanceBandsAreNotMissed) {
  ObserverDesign d = test::table4_design();
  for (auto& r : d.resonances) r.zeta_d = 1e-3;
  const ClosedLoop loop(test::vcm_structure(), d);
  const LoopAnalysis a = analyse(loop);
  for (const auto& r : d.resonances) {
    // Brute force: 400001 points over w_i +- 2 rad/s, counting sign changes of Im L with Re L < 0.
    int brute = 0;
    cplx prev = loop.loop(r.omega - 2.0);
    for (int i = 1; i <= 400000; ++i) {
      const double w = r.omega - 2.0 + 4.0 * i / 400000;
      const cplx v = loop.loop(w);
      if ((v.imag() < 0) != (prev.imag() < 0) && (v.real() + prev.real()) < 0) ++brute;
      prev = v;
    }
    int found = 0;
    for (const auto& c : a.margins.phase_crossings)
      if (std::abs(c.frequency - r.omega) < 2.0) ++found;
    EXPECT_EQ(found, brute) << "resonance at " << r.omega;
  }
}

// Peak of 1/(s^2 + 2 z s + 1): 1 / (2 z sqrt(1 - z^2)) at w = sqrt(1 - 2 z^2), here with
// z = 1e-3 (a resonance narrower than any log grid); the grid maximum never exceeds it.
TEST(Peak, LightlyDampedSecondOrderAnalytic) {
  for (double z : {1e-3, 0.05, 0.3}) {
    const Response g = [&](double w) { const cplx s(0, w); return 1.0 / (s * s + 2 * z * s + 1.0); };
    const auto samples = sample_adaptive(g, make_grid({{1.0, z}}));
    const Peak p = peak_gain(g, samples);
    EXPECT_TRUE(Close(p.gain, 1.0 / (2 * z * std::sqrt(1 - z * z)), 1e-12)) << z;
    EXPECT_TRUE(Close(p.frequency, std::sqrt(1 - 2 * z * z), 1e-6)) << z;
    EXPECT_LE(p.grid_max, p.gain);
  }
}

TEST(StateSpace, CanonicalFormsRealiseTheirTransferFunctions) {
  const Polynomial num({3.0, 2.0, 1.0}), den({5.0, 4.0, 3.0, 1.0});
  const StateSpace o = observable_canonical({num, Polynomial({1.0})}, den);
  const StateSpace c = controllable_canonical(num, den);
  for (double w : {0.1, 1.0, 10.0}) {
    const cplx s(0, w);
    EXPECT_TRUE(Close(o.transfer(s, 0), num(s) / den(s), 1e-13));
    EXPECT_TRUE(Close(o.transfer(s, 1), 1.0 / den(s), 1e-13));
    EXPECT_TRUE(Close(c.transfer(s), num(s) / den(s), 1e-13));
  }
  const StateSpace bi = observable_canonical({den * 2.0 + num}, den);  // biproper: D = 2
  EXPECT_DOUBLE_EQ(bi.D(0, 0), 2.0);
  EXPECT_TRUE(Close(bi.transfer(cplx(0, 2.0)), 2.0 + num(cplx(0, 2.0)) / den(cplx(0, 2.0)), 1e-13));
}

}  // namespace
}  // namespace rgeso
