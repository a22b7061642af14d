// The tracking campaign (simulation/campaign.h). Oracles: order statistics of a known
// list (distribution), the campaign's own definitions checked run by run (targets inside
// the range and the step fraction, the ramp's duration from its rate, the attenuation
// lost = after-settling minus fixed at the truth), and reproducibility from the seed.
#include <gtest/gtest.h>

#include <cmath>

#include "algebra/errors.h"
#include "implementation/controller.h"
#include "simulation/campaign.h"
#include "../test_util.h"
#include "../vcm_fixture.h"

namespace rgeso {
namespace {

TEST(CampaignDistribution, OrderStatisticsOfAKnownList) {
  const simulation::Distribution d = simulation::distribution({5, 1, 4, 2, 3, 10, 9, 8, 7, 6, NAN});
  EXPECT_EQ(d.count, 10u);  // NaN left out
  EXPECT_EQ(d.min, 1);
  EXPECT_EQ(d.max, 10);
  EXPECT_EQ(d.median, 5.5);
  EXPECT_EQ(d.p90, 9);  // nearest rank: ceil(0.9 * 10) = 9th
  // No value (none finite): no order statistics (NaN, null in the report).
  const simulation::Distribution e = simulation::distribution({NAN});
  EXPECT_EQ(e.count, 0u);
  EXPECT_TRUE(std::isnan(e.min) && std::isnan(e.median) && std::isnan(e.p90) && std::isnan(e.max));
}

TEST(Campaign, RunsFollowTheirDefinitionAndTheSeed) {
  const ClosedLoop loop = test::vcm_loop();
  const auto c = implementation::discretise(loop, 1e-4, implementation::DiscretisationMethod::tustin, 1);
  simulation::SimulationOptions o;
  o.duration_s = 1.0;
  o.anf_method = estimation::Method::sgn;
  estimation::AnfOptions a;
  a.sample_time = 5e-4;
  a.lambda_0 = a.lambda_inf = a.gamma_0 = a.gamma_inf = 0.986;
  a.p_0 = 0.01;
  simulation::CampaignOptions co;
  co.runs = 4;
  co.noise_std = {1e-6, 1e-4};
  const auto ranges = test::vcm_disturbances();
  const simulation::CampaignResult r = simulation::campaign(loop, c, ranges, o, a, co);
  ASSERT_EQ(r.runs.size(), 8u);
  ASSERT_EQ(r.levels.size(), 2u);
  for (const simulation::CampaignRun& run : r.runs) {
    const Disturbance& d = ranges[run.disturbance];
    const simulation::Change& ch = run.figures.change;
    EXPECT_EQ(ch.from, d.frequency);
    EXPECT_GE(ch.to, d.min);
    EXPECT_LE(ch.to, d.max);
    EXPECT_LE(std::abs(ch.to - ch.from), co.step_fraction * d.frequency + 1e-9);
    EXPECT_GE(std::abs(ch.to - ch.from), 0.2 * co.step_fraction * d.frequency - 1e-9);
    if (ch.kind == simulation::ChangeKind::ramp) {
      EXPECT_NEAR((ch.end_s - ch.time_s) * co.ramp_rate, std::abs(ch.to - ch.from), 1e-9);
    }
    ASSERT_TRUE(run.fixed_true_db);
    if (run.figures.attenuation_db) {
      ASSERT_TRUE(run.lost_db);
      EXPECT_DOUBLE_EQ(*run.lost_db, *run.figures.attenuation_db - *run.fixed_true_db);
    }
  }
  std::size_t settled = 0;
  for (const auto& l : r.levels) settled += l.settled;
  EXPECT_EQ(settled, 8u);  // the tracking set settles every step and ramp of <= 10 %
  // The same seed gives the same campaign.
  const simulation::CampaignResult again = simulation::campaign(loop, c, ranges, o, a, co);
  for (std::size_t k = 0; k < r.runs.size(); ++k) {
    EXPECT_EQ(again.runs[k].figures.change.to, r.runs[k].figures.change.to);
    EXPECT_EQ(again.runs[k].figures.settling_time_s, r.runs[k].figures.settling_time_s);
  }
  co.runs = 0;
  EXPECT_THROW(simulation::campaign(loop, c, ranges, o, a, co), InvalidArgument);
}

}  // namespace
}  // namespace rgeso
