// `rgeso-tune simulate`: the shipped config (files, report keys, the report's figures
// recomputed from simulation.csv), and bad input: exit 2 with the key's pointer, nothing
// written (the duration cap, a schedule frequency outside its range, negative noise, an
// unknown plant mode, no sampling frequency).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

#include "cli/cli_util.h"
#include "test_util.h"

namespace rgeso::test {
namespace {

using nlohmann::json;

struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  std::size_t column(const std::string& name) const {
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return i;
    ADD_FAILURE() << "no column " << name;
    return 0;
  }
};

Csv read_csv(const std::string& path) {
  std::ifstream f(path);
  std::string line, cell;
  Csv c;
  std::getline(f, line);
  std::stringstream h(line);
  while (std::getline(h, cell, ',')) c.header.push_back(cell);
  while (std::getline(f, line)) {
    std::stringstream s(line);
    std::vector<double> row;
    while (std::getline(s, cell, ',')) row.push_back(std::stod(cell));
    c.rows.push_back(row);
  }
  return c;
}

json shipped() {
  std::ifstream f(source_path("configs/vcm_simulate.json"));
  return json::parse(f);
}

TEST(SimulateCli, ShippedConfigWritesItsFilesAndFigures) {
  const std::string out = temp_dir("simulate_vcm");
  const CliResult r = run_cli("simulate " + source_path("configs/vcm_simulate.json") + " -o " + out + " --quiet");
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* f : {"report.json", "report.md", "simulation.csv", "sim_output.svg", "sim_input.svg",
                        "sim_frequencies.svg", "sim_residual.svg", "sim_disturbance.svg"})
    EXPECT_TRUE(std::filesystem::exists(out + "/" + f)) << f;
  // The adaptive and the fixed run in panels of their own, adaptive first (neither hides
  // the other); the input and residual plots alike.
  for (const char* f : {"sim_output.svg", "sim_input.svg", "sim_residual.svg"}) {
    const std::string svg = slurp(out + "/" + f);
    std::size_t panels = 0;
    for (std::size_t k = svg.find("class='line-panel'"); k != std::string::npos; k = svg.find("class='line-panel'", k + 1)) ++panels;
    EXPECT_EQ(panels, 2u) << f;
    const std::size_t a = svg.find("data-label='adaptive (ANF)'"), x = svg.find("data-label='fixed design'");
    ASSERT_NE(a, std::string::npos) << f;
    ASSERT_NE(x, std::string::npos) << f;
    EXPECT_LT(a, x) << f;
  }
  const json rep = read_json(out + "/report.json");
  const json& s = rep.at("simulation");
  EXPECT_EQ(rep.at("command"), "simulate");
  EXPECT_EQ(s.at("samples"), 80001);
  EXPECT_EQ(s.at("sampling_frequency_hz"), 20000.0);
  // The figures from the CSV (one row per csv stride): RMS over the window of the
  // residuals and of d, their ratio in dB is the attenuation, the final frequencies.
  const Csv csv = read_csv(out + "/simulation.csv");
  const double start = s.at("window").at("start_s").get<double>();
  double d2 = 0, ra2 = 0, rf2 = 0;
  std::size_t n = 0;
  const std::size_t ct = csv.column("t"), cd = csv.column("d"), ca = csv.column("residual_adaptive"),
                    cf = csv.column("residual_fixed");
  for (const auto& row : csv.rows)
    if (row[ct] >= start - 1e-12) {
      d2 += row[cd] * row[cd];
      ra2 += row[ca] * row[ca];
      rf2 += row[cf] * row[cf];
      ++n;
    }
  ASSERT_GT(n, 1000u);
  EXPECT_TRUE(Close(std::sqrt(d2 / n), s.at("rms_disturbance").get<double>(), 0.02));
  EXPECT_TRUE(Close(std::sqrt(ra2 / n), s.at("adaptive").at("rms_residual").get<double>(), 0.03));
  EXPECT_TRUE(Close(std::sqrt(rf2 / n), s.at("fixed").at("rms_residual").get<double>(), 0.03));
  EXPECT_NEAR(20 * std::log10(std::sqrt(ra2 / d2)), s.at("adaptive").at("attenuation_db").get<double>(), 0.3);
  EXPECT_TRUE(Close(s.at("residual_ratio").get<double>(),
                    s.at("adaptive").at("rms_residual").get<double>() / s.at("fixed").at("rms_residual").get<double>(),
                    1e-12));
  // The config's schedule: 0 steps to 180, 1 drifts to 430, 2 stays at 600; the ANF ends
  // at each within the settling band, every estimate settled, well below the fixed design.
  const double expected[] = {180.0, 430.0, 600.0};
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(csv.rows.back()[csv.column("w_true_" + std::to_string(i))], expected[i]);
    EXPECT_TRUE(Close(s.at("disturbances").at(i).at("final_estimate").get<double>(), expected[i], 0.005)) << i;
    EXPECT_FALSE(s.at("disturbances").at(i).at("settling_time_s").is_null()) << i;
  }
  EXPECT_LT(s.at("residual_ratio").get<double>(), 0.5);
  // Every change measured again from the CSV (its own rows, one per stride): a row is in
  // band when |w_adaptive_i - w_true_i| <= tolerance w_true_i; the settling instant is the
  // first row of the change's interval from which every row to the interval's end is in
  // band. Agreement to a CSV stride (plus a sample).
  const double tol = s.at("settling_tolerance").get<double>();
  const double stride = csv.rows[1][ct] - csv.rows[0][ct];
  bool all_settled = true;
  for (std::size_t i = 0; i < 3; ++i) {
    const json& changes = s.at("disturbances").at(i).at("changes");
    const std::size_t cw = csv.column("w_true_" + std::to_string(i)), cu = csv.column("w_adaptive_" + std::to_string(i));
    for (std::size_t c = 0; c < changes.size(); ++c) {
      const double a = changes[c].at("time_s").get<double>();
      const double b = c + 1 < changes.size() ? changes[c + 1].at("time_s").get<double>() : 1e300;
      std::optional<double> settle;
      for (const auto& row : csv.rows) {
        if (row[ct] < a - 1e-12 || row[ct] >= b - 1e-12) continue;
        const bool in = std::abs(row[cu] - row[cw]) <= tol * row[cw];
        if (!in) settle.reset();
        else if (!settle) settle = row[ct] - a;
      }
      EXPECT_EQ(changes[c].at("settled").get<bool>(), settle.has_value()) << i << " " << c;
      if (settle && changes[c].at("settled").get<bool>()) {
        EXPECT_NEAR(changes[c].at("settling_time_s").get<double>(), *settle, stride + 1e-9) << i << " " << c;
      }
      if (!settle) all_settled = false;
    }
  }
  EXPECT_EQ(s.at("disturbances").at(0).at("changes").size(), 2u);  // steps at 1 and 2 s
  EXPECT_EQ(s.at("disturbances").at(1).at("changes").at(0).at("kind"), "ramp");
  EXPECT_TRUE(s.at("disturbances").at(2).at("changes").empty());
  if (!all_settled) {
    EXPECT_FALSE(s.at("settled_before_window").get<bool>());
  }
  // The requirement on the shipped schedule (issue 24): every change settled, each
  // step within 0.3 s, the ramp followed within 1 %.
  EXPECT_TRUE(all_settled);
  EXPECT_TRUE(s.at("settled_before_window").get<bool>());
  for (std::size_t i = 0; i < 2; ++i)
    for (const json& c : s.at("disturbances").at(i).at("changes")) {
      if (c.at("kind") == "step") {
        EXPECT_LE(c.at("settling_time_s").get<double>(), 0.3) << i;
      } else {
        EXPECT_LE(c.at("max_lag").get<double>(), 0.01) << i;
      }
    }
}

