// The margin goals of `tune` (docs/tuning.md, "Goals"): exact gradients of every goal
// against central differences (VCM, an n = 3 loop with q = 1), the re-check against a
// surrogate, each goal binding at the optimum of a one-variable (GESO) problem whose
// optimum a brute-force scan of w_o finds independently, infeasible goals and the robust
// certify-and-resolve loop.
#include <gtest/gtest.h>

#include <cmath>

#include "observer/analysis.h"
#include "test_util.h"
#include "tuning/local_solver.h"
#include "tuning/problem.h"
#include "tuning/tune.h"
#include "vcm_fixture.h"

namespace rgeso::tuning {
namespace {

using test::Close;

// An n = 3 plant 5e4 / ((s + 2)(s^2 + 30 s + 900)) with q = 1 (only y measured), an
// RGESO with n_o = 2, m = 1 and two resonances at 150 and 320 rad/s.
LoopStructure third_order_structure() {
  LoopStructure s;
  s.plant_num = Polynomial({5e4});
  s.plant_den = Polynomial({2.0, 1.0}) * Polynomial({900.0, 30.0, 1.0});
  s.b0 = 5e4;
  s.n = 3;
  s.q = 1;
  s.k = controller_gains_from_bandwidth(3, 60.0, 1.0);
  s.observer = ObserverType::rgeso;
  s.n_o = 2;
  s.m = 1;
  return s;
}

ObserverDesign third_order_design(double omega_o) {
  ObserverDesign d;
  d.omega_o = omega_o;
  d.resonances = {{150.0, 40.0, 3.0}, {320.0, 25.0, 2.0}};
  return d;
}

Spec goals_spec() {
  Spec sp;
  sp.omega_min = 100;
  sp.phase_margin_min_deg = 30;
  sp.gain_margin_min_db = 6;
  sp.delay_margin_min_s = 1e-4;
  sp.modulus_margin_min = 0.5;
  sp.disk_margin_min = 0.4;
  return sp;
}

// Central difference of f along x_k, step h (ln units): error O(h^2 f''').
template <class F>
double central(F f, std::vector<double> x, std::size_t k, double h) {
  x[k] += h;
  const double fp = f(x);
  x[k] -= 2 * h;
  const double fm = f(x);
  return (fp - fm) / (2 * h);
}

// Every goal's gradient (sensitivity points at the peaks and at fixed frequencies, and
// the crossing goals at every crossing) against central differences with h = 1e-6: the
// relative agreement is ~1e-7 where the function is smooth; tolerance 1e-4 with an
// absolute floor of 1e-5 of the gradient's scale.
void check_goal_gradients(const Problem& pb, const ObserverDesign& d) {
  const std::vector<double> x = pb.variables(d);
  const ClosedLoop loop = pb.loop(x);
  const LoopAnalysis a = analyse(loop);
  const std::size_t n = x.size();
  std::vector<GainPoint> points;
  for (ConstraintKind k : {ConstraintKind::modulus_margin, ConstraintKind::disk_margin}) {
    for (const auto& pk : response_peaks_above(loop, k, -1e9)) {
      points.push_back({k, -1, pk.frequency, 0.0, pk.halfwidth});
      // A following point started 0.1 in ln w off its peak with a bracket of 0.02: its
      // maximiser sits on an edge, so the value is the followed peak (GainPoint::follow).
      points.push_back({k, -1, pk.frequency * std::exp(0.1), 0.0, 0.02, true});
    }
    points.push_back({k, -1, 0.7 * a.grid[a.grid.size() / 2], 0.0, 0.0});
  }
  ASSERT_GT(points.size(), 2u);
  for (const GainPoint& p : points) {
    std::vector<double> g(n);
    Problem::point_gain_db(loop, p, g.data());
    double scale = 0.0;
    for (double v : g) scale = std::max(scale, std::abs(v));
    for (std::size_t k = 0; k < n; ++k) {
      const double fd = central([&](const std::vector<double>& y) { return Problem::point_gain_db(pb.loop(y), p, nullptr); }, x, k, 1e-6);
      EXPECT_TRUE(Close(g[k], fd, 1e-4, 1e-5 * scale)) << to_string(p.kind) << " at " << p.frequency << ", x_" << k;
    }
  }
  const std::vector<CrossingGoal> cgs = pb.crossing_goals(a.margins);
  ASSERT_FALSE(cgs.empty());
  for (const CrossingGoal& c : cgs) {
    std::vector<double> g(n);
    const CrossingValue v = Problem::crossing_goal(loop, c, g.data());
    ASSERT_TRUE(v.found) << to_string(c.kind) << " at " << c.frequency;
    double scale = 0.0;
    for (double e : g) scale = std::max(scale, std::abs(e));
    for (std::size_t k = 0; k < n; ++k) {
      const double fd = central([&](const std::vector<double>& y) { return Problem::crossing_goal(pb.loop(y), c, nullptr).g; }, x, k, 1e-6);
      EXPECT_TRUE(Close(g[k], fd, 1e-4, 1e-5 * scale)) << to_string(c.kind) << " at " << c.frequency << ", x_" << k;
    }
  }
}

TEST(Goals, GradientsMatchCentralDifferencesOnTheVcm) {
  const Problem pb(test::vcm_structure(), {200, 400, 600}, goals_spec());
  check_goal_gradients(pb, test::table4_design());
  check_goal_gradients(pb, test::table4_design(3000.0));
}

TEST(Goals, GradientsMatchCentralDifferencesOnAThirdOrderLoopWithQEqualOne) {
  const Problem pb(third_order_structure(), {150, 320}, goals_spec());
  check_goal_gradients(pb, third_order_design(400.0));
}

// The crossing values are the real margins: PM and GM at the crossings that
// crossing_goals builds equal those of compute_margins.
TEST(Goals, CrossingValuesAreTheMarginsOfTheAnalysis) {
  const Problem pb(test::vcm_structure(), {200, 400, 600}, goals_spec());
  const ClosedLoop loop = test::vcm_loop();
  const LoopAnalysis a = analyse(loop);
  std::size_t gi = 0, pi = 0;
  for (const CrossingGoal& c : pb.crossing_goals(a.margins)) {
    const CrossingValue v = Problem::crossing_goal(loop, c, nullptr);
    ASSERT_TRUE(v.found);
    if (c.kind == ConstraintKind::phase_margin) {
      EXPECT_TRUE(Close(v.margin, a.margins.gain_crossings[gi++].phase_margin_deg, 1e-9, 1e-9));
    } else if (c.kind == ConstraintKind::gain_margin) {
      EXPECT_TRUE(Close(v.margin, a.margins.phase_crossings[pi++].gain_margin_db, 1e-9, 1e-9));
    }
  }
  EXPECT_EQ(gi, a.margins.gain_crossings.size());
  EXPECT_EQ(pi, a.margins.phase_crossings.size());
}

// A surrogate that has lost its crossing (bracket away from every crossing) says the
// goal holds (g = -1); the re-check (evaluate_constraints on a fresh analysis, what
// `tune` verifies every design with) evaluates the real margin and rejects the design.
TEST(Goals, RecheckRejectsADesignThatMeetsOnlyTheSurrogate) {
  Spec sp;
  sp.omega_min = 300;
  sp.phase_margin_min_deg = 85;  // the Table 4 design has PM 81.2 deg (Table 6)
  const Problem pb(test::vcm_structure(), {200, 400, 600}, sp);
  const ClosedLoop loop = test::vcm_loop();
  const LoopAnalysis a = analyse(loop);
  ASSERT_FALSE(a.margins.gain_crossings.empty());
  CrossingGoal stale{ConstraintKind::phase_margin, 0.5 * a.margins.gain_crossings.front().frequency, 0.05, 85.0};
  const CrossingValue v = Problem::crossing_goal(loop, stale, nullptr);
  EXPECT_FALSE(v.found);
  EXPECT_LT(v.g, 0.0);  // the surrogate is met
  const auto cs = evaluate_constraints(loop, a, sp, pb.omegas());
  bool rejected = false;
  for (const auto& c : cs)
    if (c.kind == ConstraintKind::phase_margin) {
      rejected = !c.satisfied;
      EXPECT_NEAR(c.value, 81.21, 0.01);  // Table 6, RGESO column
    }
  EXPECT_TRUE(rejected);
}

// A GESO has w_o as its only variable, so the optimum of "min w_o s.t. goal" is the
// smallest w_o >= omega_min meeting it: a scan of 400 log-spaced w_o (independent of the
// optimiser: analyse + evaluate_constraints) brackets it; `tune` must land in the bracket
// with the goal active. The limit is the margin at 3 omega_min, where it increases with
// w_o, so the goal binds.
struct BindingCase {
  const char* name;
  void (*set)(Spec&, double limit);
  double (*margin)(const LoopAnalysis&);
};

double smallest_pm(const LoopAnalysis& a) {
  double v = INFINITY;
  for (const auto& c : a.margins.gain_crossings) v = std::min(v, c.phase_margin_deg);
  return v;
}
double smallest_gm(const LoopAnalysis& a) {
  double v = INFINITY;
  for (const auto& c : a.margins.phase_crossings) v = std::min(v, std::abs(c.gain_margin_db));
  return v;
}
double modulus(const LoopAnalysis& a) { return 1.0 / a.sensitivity_peak.gain; }
double disk(const LoopAnalysis& a) { return a.disk_margin.alpha; }

TEST(Goals, EachGoalBindsWhereABruteForceScanPutsTheOptimum) {
  // GESO (n_o = 1, m = 1) on a lightly damped plant 1e4/(s^2 + 2 s + 100) with only y
  // measured (q = 1: the observer supplies the velocity) and k from (47): above w_o = 120
  // the observer's phase lag shrinks as w_o grows and PM, |GM|, the modulus and the disk
  // margin increase with w_o. The delay margin falls with w_o (the crossover moves up), so
  // it cannot bind a minimisation of w_o; its goal is checked for gradients above and for
  // infeasibility below.
  LoopStructure st;
  st.plant_num = Polynomial({1e4});
  st.plant_den = Polynomial({100.0, 2.0, 1.0});
  st.b0 = 1e4;
  st.n = 2;
  st.q = 1;
  st.k = controller_gains_from_bandwidth(2, 40.0, 0.7);
  st.observer = ObserverType::geso;
  st.n_o = 1;
  st.m = 1;
  const double omega_min = 120.0, top = 12000.0;
  const BindingCase cases[] = {
      {"phase_margin", [](Spec& s, double v) { s.phase_margin_min_deg = v; }, smallest_pm},
      {"gain_margin", [](Spec& s, double v) { s.gain_margin_min_db = v; }, smallest_gm},
      {"modulus_margin", [](Spec& s, double v) { s.modulus_margin_min = v; }, modulus},
      {"disk_margin", [](Spec& s, double v) { s.disk_margin_min = v; }, disk},
  };
  auto analysis_at = [&](double wo) {
    ObserverDesign d;
    d.omega_o = wo;
    const ClosedLoop loop(st, d);
    return std::make_pair(loop, analyse(loop));
  };
  for (const BindingCase& c : cases) {
    const double m_lo = c.margin(analysis_at(omega_min).second), m_star = c.margin(analysis_at(3 * omega_min).second);
    if (!(std::isfinite(m_star) && m_star > m_lo)) {
      ADD_FAILURE() << c.name << ": the margin does not grow with w_o here (" << m_lo << " -> " << m_star << ")";
      continue;
    }
    Spec sp;
    sp.omega_min = omega_min;
    c.set(sp, m_star);
    // Brute force: the first scanned w_o meeting every constraint.
    const int K = 400;
    double first = 0.0, before = omega_min;
    for (int i = 0; i <= K; ++i) {
      const double wo = omega_min * std::pow(top / omega_min, static_cast<double>(i) / K);
      const auto [loop, a] = analysis_at(wo);
      if (all_satisfied(evaluate_constraints(loop, a, sp, {}))) {
        first = wo;
        break;
      }
      before = wo;
    }
    ASSERT_GT(first, omega_min) << c.name << ": the goal does not bind";
    TuningOptions opt;
    opt.omega_o_max = top;
    const Result r = tune(st, {}, sp, std::nullopt, opt);
    std::string attempts;
    for (const auto& at : r.attempts)
      attempts += "\n  " + at.origin + " " + at.ipopt_status + " it " + std::to_string(at.iterations) + " rounds " +
                  std::to_string(at.exchange_rounds) + " w_o " + std::to_string(at.design.omega_o) + " verified " +
                  std::to_string(at.verified) + " " + at.error;
    ASSERT_EQ(r.status, Status::optimal) << c.name << ": " << r.message << attempts << "\nscan " << before << " " << first;
    EXPECT_GE(r.design.omega_o, before * (1 - 1e-9)) << c.name;
    EXPECT_LE(r.design.omega_o, first * (1 + 1e-9)) << c.name;
    bool active = false;
    for (const auto& v : r.constraints)
      if (to_string(v.kind) == std::string(c.name)) active = v.active && v.satisfied;
    EXPECT_TRUE(active) << c.name;
    EXPECT_TRUE(Close(r.design.omega_o, 3 * omega_min, 1e-4)) << c.name;  // the limit was the margin there
  }
}

// Goals no design can meet together with (52) end infeasible, naming the goal.
TEST(Goals, InfeasibleGoalIsNamedInTheMessage) {
  Spec sp = test::vcm_spec(/*band=*/false);
  sp.disk_margin_min = 1.99;  // |S - 1/2| <= 0.5025 at every w: |S| near 1 everywhere, no attenuation
  TuningOptions opt;  // a small search: every design misses the goal, the test needs only the verdict
  opt.global_evaluations = 300;
  opt.starts = 1;
  opt.role_moves = 0;
  opt.max_seconds = 600;  // the verdict, not the budget, is under test (a sanitizer build is 10x slower)
  const Result r = tune(test::vcm_structure(), test::vcm_disturbances(), sp, std::nullopt, opt);
  EXPECT_EQ(r.status, Status::infeasible) << r.message;
  EXPECT_NE(r.message.find("disk_margin"), std::string::npos) << r.message;
}

// The robust loop with a certifier reduced to one critical member (the member with the
// first resonance at 1.08 w_1), so that the oracle is that member's poles: it certifies a
// design when the member's abscissa is at most a threshold set between the plain solve's
// member abscissa and the tighter target the loop imposes (1.5 times further left, or the
// stability target for an unstable member). The plain solve's design fails it, the loop
// adds the member and re-solves, and an independent pole computation of the final design's
// member confirms the certificate.
TEST(Goals, RobustLoopCertifiesWhatThePlainSolveLeavesUncertified) {
  const LoopStructure st = test::vcm_structure();
  Spec sp = test::vcm_spec(/*band=*/false);
  TuningOptions opt;
  opt.global_evaluations = 600;
  opt.role_moves = 0;
  const std::vector<double> member = {216.0, 400.0, 600.0};
  auto member_abscissa = [&](const ObserverDesign& design) {
    ObserverDesign d = design;
    for (std::size_t i = 0; i < member.size(); ++i) d.resonances[i].omega = member[i];
    return closed_loop_poles(ClosedLoop(st, d)).spectral_abscissa;
  };
  const Result plain = tune(st, test::vcm_disturbances(), sp, std::nullopt, opt);
  ASSERT_EQ(plain.status, Status::optimal) << plain.message;
  const double a0 = member_abscissa(plain.design);
  const double threshold = a0 < 0.0 ? 1.25 * a0 : -0.5 * opt.stability_backoff;
  sp.robust_variation = 0.1;
  int calls = 0;
  const Certifier certify = [&](const ClosedLoop& loop) {
    ++calls;
    Certificate c;
    c.member_abscissa = member_abscissa(loop.design());
    c.certified = c.member_abscissa <= threshold;
    c.verdict = c.certified ? "robustly_stable" : "not_robust";
    c.member = member;
    return c;
  };
  const Result r = tune(st, test::vcm_disturbances(), sp, std::nullopt, opt, certify);
  ASSERT_TRUE(r.certificate.has_value());
  EXPECT_GE(r.robust_rounds, 2);
  ASSERT_EQ(r.status, Status::optimal) << r.message;
  EXPECT_TRUE(r.certificate->certified);
  EXPECT_LE(member_abscissa(r.design), threshold);
  EXPECT_EQ(calls, r.robust_rounds);
  EXPECT_GE(r.design.omega_o, plain.design.omega_o * (1 - 1e-6));  // a further constraint costs, never gains
}

}  // namespace
}  // namespace rgeso::tuning
