// `tune` on the sampled-data loop (docs/digital.md) through the CLI: the 50 kHz config
// passes and its report's sampled figures are the export's of the same design (an
// independent run of `export` on the tuned design), the 20 kHz one needs the controller
// gains tuned too (with them fixed, an honest infeasible naming its binding requirement),
// and bad input is exit 2; the plots of the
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

// 20 kHz with one sample of delay (issue 23): with the config's state feedback no design
// meets the margins (tuning.sampled_gains fixed: an honest infeasible naming the binding
// requirement); by default (auto) the controller gains are tuned too, the run exits 0,
// and `export` of the tuned design with the tuned gains gives the same sampled margins,
// every one of them met.
TEST(TuneSampledCli, TwentyKilohertzMeetsTheSpecWithTheControllerGainsTuned) {
  json fixed = read_json(source_path("configs/vcm_tune_20khz.json"));
  fixed["tuning"]["sampled_gains"] = "fixed";
  const std::string fdir = temp_dir("tune_20khz_fixed");
  const CliResult f = run_cli("tune " + write_temp_config("fixed_20khz", fixed.dump()) + " -o '" + fdir + "' --quiet", fdir + "_run");
  ASSERT_EQ(f.code, 1) << f.err;
  const json fj = read_json(fdir + "/report.json");
  EXPECT_EQ(fj["tuning"]["sampled"]["status"], "infeasible");
  EXPECT_EQ(fj["tuning"]["sampled"]["controller_gains_tuned"], false);
  ASSERT_TRUE(fj["tuning"]["sampled"]["binding"].is_object());
  const std::string name = fj["tuning"]["sampled"]["binding"]["constraint"];
  bool missed = false;
  for (const json& c : fj["constraints"]) missed = missed || (c["name"] == name && !c["satisfied"].get<bool>());
  EXPECT_TRUE(missed) << name;

  const std::string dir = temp_dir("tune_20khz");
  const CliResult r = run_cli("tune " + source_path("configs/vcm_tune_20khz.json") + " -o '" + dir + "' --quiet", dir + "_run");
  ASSERT_EQ(r.code, 0) << r.err;
  const json j = read_json(dir + "/report.json");
  EXPECT_EQ(j["tuning"]["sampled"]["controller_gains_tuned"], true);
  EXPECT_EQ(j["design"]["controller_gains"], j["tuning"]["sampled"]["controller_gains"]);
  for (const json& c : j["constraints"]) EXPECT_TRUE(c["satisfied"].get<bool>()) << c.dump();
  json cfg = read_json(source_path("configs/vcm_tune_20khz.json"));
  cfg["controller"] = {{"gains", j["design"]["controller_gains"]}};
  cfg["design"] = {{"omega_o", j["design"]["omega_o"]}, {"zeta_n", j["design"]["zeta_n"]}, {"zeta_d", j["design"]["zeta_d"]}};
  const std::string edir = temp_dir("export_20khz");
  ASSERT_EQ(run_cli("export " + write_temp_config("tuned_20khz", cfg.dump()) + " -o '" + edir + "' --quiet", edir + "_run").code, 0);
  const json e = read_json(edir + "/report.json");
  for (const char* k : {"phase_margin_deg", "gain_margin_db"}) {
    const double a = j["implementation"]["margins"][k].get<double>(), b = e["implementation"]["margins"][k].get<double>();
    EXPECT_NEAR(a, b, 1e-6 * std::abs(b)) << k;
  }
  EXPECT_GE(e["implementation"]["margins"]["phase_margin_deg"].get<double>(), 30.0 - 0.01);
  EXPECT_GE(std::abs(e["implementation"]["margins"]["gain_margin_db"].get<double>()), 6.0 - 0.01);
  EXPECT_GE(e["implementation"]["modulus_margin"].get<double>(), 0.5 - 1e-4);
  EXPECT_LE(e["implementation"]["gdy_peak_db"].get<double>(), -40.0 + 0.01);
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
