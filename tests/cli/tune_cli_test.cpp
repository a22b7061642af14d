// `rgeso-tune tune` and `rgeso-tune compare` end to end: exit codes and report keys for
// the shipped tuning configs (docs/tuning.md, docs/report.md).
#include <gtest/gtest.h>

#include <filesystem>

#include "cli/cli_util.h"

namespace rgeso::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

json run_ok(const std::string& args, const std::string& out, int expected_code) {
  const CliResult r = run_cli(args + " -o " + out + " --quiet");
  EXPECT_EQ(r.code, expected_code) << args << ": " << r.err;
  EXPECT_TRUE(fs::exists(out + "/report.json")) << args;
  return fs::exists(out + "/report.json") ? read_json(out + "/report.json") : json();
}

TEST(TuneCli, FullSpecIsOptimalStableAndRobust) {
  const std::string out = temp_dir("tune_full");
  // `rgeso-tune CONFIG` is `rgeso-tune tune CONFIG`.
  const json r = run_ok(source_path("configs/vcm_tune.json"), out, 0);
  EXPECT_EQ(r["command"], "tune");
  for (const char* k : {"tuning", "design", "constraints", "margins", "closed_loop", "realisation", "robust"})
    EXPECT_TRUE(r.contains(k)) << k;
  EXPECT_EQ(r["tuning"]["status"], "optimal");
  EXPECT_EQ(r["tuning"]["solver"], "ipopt");
  for (const char* k : {"iterations", "evaluations", "seconds", "starts_tried", "solver_codes", "attempts", "global"})
    EXPECT_TRUE(r["tuning"].contains(k)) << k;
  EXPECT_TRUE(r["spec_met"].get<bool>());
  EXPECT_TRUE(r["closed_loop"]["stable"].get<bool>());
  EXPECT_EQ(r["robust"]["verdict"], "robustly_stable");
  EXPECT_LT(r["design"]["omega_o"].get<double>(), 4200.0);
  for (const auto& c : r["constraints"]) EXPECT_TRUE(c["satisfied"].get<bool>()) << c.dump();
  for (const char* k : {"A_z", "B_1z", "B_2z", "C_z", "alpha", "beta", "A_M", "B_1M", "B_2M", "L_M"})
    EXPECT_TRUE(r["realisation"].contains(k)) << k;
  EXPECT_EQ(r["realisation"]["A_z"].size(), 7u);
  for (const char* f : {"report.md", "bode_gdy.svg", "bode_loop.svg", "nyquist.svg"}) EXPECT_TRUE(fs::exists(out + "/" + f)) << f;
}

TEST(TuneCli, WithoutBandBeatsPaper) {
  const json r = run_ok("tune " + source_path("configs/vcm_tune_no_band.json"), temp_dir("tune_noband"), 0);
  EXPECT_EQ(r["tuning"]["status"], "optimal");
  EXPECT_LE(r["design"]["omega_o"].get<double>(), 484.5);
}

TEST(TuneCli, InfeasibleSpecExitsOneAndNamesTheConstraint) {
  const json r = run_ok("tune " + source_path("configs/vcm_infeasible.json"), temp_dir("tune_infeasible"), 1);
  EXPECT_EQ(r["tuning"]["status"], "infeasible");
  EXPECT_FALSE(r["spec_met"].get<bool>());
  bool stability = false;
  for (const auto& c : r["constraints"])
    if (c["name"] == "stability") stability = !c["satisfied"].get<bool>();
  EXPECT_TRUE(stability);
  EXPECT_NE(r["tuning"]["message"].get<std::string>().find("stability"), std::string::npos);
}

TEST(TuneCli, ComparePaperDesign) {
  const std::string out = temp_dir("compare");
  // The published design misses P_2, P_3 (docs/tuning.md): exit 1.
  const json r = run_ok("compare " + source_path("configs/vcm_paper.json"), out, 1);
  EXPECT_EQ(r["command"], "compare");
  ASSERT_EQ(r["comparison"].size(), 5u);
  const char* names[] = {"GESO_1", "GESO_2", "GESO_3", "GESO_4", "RGESO"};
  const double wo[] = {5.00e5, 1.00e6, 3.15e4, 9.52e3, 712.19};
  for (std::size_t i = 0; i < 5; ++i) {
    const json& e = r["comparison"][i];
    EXPECT_EQ(e["observer"], names[i]);
    EXPECT_NEAR(e["omega_o"].get<double>(), wo[i], 0.006 * wo[i]);
    for (const char* k : {"margins", "noise", "gry_bandwidth", "stable"}) EXPECT_TRUE(e.contains(k)) << k;
    EXPECT_TRUE(e["noise"].contains("peak_db"));
  }
  EXPECT_TRUE(r["comparison"][0]["margins"]["gain_margin_db"].is_null());  // Table 6: Inf
  EXPECT_EQ(r["comparison_frequency"].get<double>(), 660.0);
  EXPECT_TRUE(fs::exists(out + "/compare_gdy.svg"));
  EXPECT_TRUE(fs::exists(out + "/nyquist.svg"));  // the RGESO's, as margins writes it
}

TEST(TuneCli, BadTuningKeyIsExitTwoWithPointer) {
  std::string text;
  {
    std::ifstream f(source_path("configs/vcm_tune_no_band.json"));
    json j = json::parse(f);
    j["tuning"]["startz"] = 3;
    text = j.dump();
  }
  const CliResult r = run_cli("tune " + write_temp_config("bad_tuning", text) + " -o " + temp_dir("bad_tuning"));
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("/tuning/startz"), std::string::npos) << r.err;
  json j = json::parse(text);
  j["tuning"].erase("startz");
  j["tuning"]["starts"] = 0;
  const CliResult r2 = run_cli("tune " + write_temp_config("bad_tuning2", j.dump()) + " -o " + temp_dir("bad_tuning2"));
  EXPECT_EQ(r2.code, 2) << r2.err;
  EXPECT_NE(r2.err.find("/tuning/starts"), std::string::npos) << r2.err;
}

}  // namespace
}  // namespace rgeso::test
