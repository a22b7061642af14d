// Margin goals binding where the tuner has to follow them far from its start
// (docs/tuning.md, "Goals"): the disk margin of GESO loops with q = 2 on the VCM plant,
// whose |S - 1/2| peak moves with w_o by a factor 2-3 between the start and the optimum,
// and the delay margin of a GESO (n_o = 2, q = 2) in the range of w_o where it grows.
// Each has one variable (w_o), so the reference is brute force: a dense scan of w_o on the
// analysed margins (lti's adaptive sampling, not the tuner's surrogate) for the first
// feasible w_o, refined by bisection on the same analysis.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>

#include "observer/analysis.h"
#include "test_util.h"
#include "tuning/tune.h"
#include "vcm_fixture.h"

namespace rgeso::tuning {
namespace {

using test::Close;

struct Case {
  std::string name;
  int n_o;                // GESO plant states in the observer (m = 1, q = 2)
  double omega_min;       // spec.omega_min: where the search starts
  double factor;          // the goal's limit is the margin at factor * omega_min
  ConstraintKind kind;    // disk_margin or delay_margin
  bool every_start = true;  // every start reaches the optimum (the margin grows with w_o from omega_min)
};

double margin_of(ConstraintKind kind, const LoopAnalysis& a) {
  if (kind == ConstraintKind::disk_margin) return a.disk_margin.alpha;
  return a.margins.delay_margin_s.value_or(0.0);
}

void set_limit(Spec& sp, ConstraintKind kind, double v) {
  if (kind == ConstraintKind::disk_margin)
    sp.disk_margin_min = v;
  else
    sp.delay_margin_min_s = v;
}

// The brute-force reference and the tuned design of one case.
void check_binding(const Case& c) {
  SCOPED_TRACE(c.name);
  const LoopStructure st = test::vcm_structure(ObserverType::geso, c.n_o, 1);
  ASSERT_EQ(st.q, 2);
  auto analysis_at = [&](double wo) {
    ObserverDesign d;
    d.omega_o = wo;
    const ClosedLoop loop(st, d);
    return std::make_pair(loop, analyse(loop));
  };
  const double target = c.factor * c.omega_min, top = 1e6;
  Spec sp;
  sp.omega_min = c.omega_min;
  // The goal's own criterion on the analysis (no tolerance): stable and margin >= limit.
  const double limit = margin_of(c.kind, analysis_at(target).second);
  auto feasible = [&](double wo) {
    const LoopAnalysis a = analysis_at(wo).second;
    return a.poles.stable && margin_of(c.kind, a) >= limit;
  };
  // Dense scan (800 points over omega_min..1e6, 0.6 % apart) for the first feasible w_o.
  const int K = 800;
  double before = c.omega_min, first = 0.0;
  for (int i = 0; i <= K; ++i) {
    const double wo = c.omega_min * std::pow(top / c.omega_min, static_cast<double>(i) / K);
    if (feasible(wo)) {
      first = wo;
      break;
    }
    before = wo;
  }
  ASSERT_GT(first, c.omega_min) << "the goal does not bind";
  // Bisection between the last infeasible and the first feasible scanned w_o.
  double lo = before, hi = first;
  while (hi / lo - 1.0 > 1e-9) {
    const double mid = std::sqrt(lo * hi);
    (feasible(mid) ? hi : lo) = mid;
  }
  // target is feasible by construction (its margin is the limit), so the first feasible
  // w_o is at most target (to the analysis' accuracy).
  set_limit(sp, c.kind, limit);
  ASSERT_LE(hi, target * (1 + 1e-4)) << "brute force " << hi << ", constructed " << target;

  TuningOptions opt;
  opt.omega_o_max = top;
  const Result r = tune(st, {}, sp, std::nullopt, opt);
  std::string attempts;
  for (const auto& at : r.attempts)
    attempts += "\n  " + at.origin + " " + at.ipopt_status + " it " + std::to_string(at.iterations) + " rounds " +
                std::to_string(at.exchange_rounds) + " w_o " + std::to_string(at.design.omega_o) + " " + at.error;
  ASSERT_EQ(r.status, Status::optimal) << r.message << attempts;
  EXPECT_TRUE(Close(r.design.omega_o, hi, 1e-4)) << "tuned " << r.design.omega_o << ", brute force " << hi << attempts;
  // Robust tracking: every start (the global phase's, all at omega_min here) reaches the
  // optimum verified, none ends locally infeasible on a lost peak. A start abandoned
  // above the incumbent (User_Requested_Stop, docs/tuning.md) is not run to its end.
  for (const auto& at : r.attempts) {
    if (!c.every_start) break;
    if (at.ipopt_status == "User_Requested_Stop") continue;
    EXPECT_TRUE(at.verified) << at.origin << " " << at.ipopt_status << " " << at.error << attempts;
    EXPECT_TRUE(Close(at.design.omega_o, hi, 1e-4)) << at.origin << attempts;
  }
  bool active = false, found = false;
  for (const auto& v : r.constraints)
    if (v.kind == c.kind) {
      found = true;
      active = v.active && v.satisfied;
    }
  EXPECT_TRUE(found && active) << to_string(c.kind) << " should be the binding goal";
}

// GESO_1..3 of the VCM (n_o = 0, 1, 2 with m = 1, q = 2: position and velocity measured).
// Above the w_o where it is least, the disk margin grows with w_o, and its |S - 1/2|
// peak moves from about 5, 9 and 10 krad/s at omega_min to 13, 40 and 42 krad/s at the
// optimum. With a tracking bracket of 0.05 in ln w that did not follow the peak, these
// three ended `infeasible` (Infeasible_Problem_Detected after 20 exchange rounds).
TEST(GoalBinding, DiskMarginOfGesoWithQEqualTwoFollowsItsPeak) {
  check_binding({"GESO_1 disk margin", 0, 6000.0, 6.0, ConstraintKind::disk_margin});
  check_binding({"GESO_2 disk margin", 1, 15000.0, 10.0 / 3.0, ConstraintKind::disk_margin});
  check_binding({"GESO_3 disk margin", 2, 20000.0, 2.5, ConstraintKind::disk_margin});
}

// GESO_2 of the VCM from omega_min = 5000 rad/s: the disk margin first falls with w_o (to
// its least near 7 krad/s), then grows, and meets its value at 49 krad/s only there. A
// local solve from omega_min rightly ends locally infeasible (the margin's gradient points
// down the box); the structured phase's w_o ladder, ranked by short solves with the goal,
// starts one solve past the dip. Before the ladder this case ended `infeasible`.
TEST(GoalBinding, DiskMarginPastADipIsFoundByTheWoLadder) {
  check_binding({"GESO_2 disk margin past its dip", 1, 5000.0, 49000.0 / 5000.0, ConstraintKind::disk_margin, false});
}

// GESO_3 of the VCM: between w_o = 300 and about 1700 rad/s the observer's lag falls
// faster than the crossover rises, so the delay margin PM/w_c grows with w_o (0.353 ms at
// 300, 0.370 ms at 1700); the minimum w_o meeting DM >= DM(900) is 900.
TEST(GoalBinding, DelayMarginBindsWhereItGrowsWithTheObserverBandwidth) {
  check_binding({"GESO_3 delay margin", 2, 300.0, 3.0, ConstraintKind::delay_margin});
}

}  // namespace
}  // namespace rgeso::tuning
