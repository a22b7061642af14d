// `rgeso-tune simulate`: the shipped config (files, report keys, the report's figures
// recomputed from simulation.csv), and bad input: exit 2 with the key's pointer, nothing
// written (the duration cap, a schedule frequency outside its range, negative noise, an
// unknown plant mode, no sampling frequency).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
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
  EXPECT_TRUE(s.at("settled_before_window").get<bool>());
  EXPECT_LT(s.at("residual_ratio").get<double>(), 0.5);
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
  expect_bad("fs", [](json& c) { c["implementation"].erase("sampling_frequency_hz"); },
             "/implementation/sampling_frequency_hz");
  expect_bad("times", [](json& c) { c["simulation"]["disturbances"][1]["times"] = json::array({0.0, 2.0, 1.0}); },
             "/simulation/disturbances/1/times/2");
}

}  // namespace
}  // namespace rgeso::test
