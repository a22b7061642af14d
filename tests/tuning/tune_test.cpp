// The tuner of (52): derivative check, VCM results, determinism, the independent
// re-check, infeasible specs and unstable starts.
#include "tuning/tune.h"

#include <gtest/gtest.h>

#include <cmath>

#include "algebra/errors.h"
#include "tuning/local_solver.h"
#include "tuning/problem.h"
#include "vcm_fixture.h"

namespace rgeso::tuning {
namespace {

FiniteProblem finite(const Problem& pb, const std::vector<double>& hinf_freqs) {
  FiniteProblem fp;
  fp.problem = &pb;
  fp.gains = pb.point_constraints();
  for (double w : hinf_freqs) fp.gains.push_back({ConstraintKind::hinf, -1, w, pb.hinf_db(), 0.0});
  fp.gains.push_back({ConstraintKind::hinf, -1, 918.0, pb.hinf_db(), 0.02});  // a tracked peak
  fp.pole_peaks = true;
  fp.stability = true;
  fp.stability_target = -1e-3;
  fp.lower = pb.lower();
  fp.upper = pb.upper(6.6e4);
  return fp;
}

void expect_meets_spec(const Result& r) {
  ASSERT_EQ(r.status, Status::optimal) << r.message;
  ASSERT_TRUE(r.has_design);
  ASSERT_TRUE(r.analysis.has_value());
  EXPECT_TRUE(r.analysis->poles.stable);
  for (const auto& c : r.constraints) {
    EXPECT_TRUE(c.satisfied) << to_string(c.kind) << "[" << c.index << "] = " << c.value << " > " << c.limit;
    if (c.in_db) {
      EXPECT_LE(c.value, c.limit + kConstraintToleranceDb) << to_string(c.kind) << "[" << c.index << "]";
    }
  }
}

// Gradients: closed form (log_abs_gdy, implicit-function pole derivative) against
// central differences, and Ipopt's own derivative checker on the same finite problem.
TEST(TuningDerivatives, MatchCentralDifferencesAndIpoptChecker) {
  const Problem pb(test::vcm_structure(), {200, 400, 600}, test::vcm_spec());
  const FiniteProblem fp = finite(pb, {100, 300, 700, 1500, 4000});
  for (const ObserverDesign& d : {test::table4_design(), ObserverDesign{2500, {{200, 3e3, 40}, {400, 1e6, 3e4}, {600, 1e6, 150}}}}) {
    const std::vector<double> x = pb.variables(d);
    std::vector<double> g, jac;
    fp.evaluate(x, g, &jac);
    const std::size_t n = x.size();
    for (std::size_t i = 0; i < n; ++i) {
      const double h = 1e-6;
      std::vector<double> xp = x, xm = x, gp, gm;
      xp[i] += h;
      xm[i] -= h;
      fp.evaluate(xp, gp, nullptr);
      fp.evaluate(xm, gm, nullptr);
      for (std::size_t j = 0; j < g.size(); ++j) {
        const double fd = (gp[j] - gm[j]) / (2 * h);
        // Central differences of dB values: error ~ h^2 f''' + eps f / h ~ 1e-8 absolute.
        EXPECT_NEAR(jac[j * n + i], fd, 1e-5 + 1e-5 * std::abs(fd)) << "constraint " << j << ", variable " << i;
      }
    }
    const DerivativeCheck c = check_derivatives(fp, x);
    EXPECT_TRUE(c.ran) << c.log;
    EXPECT_EQ(c.errors, 0) << c.log;
  }
}

// The Sec. 6 spec without a design: a verified design meeting all of (52).
TEST(TuneVcm, FullSpecMeetsEveryConstraint) {
  const Result r = tune(test::vcm_structure(), test::vcm_disturbances(), test::vcm_spec(), std::nullopt);
  expect_meets_spec(r);
  // Numbers to beat (issue 3): SciPy SLSQP x200 reached 7816, differential evolution 4200.
  EXPECT_LT(r.design.omega_o, 4200.0);
  EXPECT_GE(r.design.omega_o, 300.0 * (1 - 1e-9));
  EXPECT_GT(r.global_evaluations, 0);
  EXPECT_GE(r.starts_tried, 1);
  // P_2, P_3, which the published Table 4 design misses (-63 to -65 dB instead of -80 dB,
  // docs/tuning.md), now hold.
  int band = 0;
  for (const auto& c : r.constraints)
    if (c.kind == ConstraintKind::band_low || c.kind == ConstraintKind::band_high) {
      ++band;
      EXPECT_LE(c.value, -80.0 + kConstraintToleranceDb);
    }
  EXPECT_EQ(band, 6);
}

// Without P_i: at most the paper's 712.19 and SciPy multistart's 484.4 (to its printed
// digit: the verified optimum of that basin is 484.45, the H-inf peak there being -40.000
// dB; w_o = 484.4 would exceed M by 0.0009 dB).
TEST(TuneVcm, WithoutBandBeatsPaperAndSciPy) {
  const Result r = tune(test::vcm_structure(), test::vcm_disturbances(), test::vcm_spec(false), std::nullopt);
  expect_meets_spec(r);
  EXPECT_LE(r.design.omega_o, 712.19);
  EXPECT_LE(r.design.omega_o, 484.4 + 0.1);
}

TEST(TuneVcm, SameConfigSameDesign) {
  TuningOptions o;
  o.seed = 7;
  const Result a = tune(test::vcm_structure(), test::vcm_disturbances(), test::vcm_spec(false), std::nullopt, o);
  const Result b = tune(test::vcm_structure(), test::vcm_disturbances(), test::vcm_spec(false), std::nullopt, o);
  ASSERT_EQ(a.status, b.status);
  ASSERT_EQ(a.has_design, b.has_design);
  EXPECT_EQ(a.design.omega_o, b.design.omega_o);  // bitwise: fixed seeds, no timing dependence
  for (std::size_t i = 0; i < a.design.resonances.size(); ++i) {
    EXPECT_EQ(a.design.resonances[i].zeta_n, b.design.resonances[i].zeta_n);
    EXPECT_EQ(a.design.resonances[i].zeta_d, b.design.resonances[i].zeta_d);
  }
  EXPECT_EQ(a.evaluations, b.evaluations);
  EXPECT_EQ(a.attempts.size(), b.attempts.size());
}

// The re-check is independent of what the optimiser saw: Ipopt on an H-inf set of a few
// frequencies converges to a design whose true peak (between those points) violates M.
TEST(TuneRecheck, CatchesHinfPeakBetweenGridPoints) {
  const Problem pb(test::vcm_structure(), {200, 400, 600}, test::vcm_spec(false));
  FiniteProblem fp;
  fp.problem = &pb;
  fp.gains = pb.point_constraints();
  for (double w : {100.0, 1e4}) fp.gains.push_back({ConstraintKind::hinf, -1, w, pb.hinf_db(), 0.0});
  fp.stability = true;
  fp.stability_target = -1e-3;
  fp.lower = pb.lower();
  fp.upper = pb.upper(6.6e4);
  TuningOptions o;
  o.max_iterations = 1000;
  const LocalResult lr = solve_local(fp, pb.variables(test::table4_design()), o, 30.0);
  ASSERT_TRUE(lr.converged) << lr.status;
  EXPECT_LE(lr.max_constraint, 1e-6);  // every constraint Ipopt saw holds
  const ClosedLoop loop = pb.loop(lr.x);
  const auto cs = evaluate_constraints(loop, analyse(loop), pb.spec(), pb.omegas());
  bool hinf_violated = false;
  for (const auto& c : cs)
    if (c.kind == ConstraintKind::hinf) {
      hinf_violated = !c.satisfied;
      EXPECT_GT(c.frequency, 100.0);
      EXPECT_LT(c.frequency, 1e4);
    }
  EXPECT_TRUE(hinf_violated) << "w_o = " << std::exp(lr.x[0]);
  EXPECT_FALSE(all_satisfied(cs));
  // The exchange method finds that peak and tunes it away.
  EXPECT_FALSE(gdy_peaks_above(loop, pb.hinf_db()).empty());
}

// Stability margin 500 rad/s: the control law's own poles (s^2 + k2 s + k1, -102 and
// -4376) stay near -102 whatever the observer does, so (52) has no solution.
TEST(TuneInfeasible, ReportsLeastViolatingDesignAndViolations) {
  Spec sp = test::vcm_spec(false);
  sp.stability_margin = 500;
  TuningOptions o;
  o.global_evaluations = 1500;
  const Result r = tune(test::vcm_structure(), test::vcm_disturbances(), sp, std::nullopt, o);
  ASSERT_EQ(r.status, Status::infeasible) << r.message;
  ASSERT_TRUE(r.has_design);
  bool stability_named = false;
  for (const auto& c : r.constraints)
    if (c.kind == ConstraintKind::stability) {
      EXPECT_FALSE(c.satisfied);
      EXPECT_GT(c.value, -500.0);
      stability_named = true;
    }
  EXPECT_TRUE(stability_named);
  EXPECT_NE(r.message.find("stability"), std::string::npos) << r.message;
}

TEST(TuneStart, UnstableStartStillTunes) {
  ObserverDesign start;
  start.omega_o = 300;
  start.resonances = {{200, 1e6, 1e-3}, {400, 1e6, 1e-3}, {600, 1e6, 1e-3}};
  const ClosedLoop l0(test::vcm_structure(), start);
  ASSERT_FALSE(closed_loop_poles(l0).stable);
  TuningOptions o;
  o.global_evaluations = 0;  // the config's design is the only start
  o.role_moves = 0;
  const Result r0 = tune(test::vcm_structure(), test::vcm_disturbances(), test::vcm_spec(false), start, o);
  ASSERT_FALSE(r0.attempts.empty());
  EXPECT_EQ(r0.attempts.front().origin, "config");
  const Result r = tune(test::vcm_structure(), test::vcm_disturbances(), test::vcm_spec(false), start);
  expect_meets_spec(r);
}

TEST(TuneOptions, ValidateNamesTheField) {
  TuningOptions o;
  EXPECT_NO_THROW(o.validate());
  o.starts = 0;
  try {
    o.validate();
    FAIL();
  } catch (const InvalidArgument& e) {
    EXPECT_EQ(e.field(), "tuning.starts");
  }
  o = TuningOptions{};
  o.backoff_db = 0.5;
  EXPECT_THROW(o.validate(), InvalidArgument);
  EXPECT_THROW(global_algorithm_from_string("simplex"), InvalidArgument);
  EXPECT_EQ(global_algorithm_from_string("isres"), GlobalAlgorithm::isres);
}

}  // namespace
}  // namespace rgeso::tuning
