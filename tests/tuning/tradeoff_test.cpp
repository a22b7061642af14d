// The trade-off sweep (tuning/tradeoff.h): goals found through Spec::visit, the sweep
// values, continuation against independent cold solves, the invariant that w_o cannot
// fall as a limit tightens, an analytic curve for a GESO (w_o = max(omega_min, root of
// (66))) and infeasible limits marked as such.
#include "tuning/tradeoff.h"

#include <gtest/gtest.h>

#include "algebra/errors.h"
#include "comparison/geso.h"
#include "vcm_fixture.h"

namespace rgeso::tuning {
namespace {

TEST(TradeoffGoal, FoundThroughTheSpecDeclaration) {
  Spec sp = test::vcm_spec();
  const GoalField h = find_goal(sp, "hinf_db");
  ASSERT_NE(h.optional, nullptr);
  EXPECT_EQ(h.unit, "dB");
  h.set(-35.0);
  EXPECT_EQ(sp.hinf_db.value(), -35.0);
  const GoalField w = find_goal(sp, "omega_min");
  ASSERT_NE(w.value, nullptr);
  EXPECT_EQ(w.unit, "rad/s");
  w.set(450.0);
  EXPECT_EQ(sp.omega_min, 450.0);
  EXPECT_TRUE(w.rule.holds(1.0));
  EXPECT_FALSE(w.rule.holds(0.0));  // omega_min > 0, as declared
  // Every scalar numeric key is offered, lists and enums are not.
  const auto keys = scalar_goal_keys();
  for (const char* k : {"omega_min", "hinf_db", "zeta_min", "zeta_max", "stability_margin"})
    EXPECT_NE(std::find(keys.begin(), keys.end(), k), keys.end()) << k;
  EXPECT_EQ(std::find(keys.begin(), keys.end(), "attenuation_db"), keys.end());
  try {
    (void)find_goal(sp, "no_such_key");
    ADD_FAILURE() << "no throw";
  } catch (const InvalidArgument& e) {
    EXPECT_EQ(e.field(), "tradeoff.goal");
    EXPECT_NE(e.rule().find("hinf_db"), std::string::npos) << e.rule();  // lists the valid keys
  }
  for (const char* k : {"attenuation_db", "design_frequencies"}) {
    try {
      (void)find_goal(sp, k);
      ADD_FAILURE() << k << ": no throw";
    } catch (const InvalidArgument& e) {
      EXPECT_EQ(e.field(), "tradeoff.goal");
      EXPECT_NE(e.rule().find("not a scalar numeric"), std::string::npos) << e.rule();
    }
  }
}

TEST(TradeoffValues, SweepAndRules) {
  const auto v = sweep_values(10, 60, 6);
  ASSERT_EQ(v.size(), 6u);
  for (int k = 0; k < 6; ++k) EXPECT_NEAR(v[k], 10.0 + 10.0 * k, 1e-12);
  EXPECT_EQ(v.back(), 60.0);
  EXPECT_EQ(sweep_values(0.8, 0.1, 2), (std::vector<double>{0.8, 0.1}));
  EXPECT_EQ(sweep_values(3, 7, 1), (std::vector<double>{3}));
  // Decimal steps come out as the decimals a user typed (0.3, not 0.30000000000000004).
  EXPECT_EQ(sweep_values(0.1, 0.8, 8), (std::vector<double>{0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8}));
  // A value outside the goal's declared range is named by its index.
  try {
    (void)tradeoff(test::vcm_structure(), test::vcm_disturbances(), test::vcm_spec(), "omega_min", {300, -1}, std::nullopt);
    ADD_FAILURE() << "no throw";
  } catch (const InvalidArgument& e) {
    EXPECT_EQ(e.field(), "tradeoff.values.1");
  }
  EXPECT_THROW((void)tradeoff(test::vcm_structure(), test::vcm_disturbances(), test::vcm_spec(), "hinf_db", {}, std::nullopt),
               InvalidArgument);
}

// Continuation (warm starts from the previous point) against a cold tune of each point's
// spec, run separately here (the independent oracle); and w_o non-decreasing as M tightens.
TEST(TradeoffVcm, ContinuationMatchesColdSolvesAndRisesAsTheLimitTightens) {
  const std::vector<double> limits{-36.0, -40.0};  // tightening
  const TradeoffResult r = tradeoff(test::vcm_structure(), test::vcm_disturbances(), test::vcm_spec(false), "hinf_db",
                                    limits, std::nullopt);
  ASSERT_EQ(r.points.size(), limits.size());
  EXPECT_EQ(r.goal, "hinf_db");
  for (std::size_t k = 0; k < limits.size(); ++k) {
    const TradeoffPoint& p = r.points[k];
    ASSERT_TRUE(p.feasible) << p.message;
    EXPECT_EQ(p.status, Status::optimal);
    Spec sp = test::vcm_spec(false);
    sp.hinf_db = limits[k];
    const Result cold = tune(test::vcm_structure(), test::vcm_disturbances(), sp, std::nullopt);
    ASSERT_EQ(cold.status, Status::optimal) << cold.message;
    EXPECT_LE(p.design.omega_o, cold.design.omega_o * (1 + 1e-3)) << "limit " << limits[k];
    EXPECT_GE(p.design.omega_o, cold.design.omega_o * (1 - 1e-3)) << "limit " << limits[k];
    if (k > 0) {
      EXPECT_GE(p.design.omega_o, r.points[k - 1].design.omega_o * (1 - 1e-9));
    }
  }
  EXPECT_EQ(r.points[0].origin, "cold");
  EXPECT_FALSE(r.budget_ended);
}

// A GESO has w_o alone: with S_i binding at w_root (the root of (66) at the binding
// frequency, computed independently by geso_bandwidth), the optimum at omega_min is
// max(omega_min, w_root): the curve is analytic. stability_margin above the control
// law's slow pole (s^2 + k2 s + k1 = 0: -100.2 rad/s for the VCM gains) is infeasible for
// every w_o, and is marked so.
TEST(TradeoffGeso, AnalyticCurveAndInfeasibleLimits) {
  const LoopStructure st = test::vcm_structure(ObserverType::geso, 1, 3);
  const Spec sp = test::vcm_spec(false);
  const double root = comparison::geso_bandwidth(st, 600.0, -100.0);
  const std::vector<double> omin{1000.0, 12000.0, 30000.0};
  const TradeoffResult r = tradeoff(st, test::vcm_disturbances(), sp, "omega_min", omin, std::nullopt);
  ASSERT_EQ(r.points.size(), 3u);
  for (std::size_t k = 0; k < omin.size(); ++k) {
    ASSERT_TRUE(r.points[k].feasible) << r.points[k].message;
    EXPECT_NEAR(r.points[k].design.omega_o / std::max(omin[k], root), 1.0, 1e-3) << omin[k];
  }
  const double k1 = st.k[0], k2 = st.k[1];
  const double slow = 0.5 * (k2 - std::sqrt(k2 * k2 - 4 * k1));  // |slow root| of s^2 + k2 s + k1
  const TradeoffResult s = tradeoff(st, test::vcm_disturbances(), sp, "stability_margin", {0.0, 0.5 * slow, 1.5 * slow},
                                    std::nullopt);
  ASSERT_EQ(s.points.size(), 3u);
  EXPECT_TRUE(s.points[0].feasible) << s.points[0].message;
  EXPECT_TRUE(s.points[1].feasible) << s.points[1].message;
  EXPECT_FALSE(s.points[2].feasible);
  EXPECT_EQ(s.points[2].status, Status::infeasible) << s.points[2].message;
}

}  // namespace
}  // namespace rgeso::tuning