// Runs simulate on the shipped config with `edit` applied; expects exit 2 naming `pointer`.
void expect_bad(const std::string& name, const std::function<void(json&)>& edit, const std::string& pointer) {
  json cfg = shipped();
  edit(cfg);
  const std::string path = write_temp_config(name, cfg.dump(2));
  const std::string out = temp_dir("simulate_bad_" + name) + "/out";
  const CliResult r = run_cli("simulate " + path + " -o " + out);
  EXPECT_EQ(r.code, 2) << name << ": " << r.err;
  EXPECT_NE(r.err.find(pointer), std::string::npos) << name << ": " << r.err;
  EXPECT_FALSE(std::filesystem::exists(out + "/report.json")) << name;
  // validate says the config is not valid for simulate, at the same pointer (or rejects
  // it as a whole for a rule of the section itself).
  const CliResult v = run_cli("validate " + path + " --json");
  if (v.code == 0) {
    const json j = json::parse(v.out);
    EXPECT_FALSE(j.at("commands").at("simulate").at("valid").get<bool>()) << name;
    EXPECT_EQ(j.at("commands").at("simulate").at("pointer"), pointer) << name;
  } else {
    EXPECT_EQ(v.code, 2) << name;
    EXPECT_NE(v.err.find(pointer), std::string::npos) << name << ": " << v.err;
  }
}

TEST(SimulateCli, BadInputExits2NamingTheKey) {
  // 1000 s at 20 kHz: 2e7 samples, above the cap of 1e7.
  expect_bad("cap", [](json& c) { c["simulation"]["duration_s"] = 1000.0; }, "/simulation/duration_s");
  expect_bad("range", [](json& c) { c["simulation"]["disturbances"][0]["frequencies"][1] = 230.0; },
             "/simulation/disturbances/0/frequencies/1");
  expect_bad("noise", [](json& c) { c["simulation"]["noise_std"] = -1.0; }, "/simulation/noise_std");
  expect_bad("plant", [](json& c) { c["simulation"]["plant"] = "rk45"; }, "/simulation/plant");
  expect_bad("unknown", [](json& c) { c["simulation"]["durations"] = 1.0; }, "/simulation/durations");
  expect_bad(
      "delay_s", [](json& c) { c["implementation"]["delay_s"] = -1e-5; }, "/implementation/delay_s");
  expect_bad("fs", [](json& c) { c["implementation"].erase("sampling_frequency_hz"); },
             "/implementation/sampling_frequency_hz");
  expect_bad("times", [](json& c) { c["simulation"]["disturbances"][1]["times"] = json::array({0.0, 2.0, 1.0}); },
             "/simulation/disturbances/1/times/2");
}

}  // namespace
}  // namespace rgeso::test

