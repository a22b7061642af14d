// `rgeso-tune tradeoff` end to end (docs/tuning.md, "Trade-off curves"): the report key,
// the CSV and SVG, an infeasible limit marked, the config section as an alternative to
// the flags, and bad input (exit 2 naming the flag or the pointer); and `tune` with a
// tiny tuning.max_seconds on a large problem (exit 1, status budget_ended).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "cli/cli_util.h"

namespace rgeso::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// The VCM GESO_4 (n_o = 1, m = 3) with the spec without P_i: one variable, fast tunes.
json geso_config() {
  json c = read_json(source_path("configs/vcm_tune_no_band.json"));
  c["observer"] = {{"type", "geso"}, {"plant_states", 1}, {"disturbance_states", 3}};
  return c;
}

TEST(TradeoffCli, StabilityMarginSweepMarksTheInfeasibleLimit) {
  // The control law keeps a pole near -100.2 rad/s: a margin of 150 rad/s is infeasible
  // for every w_o, 0 is not.
  const std::string cfg = write_temp_config("tradeoff_geso", geso_config().dump());
  const std::string out = temp_dir("tradeoff_geso");
  const CliResult r = run_cli("tradeoff " + cfg + " --goal stability_margin --values 0:150:2 -o " + out + " --quiet");
  ASSERT_EQ(r.code, 0) << r.err;
  const json j = read_json(out + "/report.json");
  EXPECT_EQ(j["command"], "tradeoff");
  const json& t = j["tradeoff"];
  EXPECT_EQ(t["goal"], "stability_margin");
  EXPECT_EQ(t["unit"], "rad/s");
  ASSERT_EQ(t["points"].size(), 2u);
  EXPECT_EQ(t["points"][0]["limit"].get<double>(), 0.0);
  EXPECT_EQ(t["points"][1]["limit"].get<double>(), 150.0);
  EXPECT_TRUE(t["points"][0]["feasible"].get<bool>());
  EXPECT_EQ(t["points"][0]["status"], "optimal");
  EXPECT_FALSE(t["points"][1]["feasible"].get<bool>());
  EXPECT_EQ(t["points"][1]["status"], "infeasible");
  for (const char* k : {"omega_o", "zeta_n", "zeta_d", "origin", "message"}) EXPECT_TRUE(t["points"][0].contains(k)) << k;
  // CSV: header and one row per point, the status and feasibility as in the report.
  std::ifstream csv(out + "/tradeoff.csv");
  std::string header, row0, row1;
  std::getline(csv, header);
  std::getline(csv, row0);
  std::getline(csv, row1);
  EXPECT_EQ(header, "limit,status,feasible,omega_o");
  EXPECT_EQ(row0.rfind("0,optimal,true,", 0), 0u) << row0;
  EXPECT_EQ(row1.rfind("150,infeasible,false,", 0), 0u) << row1;
  const std::string svg = slurp(out + "/tradeoff.svg");
  EXPECT_NE(svg.find("infeasible limit"), std::string::npos);
  EXPECT_NE(slurp(out + "/report.md").find("**no**"), std::string::npos);
}

TEST(TradeoffCli, ConfigSectionAndFlagsOverrideIt) {
  json c = geso_config();
  c["tradeoff"] = {{"goal", "omega_min"}, {"values", {1000, 30000}}};
  const std::string cfg = write_temp_config("tradeoff_section", c.dump());
  const std::string out = temp_dir("tradeoff_section");
  ASSERT_EQ(run_cli("tradeoff " + cfg + " -o " + out + " --quiet").code, 0);
  const json t = read_json(out + "/report.json")["tradeoff"];
  ASSERT_EQ(t["points"].size(), 2u);
  EXPECT_EQ(t["goal"], "omega_min");
  // omega_min = 30000 is above the GESO_4 root of (66) (about 8.9e3): it binds.
  EXPECT_NEAR(t["points"][1]["omega_o"].get<double>(), 30000.0, 30000.0 * 1e-6);
  EXPECT_GE(t["points"][1]["omega_o"].get<double>(), t["points"][0]["omega_o"].get<double>());
  const std::string out2 = temp_dir("tradeoff_override");
  ASSERT_EQ(run_cli("tradeoff " + cfg + " --values 20000:20000:1 -o " + out2 + " --quiet").code, 0);
  const json t2 = read_json(out2 + "/report.json")["tradeoff"];
  ASSERT_EQ(t2["points"].size(), 1u);
  EXPECT_EQ(t2["points"][0]["limit"].get<double>(), 20000.0);
}

