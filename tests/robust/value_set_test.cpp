// Value sets, the coverage bounds (analytic cases), the mapping theorem (57) as an
// invariant, the certificate refusing to certify when its grid is too coarse, and
// agreement of verdicts with dense brute-force sampling on seeded random families.
#include "robust/value_set.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>

#include "observer/analysis.h"
#include "robust/robust_check.h"
#include "routh.h"
#include "vcm_fixture.h"

namespace rgeso::robust {
namespace {

using test::Close;
using test::test_count;
using test::vcm_loop;
using test::vcm_nominal;

TEST(ValueSet, AgreesWithTheClosedLoopsCharacteristic) {
  // Residual oracle: the evaluator's Gc(jv, w) equals ClosedLoop::characteristic_with
  // (the lead's structured evaluation) and the expanded polynomial at s = jv.
  const ClosedLoop loop = vcm_loop();
  const ValueSetEvaluator ev(loop, {200, 400, 600});
  const std::vector<double> w = {190, 431, 577};
  for (double v : {0.0, 3.0, 120.0, 404.0, 431.0, 2000.0, 1e5}) {
    double rel = 0.0;
    const cplx g = ev.value(v, w, &rel);
    EXPECT_TRUE(Close(g, loop.characteristic_with(cplx(0, v), w), 1e-12)) << "v = " << v;
    EXPECT_TRUE(Close(g, ev.polynomial(w)(cplx(0, v)), 1e-9)) << "v = " << v;
    EXPECT_LT(rel, 1e-12);
  }
}

TEST(ValueSet, MappingTheoremMembersLieInTheVertexHull) {
  // (57): for a multilinear family the value of every member is in the hull of the
  // vertex values. Random members at frequencies near the resonances (+-20 % box).
  const ClosedLoop loop = vcm_loop();
  const ValueSetEvaluator ev(loop, {200, 400, 600});
  FrequencyBox box{{160, 320, 480}, {240, 480, 720}};
  std::mt19937_64 rng(test::test_seed(7));
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (double v : {150.0, 210.0, 404.0, 447.0, 633.0, 900.0}) {
    const VertexValues vv = ev.vertex_values(v, box);
    const Hull h = convex_hull(vv.value);
    const cplx g0 = ev.value(v, ev.nominal());
    for (int t = 0; t < 200; ++t) {
      std::vector<double> w(3);
      for (std::size_t i = 0; i < 3; ++i) w[i] = box.lo[i] + u(rng) * (box.hi[i] - box.lo[i]);
      const cplx f = ev.value(v, w) / g0;
      // f is in the hull iff the hull of {vertices} shifted by -f contains the origin.
      std::vector<cplx> shifted;
      for (const cplx& p : h.vertices) shifted.push_back(p - f);
      EXPECT_LE(origin_margin(convex_hull(shifted)).margin, 1e-12 * std::abs(f)) << "v = " << v;
    }
  }
}

TEST(CoverageBounds, ConstantTermAnalytic) {
  // Members 1 + s and 2 + 3 s: min |c0| = 1, max |c1| = 3, so 3 v <= 0.5 gives v_lo = 1/6.
  EXPECT_NEAR(constant_term_bound({Polynomial({1, 1}), Polynomial({2, 3})}), 1.0 / 6.0, 1e-12);
  // Constant terms of both signs: a member with Gc(0) = 0 exists, nothing is certified.
  EXPECT_EQ(constant_term_bound({Polynomial({1, 1}), Polynomial({-1, 1})}), 0.0);
}

TEST(CoverageBounds, LeadingTermAnalytic) {
  // Nominal s^2 + 1, member s^2 + 2: ratio v^-2 / (1 - v^-2) <= 0.5 for v >= sqrt(3);
  // doubling from 1 returns 2. And the bound really holds there: |Gc/Gc0 - 1| <= 0.5.
  const double v = leading_term_bound(Polynomial({1, 0, 1}), {Polynomial({2, 0, 1})}, 1.0);
  EXPECT_DOUBLE_EQ(v, 2.0);
  for (double x : {2.0, 3.0, 10.0, 1e3}) EXPECT_LE(std::abs((2 - x * x) / (1 - x * x) - 1.0), 0.5);
  // A member of higher degree: no uniform certificate.
  EXPECT_TRUE(std::isinf(leading_term_bound(Polynomial({1, 1}), {Polynomial({1, 1, 1})}, 1.0)));
}

TEST(CoverageBounds, LogDerivativeBoundAnalyticAndValid) {
  // One root at -1: |d/dv log (jv + 1)| = 1/|jv + 1| <= 1 on [0, b]; at [3, 4]: 1/sqrt(10).
  EXPECT_DOUBLE_EQ(log_derivative_bound({cplx(-1, 0)}, 0.0, 5.0, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(log_derivative_bound({cplx(-1, 0)}, 3.0, 4.0, 0.0), 1.0 / std::sqrt(10.0));
  // Root on the segment: no bound.
  EXPECT_TRUE(std::isinf(log_derivative_bound({cplx(0, 2)}, 1.0, 3.0)));
  // Validity on the VCM nominal poles: |log Gc(jv) - log Gc(jc)| <= bound |v - c|.
  const ClosedLoop loop = vcm_loop();
  const auto poles = closed_loop_poles(loop).poles;
  const ValueSetEvaluator ev(loop, {200, 400, 600});
  for (double c : {50.0, 395.0, 404.0, 640.0}) {
    const double h = 3.0, bound = log_derivative_bound(poles, c - h, c + h);
    for (double v : {c - h, c - 1.0, c + 0.5, c + h}) {
      const double d = std::abs(std::log(ev.value(v, ev.nominal()) / ev.value(c, ev.nominal())));
      EXPECT_LE(d, bound * std::abs(v - c) * (1 + 1e-9)) << "c = " << c << " v = " << v;
    }
  }
}

TEST(Coverage, RefusesToCertifyWhenTheGridIsTooCoarse) {
  // The +-10 % VCM family is robustly stable (Fig. 5), but with 1 point per decade and
  // no interval allowed narrower than half its frequency the continuity bound cannot
  // close the gaps between grid points: the answer must be inconclusive, not stable.
  const ClosedLoop loop = vcm_loop();
  RobustOptions o;
  o.certify_variation = false;
  o.random_members = 0;
  o.points_per_decade = 1;
  o.min_interval_rel = 0.5;
  const RobustResult r = check_family(loop, with_variation(vcm_nominal(), 0.1), o);
  EXPECT_EQ(r.verdict, Verdict::inconclusive) << r.reason;
  EXPECT_FALSE(r.coverage.certified);
  EXPECT_FALSE(r.coverage.gaps.empty());
  // The same with a test budget too small to refine the default grid.
  o = RobustOptions{};
  o.certify_variation = false;
  o.max_tests = 50;
  const RobustResult b = check_family(loop, with_variation(vcm_nominal(), 0.1), o);
  EXPECT_EQ(b.verdict, Verdict::inconclusive) << b.reason;
  // And the default settings certify it (so the refusals above are the grid's fault).
  o = RobustOptions{};
  o.certify_variation = false;
  EXPECT_EQ(check_family(loop, with_variation(vcm_nominal(), 0.1), o).verdict, Verdict::robustly_stable);
}

TEST(Coverage, PlainHullTestCoversTheEnds) {
  // The certified pieces: [0, v_lo] by the constant term, [v_hi, inf) by the leading
  // terms, v_lo below the slowest closed-loop pole, v_hi above the fastest (4527 rad/s).
  RobustOptions o;
  o.certify_variation = false;
  const RobustResult r = check_family(vcm_loop(), with_variation(vcm_nominal(), 0.1), o);
  ASSERT_TRUE(r.coverage.certified);
  EXPECT_GT(r.coverage.low_end, 0.0);
  EXPECT_LT(r.coverage.low_end, 17.85);
  EXPECT_GT(r.coverage.high_start, 4526.0);
  EXPECT_LT(r.coverage.high_start, 1e5);
}

// Seeded random families: VCM structure with random omega_o, zeta_n, zeta_d, nominal
// frequencies and variation. Brute force: a dense grid of members (7 per axis plus the
// vertices) with pole computations. Soundness: robustly_stable never coexists with an
// unstable sampled member, and not_robust comes with a member whose poles (checked
// independently by Routh-Hurwitz on its polynomial) are unstable. Completeness: when
// the brute force finds nothing, the check certifies most families.
TEST(RandomFamilies, VerdictsAgreeWithDenseBruteForce) {
  const std::uint64_t seed = test::test_seed(7);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  auto log_uniform = [&](double a, double b) { return a * std::pow(b / a, u(rng)); };
  const int count = test_count(16);
  int families = 0, certified = 0, brute_stable = 0, not_robust = 0;
  for (int t = 0; families < count && t < 20 * count; ++t) {
    const double omega_o = log_uniform(150, 4000), F = 0.05 + 0.65 * u(rng);
    const std::vector<double> w0 = {log_uniform(100, 300), log_uniform(350, 700)};
    ObserverDesign d;
    d.omega_o = omega_o;
    for (double w : w0) d.resonances.push_back({w, log_uniform(5, 500), log_uniform(0.3, 10)});
    const ClosedLoop loop(test::vcm_structure(), d);
    if (!closed_loop_poles(loop).stable) continue;  // the theorem needs a stable nominal member
    ++families;
    std::vector<Disturbance> dist;
    dist.reserve(w0.size());
    for (double w : w0) dist.push_back({w, w * (1 - F), w * (1 + F)});
    RobustOptions o;
    o.certify_variation = false;
    o.random_members = 32;
    o.seed = seed + static_cast<std::uint64_t>(t);
    const RobustResult r = check_family(loop, dist, o);
    bool brute_unstable = false;
    for (int i = 0; i <= 6 && !brute_unstable; ++i)
      for (int j = 0; j <= 6 && !brute_unstable; ++j) {
        ObserverDesign m = d;
        m.resonances[0].omega = dist[0].min + i / 6.0 * (dist[0].max - dist[0].min);
        m.resonances[1].omega = dist[1].min + j / 6.0 * (dist[1].max - dist[1].min);
        brute_unstable = !closed_loop_poles(ClosedLoop(test::vcm_structure(), m)).stable;
      }
    const std::string where = "seed " + std::to_string(seed) + " t " + std::to_string(t) + " omega_o " +
                              std::to_string(omega_o) + " F " + std::to_string(F) + ": " + r.reason;
    if (brute_unstable) {
      EXPECT_NE(r.verdict, Verdict::robustly_stable) << where;
    }
    if (!brute_unstable) ++brute_stable;
    if (r.verdict == Verdict::robustly_stable) ++certified;
    if (r.verdict == Verdict::not_robust) {
      ++not_robust;
      ASSERT_TRUE(r.counter_example.has_value()) << where;
      ObserverDesign m = d;
      for (std::size_t i = 0; i < 2; ++i) m.resonances[i].omega = r.counter_example->omega[i];
      const Polynomial gc = ClosedLoop(test::vcm_structure(), m).characteristic_polynomial();
      EXPECT_GE(test::routh_rhp_count(gc), 1) << where;
      EXPECT_GE(r.counter_example->spectral_abscissa, 0.0) << where;
    }
  }
  std::printf("random families: %d, brute-force stable %d, certified %d, not_robust %d (seed %llu)\n", families, brute_stable,
              certified, not_robust, static_cast<unsigned long long>(seed));
  ASSERT_EQ(families, count) << "too few stable nominal designs drawn (seed " << seed << ")";
  // A random draw need not hold an unstable family (seeds 3 and 21 draw none), so the
  // not_robust side is built for every seed: the published design with a seeded
  // variation F in [0.5, 0.7], whose box holds the member (100, 600, 900) rad/s, unstable
  // by Routh-Hurwitz (checked here). The check must find an unstable member.
  {
    const double F = 0.5 + 0.2 * u(rng);
    ObserverDesign m = test::vcm_loop().design();
    const double bad[] = {100, 600, 900};
    for (std::size_t i = 0; i < 3; ++i) m.resonances[i].omega = bad[i];
    ASSERT_GE(test::routh_rhp_count(ClosedLoop(test::vcm_structure(), m).characteristic_polynomial()), 1);
    RobustOptions o;
    o.certify_variation = false;
    o.random_members = 32;
    o.seed = seed;
    const RobustResult r = check_family(test::vcm_loop(), with_variation(test::vcm_nominal(), F), o);
    const std::string where = "built family, F " + std::to_string(F) + " (seed " + std::to_string(seed) + "): " + r.reason;
    ASSERT_EQ(r.verdict, Verdict::not_robust) << where;
    ++not_robust;
    ASSERT_TRUE(r.counter_example.has_value()) << where;
    ObserverDesign c = m;
    for (std::size_t i = 0; i < 3; ++i) {
      c.resonances[i].omega = r.counter_example->omega[i];
      const double w0 = test::vcm_nominal()[i].frequency;
      EXPECT_GE(c.resonances[i].omega, w0 * (1 - F) * (1 - 1e-12)) << where;
      EXPECT_LE(c.resonances[i].omega, w0 * (1 + F) * (1 + 1e-12)) << where;
    }
    EXPECT_GE(test::routh_rhp_count(ClosedLoop(test::vcm_structure(), c).characteristic_polynomial()), 1) << where;
  }
  // Both kinds of family occur, and certification is not vacuous.
  EXPECT_GT(not_robust, 0) << "seed " << seed;
  EXPECT_GE(certified, (brute_stable * 3) / 4) << "certified " << certified << " of " << brute_stable
                                                << " brute-force-stable families (seed " << seed << ")";
}

}  // namespace
}  // namespace rgeso::robust