namespace rgeso::test {
namespace {

TEST(SimulateCli, CampaignReportsItsDistributionsAndCsv) {
  // simulate --campaign: report key simulation.campaign, one level per noise level with
  // the run count, campaign.csv with one row per run whose figures give the level's
  // counts again (an independent count from the file); bad run count: exit 2 naming the flag.
  const std::string out = temp_dir("simulate_campaign");
  const CliResult r = run_cli("simulate " + source_path("configs/vcm_simulate.json") + " --campaign --campaign-runs 3 -o " +
                              out + " --quiet");
  ASSERT_EQ(r.code, 0) << r.err;
  const json c = read_json(out + "/report.json").at("simulation").at("campaign");
  ASSERT_EQ(c.at("levels").size(), 3u);
  std::size_t settled = 0;
  for (const json& l : c.at("levels")) {
    EXPECT_EQ(l.at("runs"), 3);
    settled += l.at("settled").get<std::size_t>();
    for (const char* k : {"step_settling_s", "ramp_max_lag", "attenuation_lost_db"}) EXPECT_TRUE(l.contains(k)) << k;
  }
  std::ifstream f(out + "/campaign.csv");
  std::string line;
  std::getline(f, line);
  EXPECT_EQ(line.rfind("noise_std,disturbance,kind,", 0), 0u);
  std::size_t rows = 0, settled_rows = 0;
  while (std::getline(f, line)) {
    ++rows;
    std::stringstream s(line);
    std::string cell;
    for (int k = 0; k < 8; ++k) std::getline(s, cell, ',');
    if (cell == "1") ++settled_rows;
  }
  EXPECT_EQ(rows, 9u);
  EXPECT_EQ(settled_rows, settled);
  const std::string bad = temp_dir("simulate_campaign_bad") + "/out";
  const CliResult b = run_cli("simulate " + source_path("configs/vcm_simulate.json") + " --campaign --campaign-runs 0 -o " + bad);
  EXPECT_EQ(b.code, 2) << b.err;
  EXPECT_NE(b.err.find("--campaign-runs"), std::string::npos) << b.err;
  EXPECT_FALSE(std::filesystem::exists(bad + "/report.json"));
}

}  // namespace
}  // namespace rgeso::test

namespace rgeso::test {
namespace {

TEST(SimulateCli, BsfControllerRunsLandausIndirectAdaptiveLoop) {
  // configs/vcm_simulate_bsf.json: simulation.controller bsf. The report's keys
  // (controller, adaptive.redesigns, redesign_time_us), the step tracked and the adaptive
  // attenuation far below the fixed BSF's (which keeps its notch at 200 rad/s); the CSV's
  // final estimate is the report's. A bsf controller without a bsf section: exit 2 at /bsf.
  const std::string out = temp_dir("simulate_bsf");
  const CliResult r = run_cli("simulate " + source_path("configs/vcm_simulate_bsf.json") + " -o " + out + " --quiet");
  ASSERT_EQ(r.code, 0) << r.err;
  const json s = read_json(out + "/report.json").at("simulation");
  EXPECT_EQ(s.at("controller"), "bsf");
  EXPECT_GT(s.at("adaptive").at("redesigns").get<int>(), 0);
  EXPECT_GT(s.at("adaptive").at("redesign_time_us").get<double>(), 0.0);
  EXPECT_TRUE(s.at("disturbances").at(0).at("changes").at(0).at("settled").get<bool>());
  EXPECT_LT(s.at("adaptive").at("attenuation_db").get<double>(), s.at("fixed").at("attenuation_db").get<double>() - 40);
  const Csv csv = read_csv(out + "/simulation.csv");
  EXPECT_TRUE(Close(csv.rows.back()[csv.column("w_adaptive_0")],
                    s.at("disturbances").at(0).at("final_estimate").get<double>(), 1e-9));
  std::ifstream f(source_path("configs/vcm_simulate_bsf.json"));
  json cfg = json::parse(f);
  cfg.erase("bsf");
  const std::string path = write_temp_config("simulate_bsf_no_section", cfg.dump());
  const CliResult b = run_cli("simulate " + path + " -o " + temp_dir("simulate_bsf_bad") + "/out");
  EXPECT_EQ(b.code, 2) << b.err;
  EXPECT_NE(b.err.find("/bsf"), std::string::npos) << b.err;
}

}  // namespace
}  // namespace rgeso::test
