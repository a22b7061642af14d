// The anf requirement (every run of every supervised Table 2 case converges) and the
// prefilter's default edges, on hand-built inputs whose answers follow from the rules.
#include <gtest/gtest.h>

#include "estimation/prefilter_defaults.h"
#include "estimation/requirement.h"

namespace rgeso::estimation {
namespace {

ConvergenceResult row(bool supervision, std::size_t runs, std::size_t converged) {
  ConvergenceResult c{};
  c.method = Method::rlm;
  c.supervision = supervision;
  c.snr_db = 10.0;
  c.runs = runs;
  c.converged = converged;
  return c;
}

TEST(AnfRequirement, OnlySupervisedCasesCount) {
  CampaignResult r;
  EXPECT_TRUE(anf_requirement_met(r));  // nothing to fail
  r.results = {row(true, 100, 100), row(false, 100, 3)};
  EXPECT_TRUE(anf_requirement_met(r));  // an unsupervised failure is reported, not required
  EXPECT_TRUE(unconverged_supervised_cases(r).empty());
  r.results.push_back(row(true, 100, 99));
  r.results.push_back(row(true, 50, 0));
  EXPECT_FALSE(anf_requirement_met(r));
  const auto failed = unconverged_supervised_cases(r);
  ASSERT_EQ(failed.size(), 2u);
  EXPECT_EQ(failed[0], &r.results[2]);
  EXPECT_EQ(failed[1], &r.results[3]);
}

TEST(PrefilterDefaults, OctaveBeyondTheRangesBelowTheNyquistFrequency) {
  const FrequencyBounds b{{180.0, 360.0, 540.0}, {220.0, 440.0, 660.0}};
  EXPECT_DOUBLE_EQ(default_prefilter_low(b), 90.0);
  // dT = 1e-4 s: pi/dT = 31416 rad/s, far above 2 * 660.
  EXPECT_DOUBLE_EQ(default_prefilter_high(b, 1e-4), 1320.0);
  // dT = 2e-3 s: 0.9 pi/dT = 1413.7 rad/s; dT = 3e-3 s: 942.5 rad/s < 1320.
  EXPECT_DOUBLE_EQ(default_prefilter_high(b, 2e-3), 1320.0);
  EXPECT_DOUBLE_EQ(default_prefilter_high(b, 3e-3), 0.9 * 3.14159265358979323846 / 3e-3);
}

}  // namespace
}  // namespace rgeso::estimation
