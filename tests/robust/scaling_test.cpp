// The robust check where tuned designs live (issue: lightly damped resonances, N up to
// 8, two cores, the worst-case member): zeta at its 1e-3 bound with N = 3, 4, 6, a
// family built to contain an unstable member that neither a vertex nor a random member
// hits, and results that do not depend on the thread count.
//
// Oracles: a certified verdict must agree with dense pole computations along every
// resonance axis (soundness; a failing sample would disprove it); a not_robust verdict
// must come with a member that Routh-Hurwitz finds unstable; the unstable window of the
// built family is located by a dense scan in the test itself.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "observer/analysis.h"
#include "robust/robust_check.h"
#include "routh.h"
#include "tuned_designs.h"
#include "vcm_fixture.h"

namespace rgeso::robust {
namespace {

using test::vcm_structure;

ClosedLoop lightly_damped_n3() { return test::lightly_damped(3); }
ClosedLoop lightly_damped_n4() { return test::lightly_damped(4); }
ClosedLoop lightly_damped_n6() { return test::lightly_damped(6); }
using test::ranges;

RobustOptions quick() {
  RobustOptions o;
  o.certify_variation = false;
  o.random_members = 16;
  return o;
}

// Members along each resonance axis (the others at nominal), densely where the lightly
// damped modes sit: every one must be stable when the family is certified.
void expect_axes_stable(const ClosedLoop& loop, const std::vector<Disturbance>& d, int per_axis) {
  for (std::size_t i = 0; i < d.size(); ++i)
    for (int k = 0; k <= per_axis; ++k) {
      ObserverDesign m = loop.design();
      m.resonances[i].omega = d[i].min + (d[i].max - d[i].min) * k / per_axis;
      EXPECT_TRUE(closed_loop_poles(ClosedLoop(loop.structure(), m)).stable) << "axis " << i << " w " << m.resonances[i].omega;
    }
}

TEST(LightlyDamped, ThreeResonancesAtTheDampingBoundAreCertified) {
  const ClosedLoop loop = lightly_damped_n3();
  // The lightly damped closed-loop modes sit 0.1 and 0.2 rad/s left of the axis.
  ASSERT_TRUE(closed_loop_poles(loop).stable);
  const RobustResult r = check_family(loop, ranges(loop, 0.1), quick());
  ASSERT_EQ(r.verdict, Verdict::robustly_stable) << r.reason;
  EXPECT_TRUE(r.coverage.uncovered.empty());
  EXPECT_GT(r.coverage.factor_intervals, 0u);
  EXPECT_FALSE(r.plain_hull_sufficient);  // the single hull fails near the resonances
  ASSERT_TRUE(r.worst_case.has_value());
  EXPECT_EQ(r.worst_case->source, "critical_vertex");
  EXPECT_LT(r.worst_case->spectral_abscissa, 0.0);
  EXPECT_DOUBLE_EQ(r.worst_case->frequency, r.critical_frequency);
  expect_axes_stable(loop, ranges(loop, 0.1), 200);
}

TEST(LightlyDamped, FourAndSixResonancesGiveAVerdict) {
  for (const ClosedLoop& loop : {lightly_damped_n4(), lightly_damped_n6()}) {
    const std::size_t N = loop.design().resonances.size();
    ASSERT_TRUE(closed_loop_poles(loop).stable) << N;
    const RobustResult r = check_family(loop, ranges(loop, 0.1), quick());
    EXPECT_NE(r.verdict, Verdict::inconclusive) << "N = " << N << ": " << r.reason;
    if (r.verdict == Verdict::robustly_stable) {
      expect_axes_stable(loop, ranges(loop, 0.1), 60);
    } else if (r.counter_example) {
      ObserverDesign m = loop.design();
      for (std::size_t i = 0; i < N; ++i) m.resonances[i].omega = r.counter_example->omega[i];
      EXPECT_GE(test::routh_rhp_count(ClosedLoop(loop.structure(), m).characteristic_polynomial()), 1);
    }
    EXPECT_EQ(r.worst_case.has_value(), true);
  }
}

// The N = 3 design at +-F with F > 1/3: the ranges of its two lightly damped
// resonances overlap (w_1 up to 200 (1 + F), w_2 from 400 (1 - F)), so near the
// frequencies they share two resonant factors vary at once. Oracle for the certified
// variation: the check before the factor bound (hull refinement on boxes of w, every
// probe with the full budget) certified 0.409 for this design; the certificate must
// reach at least that with each probe's hundredth of the budget, and every sampled
// member of the certified box (a grid, plus the diagonal w_1 = w_2 where the two
// resonances coincide) must be stable.
TEST(LightlyDamped, OverlappingRangesCertifiedVariationAtLeastTheHullRefinements) {
  const ClosedLoop loop = lightly_damped_n3();
  const VariationResult cv = certified_variation(loop, {200, 400, 600}, RobustOptions{}, 0.0, -1.0);
  EXPECT_GE(cv.value, 0.409);
  EXPECT_LE(cv.probes, 10);
  const std::vector<Disturbance> d = ranges(loop, cv.value);
  int checked = 0;
  auto stable = [&](double w1, double w2, double w3) {
    ObserverDesign m = loop.design();
    m.resonances[0].omega = w1;
    m.resonances[1].omega = w2;
    m.resonances[2].omega = w3;
    ++checked;
    return closed_loop_poles(ClosedLoop(loop.structure(), m)).stable;
  };
  for (int i = 0; i <= 16; ++i)
    for (int j = 0; j <= 16; ++j)
      for (int k = 0; k <= 2; ++k) {
        const double w1 = d[0].min + (d[0].max - d[0].min) * i / 16, w2 = d[1].min + (d[1].max - d[1].min) * j / 16;
        EXPECT_TRUE(stable(w1, w2, d[2].min + (d[2].max - d[2].min) * k / 2)) << w1 << " " << w2;
      }
  ASSERT_LT(d[1].min, d[0].max);  // the ranges overlap
  for (int i = 0; i <= 200; ++i) {
    const double w = d[1].min + (d[0].max - d[1].min) * i / 200;
    EXPECT_TRUE(stable(w, w, 600.0)) << w;
    EXPECT_TRUE(stable(w, w * (1 + 1e-3), d[2].max)) << w;
  }
  EXPECT_GT(checked, 1000);
  // One probe as the bisection runs it at +-40.9 %: certified, and the joint bound (not
  // the factor bound alone) covers part of the band the two resonances share.
  RobustOptions probe = quick();
  probe.random_members = 0;
  probe.witness_search = false;
  probe.max_tests = 2000;
  probe.max_box_splits = 200;
  const RobustResult r = check_family(loop, ranges(loop, 0.409), probe);
  ASSERT_EQ(r.verdict, Verdict::robustly_stable) << r.reason;
  EXPECT_GT(r.coverage.joint_intervals, 0u);
  EXPECT_LE(r.coverage.tests, 2000u);
}

// Soundness where the joint bound works: beyond the certified range the same design
// has unstable members (the two lightly damped resonances together near 140 rad/s at
// +-65 %, found here by a dense scan of the diagonal w_1 = w_2); the check must not
// certify that family, whatever the budget.
TEST(LightlyDamped, OverlappingRangesWithAnUnstableMemberAreNotCertified) {
  const ClosedLoop loop = lightly_damped_n3();
  const std::vector<Disturbance> d = ranges(loop, 0.65);
  bool unstable = false;
  for (int i = 0; i <= 400 && !unstable; ++i) {
    const double w = d[1].min + (d[0].max - d[1].min) * i / 400;
    for (double w3 : {d[2].min, 600.0, d[2].max}) {
      ObserverDesign m = loop.design();
      m.resonances[0].omega = m.resonances[1].omega = w;
      m.resonances[2].omega = w3;
      unstable = unstable || test::routh_rhp_count(ClosedLoop(loop.structure(), m).characteristic_polynomial()) >= 1;
    }
  }
  ASSERT_TRUE(unstable) << "the scan found no unstable member at +-65 %";
  RobustOptions o = quick();
  o.max_tests = 20000;
  const RobustResult r = check_family(loop, d, o);
  EXPECT_NE(r.verdict, Verdict::robustly_stable) << r.reason;
  RobustOptions no_search = o;
  no_search.witness_search = false;
  no_search.random_members = 0;
  EXPECT_NE(check_family(loop, d, no_search).verdict, Verdict::robustly_stable);
}

// Two lightly damped resonances that may coincide: w1 in [240, 260], w2 in [200, 300].
// Where w2 is close to w1 the closed loop is unstable; the vertices are stable, so only
// the search in the uncovered band can produce the witness.
TEST(UnstableMember, FoundInsideTheBoxWithItsWitness) {
  ObserverDesign d;
  d.omega_o = 300;
  d.resonances = {{250, 3.0, 1e-3}, {220, 3.0, 1e-3}};
  const ClosedLoop loop(vcm_structure(), d);
  ASSERT_TRUE(closed_loop_poles(loop).stable);
  auto unstable = [&](double w1, double w2) {
    ObserverDesign m = d;
    m.resonances[0].omega = w1;
    m.resonances[1].omega = w2;
    return test::routh_rhp_count(ClosedLoop(vcm_structure(), m).characteristic_polynomial()) >= 1;
  };
  // The premises, by Routh-Hurwitz: stable vertices, an unstable member w1 = w2 = 250.
  for (double w1 : {240.0, 260.0})
    for (double w2 : {200.0, 300.0}) ASSERT_FALSE(unstable(w1, w2)) << w1 << " " << w2;
  ASSERT_TRUE(unstable(250.0, 250.0));
  const std::vector<Disturbance> box = {{250, 240, 260}, {220, 200, 300}};
  RobustOptions o = quick();
  o.random_members = 0;
  const RobustResult r = check_family(loop, box, o);
  ASSERT_EQ(r.verdict, Verdict::not_robust) << r.reason;
  ASSERT_TRUE(r.counter_example.has_value());
  EXPECT_EQ(r.counter_example->source, "search");
  const std::vector<double>& w = r.counter_example->omega;
  EXPECT_TRUE(unstable(w[0], w[1])) << w[0] << " " << w[1];
  EXPECT_GE(w[0], 240.0);
  EXPECT_LE(w[0], 260.0);
  EXPECT_GE(w[1], 200.0);
  EXPECT_LE(w[1], 300.0);
  ASSERT_TRUE(r.worst_case.has_value());
  EXPECT_EQ(r.worst_case->source, "counter_example");
  EXPECT_EQ(r.worst_case->omega, w);
  EXPECT_GT(r.worst_case->spectral_abscissa, 0.0);
}

void expect_same(const RobustResult& a, const RobustResult& b) {
  EXPECT_EQ(a.verdict, b.verdict);
  EXPECT_EQ(a.reason, b.reason);
  EXPECT_EQ(a.coverage.tests, b.coverage.tests);
  EXPECT_EQ(a.coverage.intervals, b.coverage.intervals);
  EXPECT_EQ(a.coverage.factor_intervals, b.coverage.factor_intervals);
  EXPECT_EQ(a.coverage.box_splits, b.coverage.box_splits);
  EXPECT_EQ(a.coverage.gaps, b.coverage.gaps);
  EXPECT_EQ(a.coverage.gap_causes, b.coverage.gap_causes);
  EXPECT_EQ(a.min_margin, b.min_margin);
  EXPECT_EQ(a.critical_frequency, b.critical_frequency);
  EXPECT_EQ(a.members_checked, b.members_checked);
  EXPECT_EQ(a.counter_example.has_value(), b.counter_example.has_value());
  if (a.counter_example && b.counter_example) {
    EXPECT_EQ(a.counter_example->omega, b.counter_example->omega);
  }
  ASSERT_EQ(a.worst_case.has_value(), b.worst_case.has_value());
  if (a.worst_case) {
    EXPECT_EQ(a.worst_case->omega, b.worst_case->omega);
  }
  EXPECT_EQ(a.certified_variation, b.certified_variation);
}

TEST(Jobs, ResultsDoNotDependOnTheThreadCount) {
  // A certified family, a family whose test budget runs out part way (the budget is
  // shared across the frequency intervals in frequency order), and the built unstable one.
  RobustOptions o = quick();
  const ClosedLoop n4 = lightly_damped_n4();
  RobustOptions tight = o;
  tight.max_tests = 60;
  ObserverDesign d;
  d.omega_o = 300;
  d.resonances = {{250, 3.0, 1e-3}, {220, 3.0, 1e-3}};
  const ClosedLoop pair(vcm_structure(), d);
  RobustOptions search = o;
  search.random_members = 0;
  search.max_tests = 5000;
  const std::vector<Disturbance> pair_box = {{250, 240, 260}, {220, 200, 300}};
  for (int jobs : {2, 3}) {
    RobustOptions one = o, many = o;
    one.jobs = 1;
    many.jobs = jobs;
    expect_same(check_family(n4, ranges(n4, 0.1), one), check_family(n4, ranges(n4, 0.1), many));
    one = tight;
    many = tight;
    one.jobs = 1;
    many.jobs = jobs;
    const RobustResult a = check_family(n4, ranges(n4, 0.1), one);
    EXPECT_EQ(a.verdict, Verdict::inconclusive);
    EXPECT_FALSE(a.coverage.uncovered.empty());
    expect_same(a, check_family(n4, ranges(n4, 0.1), many));
    one = search;
    many = search;
    one.jobs = 1;
    many.jobs = jobs;
    expect_same(check_family(pair, pair_box, one), check_family(pair, pair_box, many));
  }
  // With the bisection for certified_variation too (published design).
  RobustOptions cv;
  cv.jobs = 1;
  const RobustResult a = check_family(test::vcm_loop(), with_variation(test::vcm_nominal(), 0.1), cv);
  cv.jobs = 2;
  expect_same(a, check_family(test::vcm_loop(), with_variation(test::vcm_nominal(), 0.1), cv));
}

TEST(BudgetRule, InconclusiveNamesTheBandAndTheBudget) {
  const ClosedLoop loop = lightly_damped_n3();
  RobustOptions o = quick();
  o.max_tests = 40;
  const RobustResult r = check_family(loop, ranges(loop, 0.1), o);
  ASSERT_EQ(r.verdict, Verdict::inconclusive) << r.reason;
  ASSERT_FALSE(r.coverage.uncovered.empty());
  const UncoveredBand& b = r.coverage.uncovered.front();
  EXPECT_LT(b.from, b.to);
  EXPECT_NE(std::find(b.causes.begin(), b.causes.end(), GapCause::test_budget), b.causes.end());
  EXPECT_NE(r.reason.find("max_tests 40"), std::string::npos) << r.reason;
  EXPECT_EQ(r.coverage.tests, 40u);
  // Every gap lies in a band; the bands are disjoint and ordered.
  for (std::size_t i = 0; i < r.coverage.gaps.size(); ++i) {
    bool in = false;
    for (const auto& band : r.coverage.uncovered) in = in || (r.coverage.gaps[i].first >= band.from && r.coverage.gaps[i].second <= band.to);
    EXPECT_TRUE(in) << i;
  }
  for (std::size_t i = 1; i < r.coverage.uncovered.size(); ++i) EXPECT_GT(r.coverage.uncovered[i].from, r.coverage.uncovered[i - 1].to);
}

}  // namespace
}  // namespace rgeso::robust
