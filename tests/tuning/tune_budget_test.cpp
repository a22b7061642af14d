// tuning.max_seconds bounds the tuner: on the VCM with N = 9 disturbances (a problem that
// takes far longer than the budget) a 1 s budget ends the run soon after it, with status
// budget_ended and a message saying so, and the design reported (when there is one) is
// the one the re-check saw. The bound on the elapsed time is a correctness bound (no
// hang), generous for a loaded machine, not a speed target.
#include <gtest/gtest.h>

#include <chrono>

#include "tuning/tune.h"
#include "vcm_fixture.h"

namespace rgeso::tuning {
namespace {

// Nine harmonics of 200 rad/s (ranges +-10 %) with the full (52) spec: a long problem.
void nine_harmonics(std::vector<Disturbance>& d, Spec& sp) {
  sp.omega_min = 300;
  sp.hinf_db = -40;
  for (int i = 1; i <= 9; ++i) {
    const double w = 200.0 * i;
    d.push_back({w, 0.9 * w, 1.1 * w});
    sp.attenuation_db.push_back(-100);
    sp.band_db.push_back(-80);
    sp.band_fraction.push_back(0.02);
  }
}

TEST(TuneBudget, NineDisturbancesEndSoonAfterTheBudgetAndSaySo) {
  std::vector<Disturbance> d;
  Spec sp;
  nine_harmonics(d, sp);
  TuningOptions o;
  o.max_seconds = 1.0;
  const auto t0 = std::chrono::steady_clock::now();
  const Result r = tune(test::vcm_structure(), d, sp, std::nullopt, o);
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_LT(elapsed, 20.0 * o.max_seconds);
  EXPECT_EQ(r.status, Status::budget_ended) << r.message;
  EXPECT_TRUE(r.budget_ended);
  EXPECT_EQ(r.message.rfind("budget_ended: the time budget (tuning.max_seconds) ended", 0), 0u) << r.message;
  if (r.has_design) {
    // The reported constraints are the re-check of the reported design.
    ASSERT_TRUE(r.analysis.has_value());
    const ClosedLoop loop(test::vcm_structure(), r.design);
    const auto cs = evaluate_constraints(loop, analyse(loop), sp, design_frequencies(d, sp.design_frequencies));
    EXPECT_EQ(all_satisfied(cs), all_satisfied(r.constraints));
  }
}

// TuningOptions::stop ends the run as the budget's end does: asked to stop at the first
// progress report of the same long problem, with an ample budget, the tuner stops soon
// (status budget_ended, the message naming the caller's stop) and reports no more
// progress once stopped.
TEST(TuneBudget, CallersStopEndsTheRunEarly) {
  std::vector<Disturbance> d;
  Spec sp;
  nine_harmonics(d, sp);
  TuningOptions o;
  o.max_seconds = 600.0;
  int reports = 0;
  bool stopped = false;
  o.progress = [&](const Progress&) {
    ++reports;
    stopped = true;
  };
  o.stop = [&] { return stopped; };
  const auto t0 = std::chrono::steady_clock::now();
  const Result r = tune(test::vcm_structure(), d, sp, std::nullopt, o);
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_LT(elapsed, 60.0);  // a tenth of the budget: the stop, not the budget, ended it
  EXPECT_EQ(reports, 1);
  EXPECT_EQ(r.status, Status::budget_ended) << r.message;
  EXPECT_EQ(r.message.rfind("budget_ended: stopped by the caller", 0), 0u) << r.message;
}

TEST(TuneBudget, AmpleBudgetIsNotReportedAsEnded) {
  const Result r = tune(test::vcm_structure(), test::vcm_disturbances(), test::vcm_spec(false), std::nullopt);
  EXPECT_EQ(r.status, Status::optimal) << r.message;
  EXPECT_FALSE(r.budget_ended);
}

}  // namespace
}  // namespace rgeso::tuning
