// Every change of a disturbance's frequency (simulation/changes.h). Oracle: estimate
// traces built in the test from known first-order responses, whose settling instant, ramp
// lag and attenuation the test computes in closed form.
#include <gtest/gtest.h>

#include <cmath>

#include "simulation/changes.h"
#include "../test_util.h"

namespace rgeso {
namespace {

using simulation::Change;
using simulation::ChangeKind;
using simulation::DisturbanceSignal;
using simulation::Interpolation;

TEST(ScheduleChanges, StepsRampsAndTheStart) {
  DisturbanceSignal s;
  s.times = {0.0, 1.0, 2.0, 3.0};
  s.frequencies = {200.0, 220.0, 220.0, 180.0};
  auto c = simulation::schedule_changes(s, 200.0);
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[0].kind, ChangeKind::step);
  EXPECT_EQ(c[0].time_s, 1.0);
  EXPECT_EQ(c[0].from, 200.0);
  EXPECT_EQ(c[0].to, 220.0);
  EXPECT_EQ(c[1].time_s, 3.0);
  EXPECT_EQ(c[1].to, 180.0);
  // A first frequency away from the start is a step at 0.
  c = simulation::schedule_changes(s, 210.0);
  ASSERT_EQ(c.size(), 3u);
  EXPECT_EQ(c[0].time_s, 0.0);
  EXPECT_EQ(c[0].from, 210.0);
  s.interpolation = Interpolation::linear;
  c = simulation::schedule_changes(s, 200.0);
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[0].kind, ChangeKind::ramp);
  EXPECT_EQ(c[0].time_s, 0.0);
  EXPECT_EQ(c[0].end_s, 1.0);
  EXPECT_EQ(c[1].time_s, 2.0);
  EXPECT_EQ(c[1].end_s, 3.0);
  EXPECT_TRUE(simulation::schedule_changes(DisturbanceSignal{}, 200.0).empty());
}

// The traces of one disturbance at T: a step 200 -> 220 at 1 s followed with time
// constant tau1, a ramp 220 -> 250 over [2, 3] s followed by a first-order lag tau2, and a
// step to 180 at 4 s that the estimate never reaches (it stays at 250). Residual = g d
// after each settling instant (g = 10^(-60/20)), 1 elsewhere.
TEST(MeasureChanges, SettlingLagAndAttenuationOfKnownTraces) {
  const double T = 1e-4, tau1 = 0.05, tau2 = 0.02, tol = 0.01, rate = 30.0;
  const std::size_t n = 50001;  // 5 s
  std::vector<double> t(n), w(n), use(n), res(n), d(n);
  const double g = std::pow(10.0, -60.0 / 20.0);
  // Settling instants in closed form: |use - w| = 20 exp(-(t - 1)/tau1) = tol 220;
  // after the ramp, the lag r tau2 (1 - e^{-1/tau2}) e^{-(t-3)/tau2} ... computed below.
  const double ts1 = tau1 * std::log(20.0 / (tol * 220.0));
  for (std::size_t k = 0; k < n; ++k) {
    const double tk = static_cast<double>(k) * T;
    t[k] = tk;
    d[k] = std::sin(200.0 * tk);
    if (tk < 1.0) {
      w[k] = 200.0;
      use[k] = 200.0;
    } else if (tk < 2.0) {
      w[k] = 220.0;
      use[k] = 220.0 - 20.0 * std::exp(-(tk - 1.0) / tau1);
    } else if (tk < 4.0) {
      // Ramp from 220 at rate r for 1 s; a first-order follower x' = (w - x)/tau2 lags by
      // e(s) = r tau2 (1 - e^{-s/tau2}) on the ramp and decays as e(1) e^{-(s-1)/tau2} after.
      const double s = tk - 2.0;
      w[k] = s < 1.0 ? 220.0 + rate * s : 250.0;
      const double e = s < 1.0 ? rate * tau2 * (1.0 - std::exp(-s / tau2))
                               : rate * tau2 * (1.0 - std::exp(-1.0 / tau2)) * std::exp(-(s - 1.0) / tau2);
      use[k] = w[k] - e;
    } else {
      w[k] = 180.0;
      use[k] = 250.0;
    }
    res[k] = std::abs(use[k] - w[k]) <= tol * w[k] && tk >= 1.0 + ts1 ? g * d[k] : d[k];
  }
  const std::vector<Change> changes{{1.0, 1.0, 200.0, 220.0, ChangeKind::step},
                                    {2.0, 3.0, 220.0, 250.0, ChangeKind::ramp},
                                    {4.0, 4.0, 250.0, 180.0, ChangeKind::step}};
  const auto f = simulation::measure_changes(changes, t, w, use, res, d, tol);
  ASSERT_EQ(f.size(), 3u);
  // Step: the first sample at or after 1 + ts1.
  ASSERT_TRUE(f[0].settled && f[0].settling_time_s);
  EXPECT_NEAR(*f[0].settling_time_s, ts1, T * 1.0001);
  EXPECT_GE(1.0 + *f[0].settling_time_s, 1.0 + ts1 - 1e-12);
  EXPECT_FALSE(f[0].max_lag);
  ASSERT_TRUE(f[0].attenuation_db);
  EXPECT_NEAR(*f[0].attenuation_db, -60.0, 1e-6);
  // Ramp: the lag r tau2 (1 - e^{-s/tau2}) relative to 220 + r s is largest... at the end
  // of the ramp here (the relative error grows with s: checked on the formula).
  double worst = 0.0;
  for (int k = 0; k <= 10000; ++k) {
    const double s = k * T;
    worst = std::max(worst, rate * tau2 * (1.0 - std::exp(-s / tau2)) / (220.0 + rate * s));
  }
  ASSERT_TRUE(f[1].max_lag);
  EXPECT_TRUE(test::Close(*f[1].max_lag, worst, 1e-9));
  // Always within 1 % on this ramp (0.6 / 220 < 1 %): settled from its start.
  ASSERT_TRUE(f[1].settled && f[1].settling_time_s);
  EXPECT_EQ(*f[1].settling_time_s, 0.0);
  // Never reached: not settled, no settling time, no attenuation.
  EXPECT_FALSE(f[2].settled);
  EXPECT_FALSE(f[2].settling_time_s);
  EXPECT_FALSE(f[2].attenuation_db);
}

TEST(MeasureChanges, LeavingTheBandRestartsTheClockAndNanIsOutside) {
  // In band, out for one sample at 0.5 s, in again: settling is measured from after the
  // excursion. A NaN at the end: not settled.
  const double T = 1e-3;
  const std::size_t n = 1001;
  std::vector<double> t(n), w(n, 100.0), use(n, 100.0), zero(n, 0.0), d(n, 1.0);
  for (std::size_t k = 0; k < n; ++k) t[k] = static_cast<double>(k) * T;
  use[500] = 102.0;
  const std::vector<Change> c{{0.2, 0.2, 90.0, 100.0, ChangeKind::step}};
  auto f = simulation::measure_changes(c, t, w, use, zero, d, 0.01);
  ASSERT_TRUE(f[0].settling_time_s);
  EXPECT_NEAR(*f[0].settling_time_s, 0.501 - 0.2, 1e-12);
  use[n - 1] = std::nan("");
  f = simulation::measure_changes(c, t, w, use, zero, d, 0.01);
  EXPECT_FALSE(f[0].settled);
}

}  // namespace
}  // namespace rgeso
