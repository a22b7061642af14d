// `rgeso-tune anf` end to end on configs/vcm_anf.json (shrunk to a few short runs so the
// test stays fast): the report keys of docs/anf.md, output files, the exit-code rule
// (docs/anf.md: 1 iff a supervised Table 2 case has a run that did not converge) and
// bad-input handling (exit 2 naming the JSON pointer).
#include <gtest/gtest.h>

#include "cli/cli_util.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

json base_config() {
  std::ifstream f(std::string(RGESO_SOURCE_DIR) + "/configs/vcm_anf.json");
  json c = json::parse(f);
  // Small campaign: the full one (100 runs of 10,000 samples) belongs to the benchmark.
  c["anf"]["runs"] = 4;
  c["anf"]["samples"] = 3000;
  c["anf"]["tracking"]["rates"] = {5};
  c["anf"]["trace"]["points"] = 100;
  return c;
}

fs::path write_config(const json& c, const fs::path& dir) {
  const fs::path p = dir / "config.json";
  std::ofstream(p) << c.dump(2);
  return p;
}

TEST(AnfCli, PaperConfigProducesTheContractReportAndFiles) {
  const fs::path dir = rgeso::test::scratch("paper");
  const fs::path cfg = write_config(base_config(), dir);
  const rgeso::test::CliResult r = rgeso::test::run_cli("anf '" + cfg.string() + "' --json -o '" + (dir / "out").string() + "'", dir);
  ASSERT_TRUE(r.code == 0 || r.code == 1) << r.err;
  const json report = json::parse(r.out);
  EXPECT_EQ(report, json::parse(rgeso::test::slurp(dir / "out" / "report.json")));  // --json prints what is written
  EXPECT_EQ(report.at("command"), "anf");
  EXPECT_EQ(report.at("tool").at("name"), "rgeso-tune");
  const json& anf = report.at("anf");
  // Default campaign: 3 methods x {without, with} supervision x 3 SNRs (Table 2 rows) ...
  ASSERT_EQ(anf.at("results").size(), 18u);
  for (const json& row : anf.at("results")) {
    for (const char* key : {"method", "supervision", "snr_db", "runs", "converged", "final_relative_error_median"})
      EXPECT_TRUE(row.contains(key)) << key;
    EXPECT_EQ(row.at("runs"), 4);
    EXPECT_LE(row.at("converged").get<int>(), 4);
  }
  // ... and 3 methods x 1 rate x 3 SNRs tracking rows (Table 3), one bias SD per frequency.
  ASSERT_EQ(anf.at("tracking").size(), 9u);
  for (const json& row : anf.at("tracking")) {
    for (const char* key : {"method", "rate", "snr_db", "bias_sd"}) EXPECT_TRUE(row.contains(key)) << key;
    EXPECT_EQ(row.at("bias_sd").size(), 3u);
    EXPECT_EQ(row.at("rate"), 5.0);
  }
  EXPECT_EQ(anf.at("sample_time"), 1e-3);
  EXPECT_EQ(anf.at("frequencies"), json({200.0, 400.0, 600.0}));
  EXPECT_EQ(anf.at("omega_min"), json({180.0, 360.0, 540.0}));  // supervision bounds from /disturbances
  // The exit code follows the documented rule.
  bool all_supervised_converged = true;
  for (const json& row : anf.at("results"))
    if (row.at("supervision").get<bool>() && row.at("converged") != row.at("runs")) all_supervised_converged = false;
  EXPECT_EQ(anf.at("requirement").at("satisfied").get<bool>(), all_supervised_converged);
  EXPECT_EQ(r.code, all_supervised_converged ? 0 : 1);
  for (const char* f : {"report.md", "anf_results.csv", "anf_tracking.csv", "anf_traces.csv", "anf_trace_rlm.svg",
                        "anf_trace_sgn.svg", "anf_trace_cascaded_rpe.svg"})
    EXPECT_TRUE(fs::exists(dir / "out" / f)) << f;
  EXPECT_NE(rgeso::test::slurp(dir / "out" / "anf_trace_rlm.svg").find("<svg"), std::string::npos);
  EXPECT_EQ(rgeso::test::slurp(dir / "out" / "anf_traces.csv").rfind("method,supervision,snr_db,rate,time,estimate_1", 0), 0u);
}

TEST(AnfCli, ExitCodeIsZeroWhenEverySupervisedRunConvergesAndOneOtherwise) {
  json c = base_config();
  c["anf"]["methods"] = {"sgn"};
  c["anf"]["supervision"] = true;
  c["anf"]["snr_db"] = {40};
  c["anf"]["tracking"]["enabled"] = false;
  c["anf"]["trace"]["enabled"] = false;
  const fs::path ok_dir = rgeso::test::scratch("ok");
  const rgeso::test::CliResult ok = rgeso::test::run_cli("anf '" + write_config(c, ok_dir).string() + "' --quiet -o '" + (ok_dir / "out").string() + "'", ok_dir);
  EXPECT_EQ(ok.code, 0) << ok.err;
  // The same with an unreachable tolerance: no run converges -> exit 1, report still written.
  c["anf"]["tolerance"] = 1e-12;
  const fs::path bad_dir = rgeso::test::scratch("requirement");
  const rgeso::test::CliResult bad =
      rgeso::test::run_cli("anf '" + write_config(c, bad_dir).string() + "' --quiet -o '" + (bad_dir / "out").string() + "'", bad_dir);
  EXPECT_EQ(bad.code, 1) << bad.err;
  const json report = json::parse(rgeso::test::slurp(bad_dir / "out" / "report.json"));
  EXPECT_FALSE(report.at("anf").at("requirement").at("satisfied").get<bool>());
}

TEST(AnfCli, BadInputExitsTwoNamingThePointer) {
  struct Case {
    const char* pointer;
    json value;
    const char* expected;
  };
  const Case cases[] = {
      {"/anf/bogus", 1, "/anf/bogus"},
      {"/anf/runs", 0, "/anf/runs"},
      {"/anf/runs", "ten", "/anf/runs"},
      {"/anf/lambda_inf", 1.5, "/anf/lambda_inf"},
      {"/anf/methods", json::array({"rlm", "lms"}), "/anf/methods/1"},
      {"/anf/supervision", "yes", "/anf/supervision"},
      {"/anf/prefilter/enabled", 1, "/anf/prefilter/enabled"},
      {"/anf/tracking/rates", json::array({1e6}), "/anf/tracking/rates"},
      {"/anf/trace/colour", "red", "/anf/trace/colour"},
      {"/anf/sample_time", 1e-2, "/disturbances"},  // 600 rad/s above pi/dT = 314 rad/s
  };
  int k = 0;
  for (const Case& c : cases) {
    json cfg = base_config();
    cfg[json::json_pointer(c.pointer)] = c.value;
    const fs::path dir = rgeso::test::scratch("bad" + std::to_string(k++));
    const rgeso::test::CliResult r = rgeso::test::run_cli("anf '" + write_config(cfg, dir).string() + "' -o '" + (dir / "out").string() + "'", dir);
    EXPECT_EQ(r.code, 2) << c.pointer << ": " << r.err;
    EXPECT_NE(r.err.find(c.expected), std::string::npos) << c.pointer << ": " << r.err;
    EXPECT_FALSE(fs::exists(dir / "out" / "report.json")) << c.pointer;
  }
}

}  // namespace
