// `rgeso-tune robust-check` end to end on configs/vcm_paper.json: the paper's Figure 5
// verdict at +-10 % (exit 0, robustly_stable), a sweep (robust.sweep, the +-50 % entry
// not_robust), the Section 6.3 Monte Carlo and delay keys, the output files, bad
// --sweep input (exit 2, message naming the option, no report) and a bad robust section
// (exit 2 naming the JSON pointer).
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

const fs::path kPaper = fs::path(RGESO_SOURCE_DIR) / "configs" / "vcm_paper.json";

TEST(RobustCli, PaperDesignTenPercentIsRobustlyStable) {
  ASSERT_TRUE(fs::exists(kPaper)) << kPaper << ": shipped config missing";
  const fs::path dir = rgeso::test::scratch("ten");
  const rgeso::test::CliResult r = rgeso::test::run_cli("robust-check '" + kPaper.string() + "' --variation 0.1 --perturb 0.5 --samples 1000 --seed 1 -o '" +
                               (dir / "out").string() + "' --json",
                           dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const json stdout_report = json::parse(r.out);  // --json: the report and nothing else
  const json rep = json::parse(rgeso::test::slurp(dir / "out" / "report.json"));
  EXPECT_EQ(stdout_report, rep);
  EXPECT_EQ(rep.at("command"), "robust-check");
  const json& rb = rep.at("robust");
  // The required keys (docs/robust.md).
  EXPECT_EQ(rb.at("verdict"), "robustly_stable");
  EXPECT_DOUBLE_EQ(rb.at("variation").get<double>(), 0.1);
  EXPECT_GE(rb.at("certified_variation").get<double>(), 0.30);  // issue 4
  EXPECT_GT(rb.at("min_margin").get<double>(), 0.0);
  EXPECT_GT(rb.at("critical_frequency").get<double>(), 300.0);
  EXPECT_LT(rb.at("critical_frequency").get<double>(), 700.0);
  // Design notes section 4: largest angular gap about 3.78 rad near 406 rad/s.
  EXPECT_NEAR(rb.at("min_angular_gap_rad").get<double>(), 3.78, 0.01);
  EXPECT_TRUE(rb.at("coverage").at("certified").get<bool>());
  EXPECT_TRUE(rb.at("counter_example").is_null());
  // Section 6.3: 1000 perturbed plants (+ 8 corners) at +-50 %, all stable.
  const json& mc = rb.at("plant_monte_carlo");
  EXPECT_EQ(mc.at("samples"), 1000);
  EXPECT_EQ(mc.at("stable").get<int>(), 1000 + mc.at("corners").get<int>());
  EXPECT_TRUE(mc.at("all_stable").get<bool>());
  // Delay tolerance equals t_m = 0.2790 ms (Table 5), unstable just above it.
  const json& d = rb.at("delay");
  EXPECT_NEAR(d.at("delay_margin_s").get<double>() * 1e3, 0.2790, 1e-4);
  EXPECT_NEAR(d.at("ratio").get<double>(), 1.0, 2e-3);
  EXPECT_TRUE(d.at("unstable_above_margin").get<bool>());
  // Files: the Figure 5 SVG and the CSV of hull vertices.
  const std::string svg = rgeso::test::slurp(dir / "out" / "value_sets.svg");
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("<polygon"), std::string::npos);
  const std::string csv = rgeso::test::slurp(dir / "out" / "value_sets.csv");
  EXPECT_EQ(csv.rfind("frequency,kind,index,re,im,margin,tolerance\n", 0), 0u);
  EXPECT_NE(csv.find(",hull,"), std::string::npos);
  EXPECT_TRUE(fs::exists(dir / "out" / "report.md"));
}

