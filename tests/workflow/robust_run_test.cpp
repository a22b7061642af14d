// The robust-check workflow against the robust area's own functions and the paper:
//  - the families: +-F about the nominal frequencies, f_i (1 -+ F) computed here;
//  - the VCM's published design (Piao et al. 2024, Table 4): robustly stable at +-10 %
//    (Fig. 5), and a +-50 % family with an unstable vertex member whose characteristic
//    polynomial has a right half-plane root (Routh-Hurwitz, tests/robust/routh.h);
//  - the sweep's entries and the robust goal's certificate equal robust::check_family
//    run on the same families directly.
#include <gtest/gtest.h>

#include <cmath>

#include "robust/routh.h"
#include "vcm_fixture.h"
#include "workflow/robust_goal.h"
#include "workflow/robust_run.h"

namespace rgeso::workflow {
namespace {

using test::vcm_loop;
using test::vcm_nominal;

RobustRunOptions quick() {
  RobustRunOptions o;
  o.options.certify_variation = false;
  o.delay = false;
  return o;
}

TEST(RobustRun, RangesAreTheDisturbancesOrTheirVariation) {
  const std::vector<Disturbance> d = test::vcm_disturbances();
  const std::vector<Disturbance> same = robust_ranges(d, std::nullopt);
  ASSERT_EQ(same.size(), d.size());
  for (std::size_t i = 0; i < d.size(); ++i) {
    EXPECT_EQ(same[i].min, d[i].min);
    EXPECT_EQ(same[i].max, d[i].max);
  }
  const std::vector<Disturbance> v = robust_ranges(d, 0.25);
  for (std::size_t i = 0; i < d.size(); ++i) {
    EXPECT_DOUBLE_EQ(v[i].min, d[i].frequency * 0.75);
    EXPECT_DOUBLE_EQ(v[i].max, d[i].frequency * 1.25);
  }
}

TEST(RobustRun, SweepEntriesAreTheChecksOfTheirFamilies) {
  RobustRunOptions o = quick();
  o.variation = 0.1;
  o.sweep = {0.1, 0.5};
  const RobustRun run = run_robust(vcm_loop(), vcm_nominal(), o);
  // Fig. 5: the origin is outside the value sets at +-10 %.
  EXPECT_EQ(run.result.verdict, robust::Verdict::robustly_stable) << run.result.reason;
  EXPECT_TRUE(run.ok());
  ASSERT_EQ(run.sweep.size(), 2u);
  for (std::size_t k = 0; k < o.sweep.size(); ++k) {
    const robust::RobustResult direct =
        robust::check_family(vcm_loop(), robust::with_variation(vcm_nominal(), o.sweep[k]), o.options);
    EXPECT_EQ(run.sweep[k].verdict, direct.verdict) << "F = " << o.sweep[k];
    EXPECT_DOUBLE_EQ(run.sweep[k].min_margin, direct.min_margin);
  }
  EXPECT_EQ(run.sweep[1].verdict, robust::Verdict::not_robust);
  ASSERT_TRUE(run.sweep[1].counter_example.has_value());
  const Polynomial gc = vcm_loop(712.19, run.sweep[1].counter_example->omega).characteristic_polynomial();
  EXPECT_GE(test::routh_rhp_count(gc), 1);
  EXPECT_FALSE(run.delay.has_value());
  EXPECT_FALSE(run.monte_carlo.has_value());
}

TEST(RobustRun, NotRobustMainCheckIsNotOk) {
  RobustRunOptions o = quick();
  o.variation = 0.5;
  const RobustRun run = run_robust(vcm_loop(), vcm_nominal(), o);
  EXPECT_EQ(run.result.verdict, robust::Verdict::not_robust);
  EXPECT_FALSE(run.ok());
}

TEST(RobustGoal, CertificateIsTheCheckOverTheGoalBox) {
  Spec spec = test::vcm_spec();
  EXPECT_FALSE(certifier_of(spec, vcm_nominal(), {}));  // no robust goal: no certificate
  for (double F : {0.1, 0.5}) {
    spec.robust_variation = F;
    const std::vector<Disturbance> box = robust_goal_box(spec, vcm_nominal());
    for (std::size_t i = 0; i < box.size(); ++i) {
      EXPECT_DOUBLE_EQ(box[i].min, vcm_nominal()[i].frequency * (1 - F));
      EXPECT_DOUBLE_EQ(box[i].max, vcm_nominal()[i].frequency * (1 + F));
    }
    robust::RobustOptions ro;
    ro.certify_variation = false;
    const tuning::Certificate c = certifier_of(spec, vcm_nominal(), ro)(vcm_loop());
    const robust::RobustResult direct = robust::check_family(vcm_loop(), box, ro);
    EXPECT_EQ(c.certified, direct.verdict == robust::Verdict::robustly_stable) << "F = " << F;
    EXPECT_EQ(c.verdict, robust::to_string(direct.verdict));
    // The tuned design's check of `tune` is over the same box.
    EXPECT_EQ(check_tuned_design(vcm_loop(), &spec, vcm_nominal(), 0.0, ro).verdict, direct.verdict);
  }
  spec.robust_variation.reset();
  spec.robust_ranges = true;  // "ranges": the disturbances' own [min, max]
  const std::vector<Disturbance> box = robust_goal_box(spec, test::vcm_disturbances());
  EXPECT_DOUBLE_EQ(box[0].min, 180.0);
  EXPECT_DOUBLE_EQ(box[2].max, 660.0);
}

}  // namespace
}  // namespace rgeso::workflow
