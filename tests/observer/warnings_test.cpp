// robustness_warnings: the loop-shaping rules of thumb (PM >= 30 deg, modulus margin
// >= 0.5) on hand-built analyses, whose margins are the oracle. A negative phase margin
// is warned (the rule once compared |PM| with 30 deg, so PM = -40 deg passed).
#include <gtest/gtest.h>

#include "observer/warnings.h"

namespace rgeso {
namespace {

LoopAnalysis with_margins(std::optional<double> pm_deg, double sensitivity_peak) {
  LoopAnalysis a;
  a.margins.phase_margin_deg = pm_deg;
  a.margins.crossover_frequency = pm_deg ? std::optional<double>(1000.0) : std::nullopt;
  a.sensitivity_peak.gain = sensitivity_peak;
  a.sensitivity_peak.frequency = 2000.0;
  return a;
}

bool mentions(const std::vector<std::string>& w, const std::string& what) {
  for (const auto& s : w)
    if (s.find(what) != std::string::npos) return true;
  return false;
}

TEST(RobustnessWarnings, NegativePhaseMarginIsWarned) {
  const auto w = robustness_warnings(with_margins(-40.0, 1.0));
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("phase margin -40.00 deg"), std::string::npos) << w[0];
}

TEST(RobustnessWarnings, PhaseMarginAgainstThirtyDegrees) {
  EXPECT_TRUE(mentions(robustness_warnings(with_margins(29.9, 1.0)), "phase margin"));
  EXPECT_TRUE(mentions(robustness_warnings(with_margins(-29.9, 1.0)), "phase margin"));
  EXPECT_FALSE(mentions(robustness_warnings(with_margins(30.0, 1.0)), "phase margin"));
  EXPECT_FALSE(mentions(robustness_warnings(with_margins(45.0, 1.0)), "phase margin"));
  // No gain crossing: no phase margin to judge.
  EXPECT_TRUE(robustness_warnings(with_margins(std::nullopt, 1.0)).empty());
}

TEST(RobustnessWarnings, ModulusMarginAgainstOneHalf) {
  // ||S||_inf = 2.5: modulus margin 0.4, 20 log10 2.5 = 7.96 dB.
  const auto w = robustness_warnings(with_margins(60.0, 2.5));
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("min|1 + L| = 0.400"), std::string::npos) << w[0];
  EXPECT_NE(w[0].find("8.0 dB at 2000 rad/s"), std::string::npos) << w[0];
  // ||S||_inf = 2 is exactly 0.5: not below.
  EXPECT_TRUE(robustness_warnings(with_margins(60.0, 2.0)).empty());
  // Both rules broken: both warned, phase margin first.
  const auto both = robustness_warnings(with_margins(-40.0, 4.0));
  ASSERT_EQ(both.size(), 2u);
  EXPECT_TRUE(mentions({both[0]}, "phase margin"));
  EXPECT_TRUE(mentions({both[1]}, "modulus margin"));
}

}  // namespace
}  // namespace rgeso
