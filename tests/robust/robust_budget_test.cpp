// The wall-time budget of the robust check (RobustOptions::max_seconds and deadline):
// a check whose budget has ended before the cover starts is `inconclusive` with the
// budget named in its reason, its uncovered bands carry the cause time_budget, and the
// same family with no budget is certified (so the verdict is the budget's doing). The
// certified variation stops at its last certified F (a certified lower bound).
#include <gtest/gtest.h>

#include <chrono>

#include "robust/robust_check.h"
#include "vcm_fixture.h"

namespace rgeso::robust {
namespace {

using Clock = std::chrono::steady_clock;

TEST(RobustBudget, EndedDeadlineGivesInconclusiveNamingTheBudget) {
  RobustOptions o;
  o.certify_variation = false;
  const auto family = with_variation(test::vcm_nominal(), 0.1);
  // Reference: without a budget the published design is certified at +-10 % (Figure 5).
  ASSERT_EQ(check_family(test::vcm_loop(), family, o).verdict, Verdict::robustly_stable);
  o.deadline = Clock::now();
  const RobustResult r = check_family(test::vcm_loop(), family, o);
  EXPECT_EQ(r.verdict, Verdict::inconclusive) << r.reason;
  EXPECT_TRUE(r.budget_ended);
  EXPECT_NE(r.reason.find("time budget ended"), std::string::npos) << r.reason;
  EXPECT_FALSE(r.coverage.certified);
  bool time_cause = false;
  for (const auto& b : r.coverage.uncovered)
    for (GapCause c : b.causes) time_cause = time_cause || c == GapCause::time_budget;
  EXPECT_TRUE(time_cause);
  EXPECT_FALSE(r.counter_example.has_value());  // a budget never invents an unstable member
}

TEST(RobustBudget, MaxSecondsAppliesAndTheEarlierEndWins) {
  RobustOptions o;
  const auto t0 = Clock::now();
  EXPECT_FALSE(check_deadline(o, t0).has_value());
  o.max_seconds = 2.0;
  ASSERT_TRUE(check_deadline(o, t0).has_value());
  EXPECT_NEAR(std::chrono::duration<double>(*check_deadline(o, t0) - t0).count(), 2.0, 1e-6);
  o.deadline = t0 + std::chrono::seconds(1);
  EXPECT_EQ(*check_deadline(o, t0), *o.deadline);
  o.deadline = t0 + std::chrono::seconds(5);
  EXPECT_NEAR(std::chrono::duration<double>(*check_deadline(o, t0) - t0).count(), 2.0, 1e-6);
  o.max_seconds = -1.0;
  EXPECT_THROW(o.validate(), InvalidArgument);
}

TEST(RobustBudget, CertifiedVariationStopsAtItsLastCertifiedValue) {
  RobustOptions o;
  // Reference: the full bisection without a budget.
  const VariationResult full = certified_variation(test::vcm_loop(), {200, 400, 600}, o);
  o.deadline = Clock::now();
  const VariationResult cut = certified_variation(test::vcm_loop(), {200, 400, 600}, o, 0.1);
  EXPECT_TRUE(cut.budget_ended);
  EXPECT_EQ(cut.probes, 0);
  EXPECT_EQ(cut.value, 0.1);  // the known certified lower end, nothing claimed beyond it
  EXPECT_LE(cut.value, full.value);
}

}  // namespace
}  // namespace rgeso::robust