TEST(TradeoffCli, BadInputNamesTheFlagOrThePointer) {
  const std::string cfg = source_path("configs/vcm_tune_no_band.json");
  struct Case {
    std::string args, where;
  };
  const Case cases[] = {
      {"--goal no_such_key --values 1:2:2", "invalid option --goal"},
      {"--goal attenuation_db --values 1:2:2", "invalid option --goal"},
      {"--goal design_frequencies --values 1:2:2", "invalid option --goal"},
      {"--goal hinf_db --values 1:2", "invalid option --values"},
      {"--goal hinf_db --values 1:2:0", "invalid option --values"},
      {"--goal hinf_db --values a:2:3", "invalid option --values"},
      {"--goal omega_min --values -5:5:2", "invalid option --values"},
      {"--values 1:2:2", "/tradeoff/goal"},
  };
  for (const Case& k : cases) {
    const std::string out = temp_dir("tradeoff_bad");
    const CliResult r = run_cli("tradeoff " + cfg + " " + k.args + " -o " + out + " --quiet");
    EXPECT_EQ(r.code, 2) << k.args << ": " << r.err;
    EXPECT_NE(r.err.find(k.where), std::string::npos) << k.args << ": " << r.err;
    EXPECT_FALSE(fs::exists(out + "/report.json")) << k.args;
  }
  json c = read_json(cfg);
  c["tradeoff"] = {{"goal", "hinf_db"}, {"values", {-40, "x"}}};
  CliResult r = run_cli("tradeoff " + write_temp_config("tradeoff_bad_type", c.dump()) + " --quiet");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("/tradeoff/values/1"), std::string::npos) << r.err;
  c["tradeoff"] = {{"goal", "omega_min"}, {"values", {300, -1}}};
  r = run_cli("tradeoff " + write_temp_config("tradeoff_bad_value", c.dump()) + " --quiet");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("/tradeoff/values/1"), std::string::npos) << r.err;
  c["tradeoff"] = {{"goal", "hinf_db"}, {"values", {-40}}, {"extra", 1}};
  r = run_cli("validate " + write_temp_config("tradeoff_bad_key", c.dump()) + " --quiet");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("/tradeoff/extra"), std::string::npos) << r.err;
}

TEST(TuneBudgetCli, TinyBudgetOnNineDisturbancesExitsOneAndSaysSo) {
  json c = read_json(source_path("configs/vcm_tune.json"));
  c["disturbances"] = json::array();
  for (int i = 1; i <= 9; ++i) c["disturbances"].push_back({{"frequency", 200 * i}, {"min", 180 * i}, {"max", 220 * i}});
  c["spec"]["attenuation_db"] = -100;
  c["spec"]["band_db"] = -80;
  c["spec"]["band_fraction"] = 0.02;
  c["tuning"]["max_seconds"] = 1;
  const std::string out = temp_dir("tune_budget");
  const CliResult r = run_cli("tune " + write_temp_config("tune_budget", c.dump()) + " -o " + out + " --quiet");
  EXPECT_EQ(r.code, 1) << r.err;
  const json j = read_json(out + "/report.json");
  EXPECT_EQ(j["tuning"]["status"], "budget_ended");
  EXPECT_NE(j["tuning"]["message"].get<std::string>().find("time budget"), std::string::npos);
  // A bounded multiple of the budget (a no-hang bound for a loaded machine, not a speed target).
  EXPECT_LT(j["tuning"]["seconds"].get<double>(), 20.0);
  if (j.contains("robust")) {
    EXPECT_TRUE(j["robust"].contains("budget_ended"));
  }
}

}  // namespace
}  // namespace rgeso::test