TEST(RobustCli, SweepListsEveryVariation) {
  ASSERT_TRUE(fs::exists(kPaper)) << kPaper << ": shipped config missing";
  const fs::path dir = rgeso::test::scratch("sweep");
  const rgeso::test::CliResult r = rgeso::test::run_cli("robust-check '" + kPaper.string() + "' --sweep 0.1:0.5:0.2 --quiet -o '" + (dir / "out").string() + "'", dir);
  ASSERT_EQ(r.code, 0) << r.err;  // the exit status follows the config's own ranges (+-10 %)
  EXPECT_TRUE(r.out.empty());      // --quiet
  const json rb = json::parse(rgeso::test::slurp(dir / "out" / "report.json")).at("robust");
  const json& sw = rb.at("sweep");
  ASSERT_EQ(sw.size(), 3u);
  EXPECT_NEAR(sw[0].at("variation").get<double>(), 0.1, 1e-12);
  EXPECT_NEAR(sw[1].at("variation").get<double>(), 0.3, 1e-12);
  EXPECT_NEAR(sw[2].at("variation").get<double>(), 0.5, 1e-12);
  EXPECT_EQ(sw[0].at("verdict"), "robustly_stable");
  EXPECT_EQ(sw[1].at("verdict"), "robustly_stable");  // only with box refinement
  EXPECT_FALSE(sw[1].at("plain_hull_sufficient").get<bool>());
  EXPECT_EQ(sw[2].at("verdict"), "not_robust");  // the vertex (100, 600, 900) rad/s is unstable
  EXPECT_FALSE(sw[2].at("counter_example").is_null());
  EXPECT_GT(sw[2].at("counter_example").at("spectral_abscissa").get<double>(), 0.0);
}

TEST(RobustCli, NotRobustExitsOne) {
  ASSERT_TRUE(fs::exists(kPaper)) << kPaper << ": shipped config missing";
  const fs::path dir = rgeso::test::scratch("wide");
  const rgeso::test::CliResult r = rgeso::test::run_cli("robust-check '" + kPaper.string() + "' --variation 0.5 --quiet -o '" + (dir / "out").string() + "'", dir);
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_EQ(json::parse(rgeso::test::slurp(dir / "out" / "report.json")).at("robust").at("verdict"), "not_robust");
}

TEST(RobustCli, BadSweepIsBadInputWithoutReport) {
  ASSERT_TRUE(fs::exists(kPaper)) << kPaper << ": shipped config missing";
  for (const std::string bad : {"0.1:0.5", "0.5:0.1:0.1", "a:b:c", "0.1:0.5:0", "0.1:1.5:0.1", "0.1:0.2:0.1:0.3"}) {
    const fs::path dir = rgeso::test::scratch("bad" + std::to_string(std::hash<std::string>{}(bad)));
    const rgeso::test::CliResult r = rgeso::test::run_cli("robust-check '" + kPaper.string() + "' --sweep '" + bad + "' -o '" + (dir / "out").string() + "'", dir);
    EXPECT_EQ(r.code, 2) << bad << ": " << r.err;
    EXPECT_NE(r.err.find("--sweep"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / "out" / "report.json")) << bad;
  }
}

TEST(RobustCli, BadRobustSectionNamesThePointer) {
  ASSERT_TRUE(fs::exists(kPaper)) << kPaper << ": shipped config missing";
  const fs::path dir = rgeso::test::scratch("section");
  json cfg = json::parse(rgeso::test::slurp(kPaper));
  cfg["robust"] = json{{"variation", 1.5}};
  const fs::path path = dir / "cfg.json";
  std::ofstream(path) << cfg.dump(2);
  rgeso::test::CliResult r = rgeso::test::run_cli("robust-check '" + path.string() + "' -o '" + (dir / "out").string() + "'", dir);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("/robust/variation"), std::string::npos) << r.err;
  cfg["robust"] = json{{"variation", 0.1}, {"no_such_key", 1}};
  std::ofstream(path) << cfg.dump(2);
  r = rgeso::test::run_cli("robust-check '" + path.string() + "' -o '" + (dir / "out").string() + "'", dir);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("/robust/no_such_key"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "out" / "report.json"));
  // A valid section is used: +-20 % from the config with the plain hull test only is
  // inconclusive (exit 1), docs/paper-notes.md section 4.
  cfg["robust"] = json{{"variation", 0.2}, {"max_box_splits", 0}, {"certified_variation", false}, {"delay", false}};
  std::ofstream(path) << cfg.dump(2);
  r = rgeso::test::run_cli("robust-check '" + path.string() + "' --quiet -o '" + (dir / "out").string() + "'", dir);
  EXPECT_EQ(r.code, 1) << r.err;
  const json rb = json::parse(rgeso::test::slurp(dir / "out" / "report.json")).at("robust");
  EXPECT_EQ(rb.at("verdict"), "inconclusive");
  EXPECT_TRUE(rb.at("certified_variation").is_null());
  EXPECT_FALSE(rb.contains("delay"));
}

}  // namespace
