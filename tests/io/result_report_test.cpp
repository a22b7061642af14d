// The report keys of anf, bsf, dob, robust and table written from their declarations
// (io/result_fields.h): the nested values (a declared struct in an optional or a list,
// JSON as it is), the Excluding archive, and the derived keys, each against values set
// by hand. The reports of the shipped configs are compared byte for byte with the
// hand-built serialisation they replace by tests/tools/report_snapshot.sh.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

#include "io/bsf_report.h"
#include "io/result_fields.h"
#include "io/robust_report.h"
#include "io/table_config.h"
#include "io/table_report.h"

using namespace rgeso;
using namespace rgeso::io;

namespace {

std::set<std::string> keys(const json& j) {
  std::set<std::string> k;
  for (const auto& [key, v] : j.items()) k.insert(key);
  return k;
}

}  // namespace

// A declared struct in an optional: null when empty with a(), absent with when(); in a
// vector: a list of objects; a json member as it is. Read back the same.
TEST(ResultNesting, OptionalAndListedStructsAndJson) {
  TableWorstResult w;
  w.phase_margin_deg = WorstValueResult{31.5, 3};
  json j = write_result(w);
  EXPECT_TRUE(j["gain_margin_db"].is_null());
  EXPECT_EQ(j["phase_margin_deg"], (json{{"value", 31.5}, {"cell", 3}}));
  EXPECT_TRUE(j["constraint"].is_null());

  PointKeyResult k;
  k.index = 4;
  k.axes = {{"/a", 1.5}, {"/b", -2.0}};
  k.status = "ok";
  j = write_result(k);
  EXPECT_FALSE(j.contains("error"));  // when: absent
  EXPECT_EQ(j["axes"], json::parse(R"([{"pointer": "/a", "value": 1.5}, {"pointer": "/b", "value": -2.0}])"));
  k.error = "boom";
  j = write_result(k);
  EXPECT_EQ(j["error"], "boom");
  PointKeyResult back;
  read_result(j, "/point", back);
  EXPECT_EQ(write_result(back), j);

  ShardManifestResult m;
  m.config_json = json{{"name", "x"}, {"table", {{"axes", json::array()}}}};
  EXPECT_EQ(write_result(m)["config_json"], m.config_json);

  // An object where a declared struct is expected, else the pointer is named.
  json bad = write_result(w);
  bad["phase_margin_deg"] = 3;
  TableWorstResult wb;
  try {
    read_result(bad, "/table/worst", wb);
    ADD_FAILURE() << "read a number as an object";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.pointer(), "/table/worst/phase_margin_deg");
  }
}

// Excluding passes on every key but the named ones: the bsf margins are the tool's
// margin keys without sampling_frequency_hz, plus five of their own.
TEST(ResultNesting, ExcludingLeavesOutOnlyTheNamedKeys) {
  Margins m;
  m.gain_margin_db = 12.0;
  m.sampling_frequency_hz = 500.0;
  m.gain_crossings = {{100.0, 45.0, false}};
  BsfMarginsResult b{m, 0.6, 4.4, 900.0, 10.0, 1200.0};
  const json j = write_result(b);
  std::set<std::string> expected = keys(write_result(m));
  expected.erase("sampling_frequency_hz");
  for (const char* k : {"modulus_margin", "syp_peak_db", "syp_peak_frequency", "sup_peak_db", "sup_peak_frequency"})
    expected.insert(k);
  EXPECT_EQ(keys(j), expected);
  EXPECT_EQ(j["gain_margin_db"], 12.0);
  EXPECT_EQ(j["gain_crossings"].size(), 1u);

  CellMarginsResult c{m, 0.5};
  const json cj = write_result(c);
  EXPECT_FALSE(cj.contains("gain_crossings"));
  EXPECT_FALSE(cj.contains("phase_crossings"));
  EXPECT_EQ(cj["sampling_frequency_hz"], 500.0);
  EXPECT_EQ(cj["modulus_margin"], 0.5);
  // The docs rows follow the same declarations.
  for (const ResultKeyRow& r : result_keys<BsfMarginsResult>("margins"))
    EXPECT_NE(r.key, "margins.sampling_frequency_hz");
}

