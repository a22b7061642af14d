// The report keys of tune, compare, tradeoff and the sampled tune, written through their
// declarations (io/tuning_report.h, io/tradeoff_report.h, io/digital_report.h). Oracle:
// the library structs the reports are built from (each key holds its member's value),
// and the rules of absence the reports had before the declarations: null without a
// design or a solver status, a key left out when empty (an attempt's error, the robust
// goal's rounds), `binding` an object or null. The shipped configs do not reach some of
// these (a binding requirement, tune --fs auto, an attempt that threw), so they are
// built here.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "io/digital_report.h"
#include "io/report.h"
#include "io/result_fields.h"
#include "io/tradeoff_report.h"
#include "io/tuning_report.h"

namespace rgeso::io {
namespace {

tuning::Result two_attempts() {
  tuning::Result r;
  r.status = tuning::Status::optimal;
  r.message = "optimal: w_o = 6000";
  r.global_status = "MAXEVAL_REACHED";
  r.global_code = 5;
  r.global_evaluations = 1500;
  r.iterations = 42;
  r.starts_tried = 2;
  r.best_attempt = 1;
  r.omega_o_max = 1e5;
  tuning::Attempt threw;  // no Ipopt run, no design
  threw.origin = "global";
  threw.candidate = 3;
  threw.start_omega_o = 5000.0;
  threw.error = "evaluation failed";
  tuning::Attempt ok;
  ok.origin = "config";
  ok.ipopt_status = "Solve_Succeeded";
  ok.ipopt_code = 0;
  ok.converged = true;
  ok.has_design = true;
  ok.design.omega_o = 6000.0;
  ok.verified = true;
  r.attempts = {threw, ok};
  return r;
}

TEST(TuningResults, AttemptsAreNullWithoutARunOrADesignAndTheErrorOnlyWhenThrown) {
  tuning::TuningOptions o;
  o.seed = 7;
  const json t = tuning_json(two_attempts(), o);
  EXPECT_EQ(t["status"], "optimal");
  EXPECT_EQ(t["solver"], "ipopt");
  EXPECT_EQ(t["global_solver"], "nlopt " + tuning::to_string(o.global_algorithm) + " + LD_SLSQP");
  EXPECT_EQ(t["seed"], 7);
  EXPECT_EQ(t["global"], (json{{"status", "MAXEVAL_REACHED"}, {"code", 5}, {"evaluations", 1500}, {"seconds", 0.0}}));
  EXPECT_EQ(t["solver_codes"], (json{nullptr, 0}));
  const json& a0 = t["attempts"][0];
  EXPECT_TRUE(a0["ipopt_status"].is_null());
  EXPECT_TRUE(a0["ipopt_code"].is_null());
  EXPECT_TRUE(a0["omega_o"].is_null());
  EXPECT_EQ(a0["candidate"], 3);
  EXPECT_EQ(a0["error"], "evaluation failed");
  const json& a1 = t["attempts"][1];
  EXPECT_EQ(a1["ipopt_status"], "Solve_Succeeded");
  EXPECT_EQ(a1["omega_o"], 6000.0);
  EXPECT_FALSE(a1.contains("error"));
  // Without a certificate the robust goal's keys are absent; with one, present.
  EXPECT_FALSE(t.contains("robust_rounds"));
  tuning::Result r = two_attempts();
  r.certificate = tuning::Certificate{};
  r.certificate->verdict = "robustly_stable";
  r.robust_rounds = 2;
  r.robust_members = 1;
  const json c = tuning_json(r, o);
  EXPECT_EQ(c["robust_rounds"], 2);
  EXPECT_EQ(c["robust_members"], 1);
  EXPECT_EQ(c["robust_verdict"], "robustly_stable");
  // The table reads the point reports back through the same declaration.
  TuningResult back;
  read_result(c, "/tuning", back);
  EXPECT_EQ(write_result(back), c);
}

TEST(TuningResults, RealisationMatricesAreListsOfRows) {
  RgesoRealisation r;
  r.n = 2;
  r.N = 1;
  r.alpha = {1.0, 2.0};
  r.A_z = Eigen::MatrixXd(2, 3);
  r.A_z << 1, 2, 3, 4, 5, 6;
  r.B_1z = Eigen::MatrixXd(2, 0);  // rows without columns stay rows
  const json j = realisation_json(r);
  EXPECT_EQ(j["A_z"], (json{{1.0, 2.0, 3.0}, {4.0, 5.0, 6.0}}));
  EXPECT_EQ(j["B_1z"], (json{json::array(), json::array()}));
  EXPECT_EQ(j["A_M"], json::array());  // 0 x 0: n_o = 0
  EXPECT_EQ(j["resonances"], 1);
  EXPECT_EQ(j["alpha"], (json{1.0, 2.0}));
}

TEST(TuningResults, TradeoffPointsWithoutADesignHaveNullDesignKeys) {
  tuning::TradeoffResult r;
  r.goal = "hinf_db";
  tuning::TradeoffPoint none;
  none.limit = -40.0;
  none.status = tuning::Status::budget_ended;
  tuning::TradeoffPoint tuned;
  tuned.limit = -35.0;
  tuned.status = tuning::Status::optimal;
  tuned.has_design = true;
  tuned.feasible = true;
  tuned.design.omega_o = 6500.0;
  tuned.design.resonances = {{200.0, 1e6, 1.0}, {400.0, 2e6, 3.0}};
  r.points = {none, tuned};
  const json j = tradeoff_json(r, "dB");
  EXPECT_EQ(j["goal"], "hinf_db");
  EXPECT_EQ(j["unit"], "dB");
  const json& p0 = j["points"][0];
  EXPECT_EQ(p0["status"], "budget_ended");
  EXPECT_TRUE(p0["omega_o"].is_null() && p0["zeta_n"].is_null() && p0["zeta_d"].is_null());
  const json& p1 = j["points"][1];
  EXPECT_EQ(p1["omega_o"], 6500.0);
  EXPECT_EQ(p1["zeta_n"], (json{1e6, 2e6}));
  EXPECT_EQ(p1["zeta_d"], (json{1.0, 3.0}));
}

digital::SampledResult missed_at(double fs) {
  digital::SampledResult r;
  r.status = tuning::Status::infeasible;
  r.sampling_frequency_hz = fs;
  digital::SampledAttempt a;
  a.origin = "continuous";
  a.has_design = true;
  a.design.omega_o = 5000.0;
  a.controller_gains = {1e6, 400.0};
  r.attempts = {a};
  ConstraintValue b;
  b.kind = ConstraintKind::phase_margin;
  b.value = std::numeric_limits<double>::infinity();
  b.limit = 30.0;
  r.binding = b;
  return r;
}

TEST(SampledTuningResults, BindingIsAnObjectOrNullAndTheSearchListsEveryRate) {
  const tuning::Result c = two_attempts();
  const tuning::TuningOptions o;
  digital::RateSearch s;
  s.trials = {{5000.0, tuning::Status::infeasible, false, 0.0, "phase_margin"},
              {7500.0, tuning::Status::optimal, true, 6200.0, ""}};
  const json t = sampled_tuning_keys(c, o, missed_at(5000.0), &s);
  EXPECT_EQ(t["message"], c.message);  // the continuous tune's keys stay
  EXPECT_EQ(t["domain"], "sampled");
  const json& sampled = t["sampled"];
  EXPECT_EQ(sampled["sampling_frequency_hz"], 5000.0);
  EXPECT_TRUE(sampled["controller_gains"].is_null());  // no design
  EXPECT_EQ(sampled["attempts"][0]["controller_gains"], (json{1e6, 400.0}));
  EXPECT_FALSE(sampled["attempts"][0].contains("error"));
  EXPECT_EQ(sampled["binding"], (json{{"constraint", "phase_margin"}, {"index", -1}, {"value", nullptr}, {"limit", 30.0}}));
  EXPECT_EQ(t["sampling_frequency_search"][0]["binding"], "phase_margin");
  EXPECT_TRUE(t["sampling_frequency_search"][0]["omega_o"].is_null());
  EXPECT_TRUE(t["sampling_frequency_search"][1]["binding"].is_null());
  EXPECT_EQ(t["sampling_frequency_search"][1]["omega_o"], 6200.0);
  digital::SampledResult met = missed_at(7500.0);
  met.binding.reset();
  EXPECT_TRUE(sampled_tuning_keys(c, o, met, nullptr)["sampled"]["binding"].is_null());
  EXPECT_FALSE(sampled_tuning_keys(c, o, met, nullptr).contains("sampling_frequency_search"));
  EXPECT_TRUE(write_result(rate_search_summary_result(s))["minimum_sampling_frequency_hz"].is_null());
  s.found = true;
  s.minimum_sampling_frequency_hz = 7500.0;
  EXPECT_EQ(write_result(rate_search_summary_result(s))["minimum_sampling_frequency_hz"], 7500.0);
}

TEST(CompareResults, MethodRowsCarryTheBandsAndNullForAMissingMargin) {
  comparison::Row r;
  r.method = "BSF";
  r.output_db = {-40.0, -38.0};
  r.phase_margin_deg = 45.0;
  r.controller_order = 9;
  r.band_fraction = {0.02, 0.05};
  const json j = method_rows_json({r});
  ASSERT_EQ(j.size(), 1u);
  EXPECT_EQ(j[0]["method"], "BSF");
  EXPECT_EQ(j[0]["output_db"], (json{-40.0, -38.0}));
  EXPECT_EQ(j[0]["band_fraction"], (json{0.02, 0.05}));
  EXPECT_EQ(j[0]["phase_margin_deg"], 45.0);
  EXPECT_TRUE(j[0]["gain_margin_db"].is_null());
  EXPECT_EQ(j[0]["controller_order"], 9);
}

TEST(CompareResults, ObserverEntriesHaveTheMarginsWithTheDiskMarginAndTheNoiseGains) {
  comparison::CompareResult c;
  comparison::Comparison e;
  e.observer = "GESO_1";
  e.structure.observer = ObserverType::geso;
  e.design.omega_o = 5e5;
  e.analysis.margins.phase_margin_deg = 60.0;
  e.analysis.disk_margin.alpha = 0.8;
  e.analysis.gdy_peak.gain = 0.01;
  e.noise.gain_db = {{1e3, 80.0}, {1e4, 100.0}};
  c.entries = {e};
  const json j = comparison_json(c);
  EXPECT_EQ(j[0]["type"], "geso");
  EXPECT_EQ(j[0]["margins"]["phase_margin_deg"], 60.0);
  EXPECT_EQ(j[0]["margins"]["disk_margin"]["alpha"], 0.8);
  EXPECT_FALSE(j[0]["margins"].contains("modulus_margin"));
  EXPECT_NEAR(j[0]["gdy_peak_db"].get<double>(), -40.0, 1e-12);
  EXPECT_EQ(j[0]["noise"]["gain_db"][1], (json{{"frequency", 1e4}, {"gain_db", 100.0}}));
  EXPECT_EQ(j[0]["noise"]["band_max"], comparison::kNoiseBandMax);
}

}  // namespace
}  // namespace rgeso::io
