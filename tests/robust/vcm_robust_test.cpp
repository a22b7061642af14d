// The VCM published design (Piao et al. 2024, Table 4) against the paper and an
// independent reference computation: Figure 5 (robustly stable at +-10 %), the reference
// (largest angular gap about 3.78 rad near 406 rad/s; the single hull fails at +-20 %
// near 447 rad/s), the certified variation >= 0.30, a constructed not_robust family,
// the Monte Carlo and delay statements of Section 6.3 and Table 5's t_m.
#include <gtest/gtest.h>

#include <cmath>

#include "robust/plant_robustness.h"
#include "robust/robust_check.h"
#include "routh.h"
#include "vcm_fixture.h"

namespace rgeso::robust {
namespace {

using test::vcm_loop;
using test::vcm_nominal;

RobustOptions no_bisection() {
  RobustOptions o;
  o.certify_variation = false;
  return o;
}

TEST(VcmRobust, PublishedDesignTenPercentIsRobustlyStable) {
  // Figure 5: "the origin is not included in the value sets" for +-10 %.
  const RobustResult r = check_family(vcm_loop(), with_variation(vcm_nominal(), 0.1), no_bisection());
  EXPECT_EQ(r.verdict, Verdict::robustly_stable) << r.reason;
  EXPECT_TRUE(r.plain_hull_sufficient);  // no box splitting needed
  EXPECT_EQ(r.coverage.box_splits, 0);
  EXPECT_TRUE(r.invariant_degree);
  EXPECT_TRUE(r.nominal_stable);
  EXPECT_GT(r.min_margin, r.tolerance);
  // Independent reference computation: smallest largest-angular-gap about 3.78 rad (> pi) near 406 rad/s.
  EXPECT_NEAR(r.min_angular_gap, 3.78, 0.01);
  EXPECT_NEAR(r.angular_gap_frequency, 406.0, 1.0);
  // 8 vertices + nominal + 256 random members, none unstable.
  EXPECT_EQ(r.members_checked, 265u);
}

TEST(VcmRobust, TwentyPercentNeedsRefinement) {
  // Independent reference computation: at +-20 % the plain hull test already fails near 447 rad/s
  // (largest angular gap below pi there) although no sampled member is unstable.
  RobustOptions plain = no_bisection();
  plain.max_box_splits = 0;
  const RobustResult p = check_family(vcm_loop(), with_variation(vcm_nominal(), 0.2), plain);
  EXPECT_EQ(p.verdict, Verdict::inconclusive) << p.reason;
  EXPECT_FALSE(p.plain_hull_sufficient);
  EXPECT_LT(p.min_angular_gap, M_PI);
  EXPECT_NEAR(p.angular_gap_frequency, 447.0, 2.0);
  EXPECT_LT(p.min_margin, 0.0);
  EXPECT_FALSE(p.counter_example.has_value());
  // With refinement (the factor bound where the hull fails) the same family is certified.
  const RobustResult r = check_family(vcm_loop(), with_variation(vcm_nominal(), 0.2), no_bisection());
  EXPECT_EQ(r.verdict, Verdict::robustly_stable) << r.reason;
  EXPECT_GT(r.coverage.factor_intervals, 0u);
  EXPECT_FALSE(r.plain_hull_sufficient);
}

TEST(VcmRobust, CertifiedVariationAtLeastThirtyPercent) {
  // Issue 4: certified_variation >= 0.30. Upper oracle: at +-50 % the vertex
  // (100, 600, 900) rad/s is unstable (next test), so the certificate must stay below.
  const RobustResult r = check_family(vcm_loop(), with_variation(vcm_nominal(), 0.1), RobustOptions{});
  ASSERT_TRUE(r.certified_variation.has_value());
  EXPECT_GE(*r.certified_variation, 0.30);
  EXPECT_LT(*r.certified_variation, 0.50);
  EXPECT_LE(r.certified_variation_probes, 10);
  // The bisection's answer is itself certified, and a box 0.005 wider is not (or is
  // not robust): the resolution of issue 4.
  const double cv = *r.certified_variation;
  EXPECT_EQ(check_family(vcm_loop(), with_variation(vcm_nominal(), cv), no_bisection()).verdict, Verdict::robustly_stable);
  EXPECT_NE(check_family(vcm_loop(), with_variation(vcm_nominal(), cv + 0.005), no_bisection()).verdict,
            Verdict::robustly_stable);
}

TEST(VcmRobust, FiftyPercentHasAnUnstableVertex) {
  // Widening the range of the lightly damped published design until a vertex member is
  // unstable: not_robust with that member; its poles are checked independently.
  const RobustResult r = check_family(vcm_loop(), with_variation(vcm_nominal(), 0.5), RobustOptions{});
  ASSERT_EQ(r.verdict, Verdict::not_robust) << r.reason;
  ASSERT_TRUE(r.counter_example.has_value());
  const CounterExample& c = *r.counter_example;
  EXPECT_EQ(c.source, "vertex");
  ASSERT_EQ(c.omega.size(), 3u);
  EXPECT_DOUBLE_EQ(c.omega[0], 100.0);
  EXPECT_DOUBLE_EQ(c.omega[1], 600.0);
  EXPECT_DOUBLE_EQ(c.omega[2], 900.0);
  EXPECT_GT(c.spectral_abscissa, 0.0);
  // Independent oracles on the member's characteristic polynomial (61): Routh-Hurwitz
  // counts right half-plane roots, and every reported pole is a root (small residual
  // relative to the sum of the absolute terms).
  const Polynomial gc = vcm_loop(712.19, c.omega).characteristic_polynomial();
  EXPECT_GE(test::routh_rhp_count(gc), 1);
  EXPECT_EQ(c.poles.size(), static_cast<std::size_t>(gc.degree()));
  for (const cplx& p : c.poles) {
    double scale = 0.0;
    for (int k = 0; k <= gc.degree(); ++k) scale += std::abs(gc[k]) * std::pow(std::abs(p), k);
    EXPECT_LT(std::abs(gc(p)), 1e-8 * scale) << p;
  }
  // The nominal member's polynomial has no right half-plane root (Routh-Hurwitz).
  EXPECT_EQ(test::routh_rhp_count(vcm_loop().characteristic_polynomial()), 0);
  ASSERT_TRUE(r.certified_variation.has_value());
  EXPECT_LT(*r.certified_variation, 0.5);  // stays below the counter-example
}

TEST(VcmRobust, PlantMonteCarloFiftyPercentAllStable) {
  // Section 6.3: 1000 runs with p1, p2, b0 perturbed within +-50 %, all stable.
  PlantPerturbationOptions o;
  o.fraction = 0.5;
  o.samples = 1000;
  o.seed = 1;
  const PlantPerturbationResult r = plant_monte_carlo(vcm_loop(), o);
  EXPECT_EQ(r.samples, 1000);
  EXPECT_EQ(r.corners, 8);  // b0, p2, p1 each at +-50 %
  EXPECT_EQ(r.stable + r.unstable, r.samples + r.corners);
  EXPECT_TRUE(r.all_stable());
  EXPECT_LT(r.worst_spectral_abscissa, 0.0);
  // Reproducible with the seed.
  const PlantPerturbationResult again = plant_monte_carlo(vcm_loop(), o);
  EXPECT_EQ(again.worst_spectral_abscissa, r.worst_spectral_abscissa);
  // Zero perturbation: every sample is the nominal loop (slowest closed-loop pole -17.85).
  o.fraction = 0.0;
  o.samples = 3;
  const PlantPerturbationResult z = plant_monte_carlo(vcm_loop(), o);
  EXPECT_EQ(z.corners, 0);
  EXPECT_NEAR(z.worst_spectral_abscissa, -17.85, 0.01);
}

TEST(VcmRobust, PlantMonteCarloDetectsUnstablePlants) {
  // The count can fail: with omega_o = 300 rad/s (nominal loop stable, slowest pole
  // about -11.7) and the plant coefficients within +-90 %, some perturbed loops are
  // unstable; each reported unstable plant is re-checked here by Routh-Hurwitz.
  const ClosedLoop loop = vcm_loop(300.0);
  ASSERT_TRUE(closed_loop_poles(loop).stable);
  PlantPerturbationOptions o;
  o.fraction = 0.9;
  o.samples = 200;
  o.seed = 3;
  const PlantPerturbationResult r = plant_monte_carlo(loop, o);
  EXPECT_EQ(r.stable + r.unstable, r.samples + r.corners);
  EXPECT_GT(r.unstable, 0);
  EXPECT_GT(r.stable, 0);
  ASSERT_TRUE(r.first_unstable.has_value());
  EXPECT_GE(r.first_unstable->spectral_abscissa, 0.0);
  LoopStructure s = test::vcm_structure();
  s.plant_num = Polynomial(r.first_unstable->num);
  s.plant_den = Polynomial(r.first_unstable->den);
  EXPECT_GE(test::routh_rhp_count(ClosedLoop(s, loop.design()).characteristic_polynomial()), 1);
}

TEST(VcmRobust, DelayToleranceEqualsTheDelayMargin) {
  // Section 6.3: unstable for tau > t_m; Table 5: t_m = 0.2790 ms at omega_o = 712.19
  // and 0.2057 ms at omega_o = 2000.
  for (const auto& [omega_o, tm_ms] : {std::pair{712.19, 0.2790}, std::pair{2000.0, 0.2057}}) {
    const DelayResult d = delay_tolerance(vcm_loop(omega_o));
    ASSERT_TRUE(d.delay_margin_s && d.delay_tolerance_s);
    EXPECT_NEAR(*d.delay_margin_s * 1e3, tm_ms, 1e-4);
    EXPECT_NEAR(*d.delay_tolerance_s / *d.delay_margin_s, 1.0, 2e-3) << "omega_o " << omega_o;
    EXPECT_TRUE(d.stable_below);
    EXPECT_TRUE(d.unstable_above);
  }
  // Pade orders 4 and 12 agree (the crossover phase omega tau ~ 1.4 rad is well resolved).
  DelayOptions lo, hi;
  lo.pade_order = 4;
  hi.pade_order = 12;
  EXPECT_NEAR(*delay_tolerance(vcm_loop(), lo).delay_tolerance_s / *delay_tolerance(vcm_loop(), hi).delay_tolerance_s, 1.0, 1e-3);
  EXPECT_TRUE(delayed_loop_stable(vcm_loop(), 0.0));
}

TEST(RobustOptions, ValidateNamesTheField) {
  RobustOptions o;
  o.variation_resolution = 0.0;
  try {
    o.validate();
    FAIL() << "expected InvalidArgument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("variation_resolution"), std::string::npos) << e.what();
  }
  EXPECT_THROW(with_variation(vcm_nominal(), 1.0), std::invalid_argument);
  // Ranges must bracket the nominal frequency.
  EXPECT_THROW(check_family(vcm_loop(), {{200, 210, 220}, {400, 360, 440}, {600, 540, 660}}), std::invalid_argument);
  PlantPerturbationOptions p;
  p.fraction = 1.0;
  EXPECT_THROW(p.validate(), std::invalid_argument);
}

TEST(GesoFamily, SingleMemberIsItsOwnCertificate) {
  // A GESO has no resonances: the family is one member, robustly stable iff stable.
  LoopStructure s = test::vcm_structure();
  s.observer = ObserverType::geso;
  ObserverDesign d;
  d.omega_o = 5.0e5;  // Table 4, GESO_1
  const RobustResult r = check_family(ClosedLoop(s, d), {}, RobustOptions{});
  EXPECT_EQ(r.verdict, Verdict::robustly_stable) << r.reason;
  EXPECT_TRUE(r.nominal_stable);
}

}  // namespace
}  // namespace rgeso::robust