// The derived keys: the delay ratio t_tol / t_m (null without both or with t_m = 0), the
// first 20 gaps of the cover with their count, the Monte Carlo's all_stable.
TEST(ResultNesting, DerivedRobustKeys) {
  robust::DelayResult d;
  d.delay_margin_s = 2e-4;
  d.delay_tolerance_s = 3e-4;
  d.pade_order = 8;
  json j = delay_json(d);
  EXPECT_DOUBLE_EQ(j["ratio"].get<double>(), 1.5);
  EXPECT_EQ(j["pade_order"], 8);
  d.delay_margin_s = 0.0;
  EXPECT_TRUE(delay_json(d)["ratio"].is_null());
  d.delay_margin_s.reset();
  j = delay_json(d);
  EXPECT_TRUE(j["ratio"].is_null());
  EXPECT_TRUE(j["delay_margin_s"].is_null());

  robust::RobustResult r;
  for (int i = 0; i < 25; ++i) r.coverage.gaps.push_back({10.0 * i, 10.0 * i + 1});
  r.coverage.high_start = INFINITY;
  j = robust_json(r);
  EXPECT_EQ(j["coverage"]["gap_count"], 25);
  ASSERT_EQ(j["coverage"]["gaps"].size(), 20u);
  EXPECT_EQ(j["coverage"]["gaps"][19], json::array({190.0, 191.0}));
  EXPECT_TRUE(j["coverage"]["high_start"].is_null());
  EXPECT_TRUE(j["worst_case"].is_null());
  EXPECT_TRUE(j["counter_example"].is_null());
  r.counter_example = robust::CounterExample{{100.0}, {{0.5, 2.0}}, 0.5, "vertex"};
  j = robust_json(r);
  EXPECT_EQ(j["counter_example"]["poles"], json::parse("[[0.5, 2.0]]"));
  EXPECT_EQ(j["counter_example"]["source"], "vertex");

  robust::PlantPerturbationResult p;
  p.stable = 7;
  p.unstable = 1;
  p.first_unstable = robust::PerturbedPlant{{1.0}, {2.0, 3.0, 1.0}, 0.25};
  j = plant_perturbation_json(p);
  EXPECT_FALSE(j["all_stable"].get<bool>());
  EXPECT_EQ(j["first_unstable"]["order"], "ascending");
  EXPECT_EQ(j["first_unstable"]["den"], json::array({2.0, 3.0, 1.0}));
  p.unstable = 0;
  p.first_unstable.reset();
  j = plant_perturbation_json(p);
  EXPECT_TRUE(j["all_stable"].get<bool>());
  EXPECT_TRUE(j["first_unstable"].is_null());
}

// The library's robust results read back from their report keys (the table reads a point
// report's "robust" so): a key named apart from its member (min_angular_gap_rad,
// stable_below_margin) lands in the member, a computed key (ratio) is ignored.
TEST(ResultNesting, RobustResultsReadBack) {
  robust::RobustResult r;
  r.verdict = robust::Verdict::not_robust;
  r.min_angular_gap = 2.5;
  r.certified_variation = 0.125;
  r.members_checked = 42;
  r.coverage.gaps = {{1.0, 2.0}};
  const json j = robust_json(r);
  robust::RobustResult back;
  read_result(j, "/robust", back);
  EXPECT_EQ(back.verdict, robust::Verdict::not_robust);
  EXPECT_EQ(back.min_angular_gap, 2.5);
  EXPECT_EQ(back.certified_variation, 0.125);
  EXPECT_EQ(back.members_checked, 42u);
  EXPECT_TRUE(back.coverage.gaps.empty());  // the details are io's keys, not read back
  EXPECT_EQ(j["min_angular_gap_rad"], 2.5);
  EXPECT_FALSE(j.contains("min_angular_gap"));

  robust::DelayResult d;
  d.delay_margin_s = 2e-4;
  d.delay_tolerance_s = 3e-4;
  d.stable_below = true;
  json dj = delay_json(d);
  dj["ratio"] = 99.0;
  robust::DelayResult dback;
  read_result(dj, "/robust/delay", dback);
  EXPECT_TRUE(dback.stable_below);
  EXPECT_FALSE(dback.unstable_above);
  EXPECT_DOUBLE_EQ(*dback.ratio(), 1.5);  // from the two times, not the report's key
}

// A point whose evaluation threw: `point` with status error and the message, which
// --resume and merge still recognise as that point's report.
TEST(ResultNesting, PointErrorReport) {
  const TablePlan plan = plan_table(std::string(R"({
    "plant": {"num": [1], "den": [1, 1, 0]}, "b0": 1, "relative_order": 2, "measured_derivatives": 2,
    "controller": {"gains": [100, 20]}, "observer": {"type": "rgeso", "plant_states": 0, "disturbance_states": 1},
    "disturbances": [{"frequency": 200}], "design": {"omega_o": 1000, "zeta_n": [10], "zeta_d": [100]},
    "table": {"mode": "margins", "axes": [{"pointer": "/design/omega_o", "values": [800, 1000]}]}})"));
  const json r = point_error_report(plan, 1, "c.json", "numerical trouble");
  EXPECT_EQ(r["point"]["status"], "error");
  EXPECT_EQ(r["point"]["error"], "numerical trouble");
  EXPECT_EQ(r["point"]["index"], 1);
  EXPECT_EQ(r["point"]["axes"], json::parse(R"([{"pointer": "/design/omega_o", "value": 1000.0}])"));
  EXPECT_TRUE(is_point_of(r, plan, 1));
  EXPECT_FALSE(is_point_of(r, plan, 0));
}
