// `tune` on the sampled-data loop (docs/digital.md) through the CLI: the 50 kHz config
// passes and its report's sampled figures are the export's of the same design (an
// independent run of `export` on the tuned design), the 20 kHz one is an honest
// infeasible naming its binding requirement, and bad input is exit 2; the plots of the
// continuous and the sampled loop each mark their own margins.
#include <gtest/gtest.h>

#include <cmath>

#include "cli_util.h"
#include "nyquist_check.h"
#include "svg_marks.h"

namespace rgeso::test {
namespace {

using nlohmann::json;

TEST(TuneSampledCli, FiftyKilohertzMeetsTheSpecAndExportAgrees) {
  const std::string dir = temp_dir("tune_50khz");
  const CliResult r = run_cli("tune " + source_path("configs/vcm_tune_50khz.json") + " -o '" + dir + "' --quiet", dir + "_run");
  ASSERT_EQ(r.code, 0) << r.err;
  const json j = read_json(dir + "/report.json");
  EXPECT_EQ(j["tuning"]["domain"], "sampled");
  EXPECT_EQ(j["tuning"]["sampled"]["binding"], nullptr);
  for (const json& c : j["constraints"]) EXPECT_TRUE(c["satisfied"].get<bool>()) << c.dump();
  // The tuned design through `export` at the same rate: the same sampled margins.
  json cfg = read_json(source_path("configs/vcm_tune_50khz.json"));
  cfg["design"] = {{"omega_o", j["design"]["omega_o"]}, {"zeta_n", j["design"]["zeta_n"]}, {"zeta_d", j["design"]["zeta_d"]}};
  const std::string path = write_temp_config("tuned_50khz", cfg.dump());
  const std::string edir = temp_dir("export_50khz");
  ASSERT_EQ(run_cli("export " + path + " -o '" + edir + "' --quiet", edir + "_run").code, 0);
  const json e = read_json(edir + "/report.json");
  const double pm_tune = j["implementation"]["margins"]["phase_margin_deg"].get<double>();
  const double pm_export = e["implementation"]["margins"]["phase_margin_deg"].get<double>();
  EXPECT_NEAR(pm_tune, pm_export, 1e-6 * std::abs(pm_export));
  EXPECT_GE(pm_export, 30.0 - 0.01);
  EXPECT_GE(e["implementation"]["modulus_margin"].get<double>(), 0.5 - 1e-4);
  // The plots: nyquist.svg is the continuous loop's with its own modulus margin, and
  // nyquist_sampled.svg the sampled loop's (tests/nyquist_check.h); bode_loop.svg marks
  // the continuous crossings (on the continuous L it draws).
  {
    SCOPED_TRACE("nyquist.svg");
    expect_nyquist_marks(slurp(dir + "/nyquist.svg"), j["implementation"]["continuous"]["modulus_margin"].get<double>());
  }
  {
    SCOPED_TRACE("nyquist_sampled.svg");
    expect_nyquist_marks(slurp(dir + "/nyquist_sampled.svg"), j["implementation"]["modulus_margin"].get<double>());
  }
  EXPECT_EQ(svg_groups(slurp(dir + "/bode_loop.svg"), "gain-crossing").size(),
            j["implementation"]["continuous"]["margins"]["gain_crossings"].size());
  EXPECT_EQ(svg_groups(slurp(dir + "/bode_loop_sampled.svg"), "gain-crossing").size(),
            j["implementation"]["margins"]["gain_crossings"].size());
}

TEST(TuneSampledCli, TwentyKilohertzIsInfeasibleWithTheBindingRequirement) {
  const std::string dir = temp_dir("tune_20khz");
  const CliResult r = run_cli("tune " + source_path("configs/vcm_tune_20khz.json") + " -o '" + dir + "' --quiet", dir + "_run");
  ASSERT_EQ(r.code, 1) << r.err;
  const json j = read_json(dir + "/report.json");
  EXPECT_EQ(j["tuning"]["sampled"]["status"], "infeasible");
  ASSERT_TRUE(j["tuning"]["sampled"]["binding"].is_object());
  const std::string name = j["tuning"]["sampled"]["binding"]["constraint"];
  bool missed = false;
  for (const json& c : j["constraints"]) missed = missed || (c["name"] == name && !c["satisfied"].get<bool>());
  EXPECT_TRUE(missed) << name;
}

TEST(TuneSampledCli, BadRateAndRobustGoalAreExit2) {
  expect_one_line_exit_2(run_cli("tune " + source_path("configs/vcm_tune_margins.json") + " --fs -3"), "--fs");
  json cfg = read_json(source_path("configs/vcm_tune_robust.json"));
  cfg["implementation"] = {{"sampling_frequency_hz", 50000}};
  expect_one_line_exit_2(run_cli("tune " + write_temp_config("robust_sampled", cfg.dump())), "/spec/robust_variation");
  json low = read_json(source_path("configs/vcm_tune_50khz.json"));
  low["implementation"]["sampling_frequency_hz"] = 150;  // Nyquist 471 rad/s below the 600 rad/s disturbance
  expect_one_line_exit_2(run_cli("tune " + write_temp_config("nyquist_sampled", low.dump())), "sampling_frequency_hz");
}

}  // namespace
}  // namespace rgeso::test
