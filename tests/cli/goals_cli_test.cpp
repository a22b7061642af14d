// The margin and robustness goals of `tune` end to end (docs/tuning.md, "Goals"): the
// shipped configs vcm_tune_margins.json and vcm_tune_robust.json meet every goal,
// re-checked in the report against its own margins; bad goals exit 2 naming the JSON
// pointer, with no report written.
#include <gtest/gtest.h>

#include <filesystem>

#include "cli/cli_util.h"

namespace rgeso::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

json tune_report(const std::string& config, const std::string& out, int expected) {
  const CliResult r = run_cli("tune " + source_path(config) + " -o " + out + " --quiet");
  EXPECT_EQ(r.code, expected) << config << ": " << r.err;
  EXPECT_TRUE(fs::exists(out + "/report.json")) << config;
  return fs::exists(out + "/report.json") ? read_json(out + "/report.json") : json();
}

// Every goal's `constraints` entry holds and agrees with the report's own margins.
void expect_goals_met(const json& r, bool robust) {
  ASSERT_EQ(r["tuning"]["status"], "optimal") << r["tuning"]["message"];
  std::map<std::string, json> goals;
  for (const auto& c : r["constraints"]) {
    EXPECT_TRUE(c["satisfied"].get<bool>()) << c.dump();
    goals[c["name"].get<std::string>()] = c;
  }
  ASSERT_TRUE(goals.count("phase_margin") && goals.count("gain_margin") && goals.count("modulus_margin"));
  const json& m = r["margins"];
  double pm = 1e300, gm = 1e300;
  for (const auto& c : m["gain_crossings"]) pm = std::min(pm, c["phase_margin_deg"].get<double>());
  for (const auto& c : m["phase_crossings"]) gm = std::min(gm, std::abs(c["gain_margin_db"].get<double>()));
  EXPECT_GE(pm, 30.0 - 1e-4);
  EXPECT_GE(gm, 6.0 - 1e-4);
  EXPECT_GE(m["modulus_margin"].get<double>(), 0.5 - 1e-6);
  EXPECT_DOUBLE_EQ(goals["phase_margin"]["value"].get<double>(), pm);
  EXPECT_DOUBLE_EQ(goals["modulus_margin"]["value"].get<double>(), m["modulus_margin"].get<double>());
  for (const char* k : {"alpha", "gain_low_db", "gain_high_db", "phase_deg", "frequency"})
    EXPECT_TRUE(m["disk_margin"].contains(k)) << k;
  if (robust) {
    ASSERT_TRUE(goals.count("robust"));
    EXPECT_GE(r["tuning"]["robust_rounds"].get<int>(), 1);
    EXPECT_EQ(r["robust"]["verdict"], "robustly_stable");
    EXPECT_NEAR(r["robust"]["variation"].get<double>(), 0.1, 1e-12);
  }
}

TEST(GoalsCli, ShippedMarginsConfigMeetsEveryGoal) {
  expect_goals_met(tune_report("configs/vcm_tune_margins.json", temp_dir("goals_margins"), 0), false);
}

TEST(GoalsCli, ShippedRobustConfigIsCertified) {
  expect_goals_met(tune_report("configs/vcm_tune_robust.json", temp_dir("goals_robust"), 0), true);
}

// The README's main command tunes the margins config's spec and goals at 20 kHz with one
// sample of delay (configs/vcm_tune_20khz.json; tests/cli/tune_sampled_cli_test.cpp runs it).
TEST(GoalsCli, ReadmeMainCommandTunesTheMarginsSpecOnTheSampledLoop) {
  const std::string readme = slurp(source_path("README.md"));
  const auto at = readme.find("<!-- main-command -->");
  ASSERT_NE(at, std::string::npos);
  const std::string block = readme.substr(at, readme.find("```", readme.find("```", at) + 3) - at);
  EXPECT_NE(block.find("tune configs/vcm_tune_20khz.json"), std::string::npos) << block;
  const json a = read_json(source_path("configs/vcm_tune_margins.json"));
  const json b = read_json(source_path("configs/vcm_tune_20khz.json"));
  EXPECT_EQ(a["spec"], b["spec"]);
  EXPECT_EQ(b["implementation"]["sampling_frequency_hz"], 20000);
  EXPECT_EQ(b["implementation"]["delay_samples"], 1);
}

// Bad goals: exit 2, the pointer in the message, no report.
TEST(GoalsCli, BadGoalsExitTwoWithThePointer) {
  const json base = read_json(source_path("configs/vcm_tune_margins.json"));
  struct Case {
    const char* key;
    json value;
    const char* pointer;
    bool geso = false;
  };
  const Case cases[] = {
      {"phase_margin_min_deg", -5, "/spec/phase_margin_min_deg"},
      {"phase_margin_min_deg", 180, "/spec/phase_margin_min_deg"},
      {"gain_margin_min_db", -1, "/spec/gain_margin_min_db"},
      {"modulus_margin_min", 1.5, "/spec/modulus_margin_min"},
      {"modulus_margin_min", 0, "/spec/modulus_margin_min"},
      {"disk_margin_min", 2.5, "/spec/disk_margin_min"},
      {"delay_margin_min_s", -1e-4, "/spec/delay_margin_min_s"},
      {"robust_variation", 1.0, "/spec/robust_variation"},
      {"robust_variation", 0.0, "/spec/robust_variation"},
      {"robust_variation", "everything", "/spec/robust_variation"},
      {"robust_variation", "ranges", "/spec/robust_variation", true},  // a geso has no resonances to vary
  };
  int k = 0;
  for (const Case& c : cases) {
    json cfg = base;
    cfg["spec"][c.key] = c.value;
    if (c.geso) {
      cfg["observer"]["type"] = "geso";
      cfg.erase("design");
    }
    const std::string path = write_temp_config("bad_goal_" + std::to_string(k), cfg.dump());
    const std::string out = temp_dir("bad_goal_out_" + std::to_string(k++));
    const CliResult r = run_cli("tune " + path + " -o " + out + " --quiet");
    EXPECT_EQ(r.code, 2) << c.key << " = " << c.value.dump() << ": " << r.err;
    EXPECT_NE(r.err.find(c.pointer), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out + "/report.json")) << c.key;
  }
}

// "ranges" is accepted and read back as written (validate prints nothing on stdout but exits 0).
TEST(GoalsCli, RangesIsAcceptedByValidate) {
  json cfg = read_json(source_path("configs/vcm_tune_margins.json"));
  cfg["spec"]["robust_variation"] = "ranges";
  const CliResult r = run_cli("validate " + write_temp_config("ranges_ok", cfg.dump()) + " --quiet");
  EXPECT_EQ(r.code, 0) << r.err;
}

}  // namespace
}  // namespace rgeso::test
