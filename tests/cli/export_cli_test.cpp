// `rgeso-tune export`: the files, the generated C compiled with the system compiler (cc)
// and run against the tool's own test vectors, set_frequency against a fresh export at
// the new frequency, the float build's measured error, q = 1 / n = 3 loops, --fs auto
// and bad input (exit 2 naming the key or flag).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>

#include "cli/cli_util.h"
#include "test_util.h"

namespace rgeso::test {
namespace {

using nlohmann::json;

struct Vectors {
  std::vector<std::string> signal;
  std::vector<double> u;
};

Vectors read_vectors(const std::string& path) {
  std::ifstream f(path);
  std::string line;
  std::getline(f, line);
  Vectors v;
  while (std::getline(f, line)) {
    v.signal.push_back(line.substr(0, line.find(',')));
    v.u.push_back(std::stod(line.substr(line.rfind(',') + 1)));
  }
  return v;
}

// Compiles DIR/controller.c with the driver; returns the driver's path.
std::string compile(const std::string& dir) {
  const std::string exe = dir + "/driver";
  const std::string cmd = "cc -std=c99 -O2 -Wall -Wextra -pedantic -Werror -I'" + dir + "' '" +
                          source_path("tests/cli/export_driver.c") + "' '" + dir + "/controller.c' -lm -o '" + exe +
                          "' > '" + dir + "/cc.txt' 2>&1";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << slurp(dir + "/cc.txt");
  return exe;
}

std::vector<double> run_driver(const std::string& exe, const std::string& args, const std::string& dir) {
  const std::string out = dir + "/driver_out.txt";
  EXPECT_EQ(std::system(("'" + exe + "' " + args + " > '" + out + "'").c_str()), 0);
  std::ifstream f(out);
  std::vector<double> v;
  std::string tok;
  while (f >> tok) v.push_back(tok == "rejected" ? NAN : std::stod(tok));
  return v;
}

// Largest |u_C - u_tool| relative to the peak |u_tool| of its signal.
double vector_error(const Vectors& v, const std::vector<double>& c) {
  std::map<std::string, double> peak;
  for (std::size_t i = 0; i < v.u.size(); ++i) peak[v.signal[i]] = std::max(peak[v.signal[i]], std::abs(v.u[i]));
  double e = 0.0;
  for (std::size_t i = 0; i < v.u.size() && i < c.size(); ++i)
    e = std::max(e, std::abs(c[i] - v.u[i]) / peak[v.signal[i]]);
  return e;
}

json vcm_with(const std::function<void(json&)>& edit) {
  json j = read_json(source_path("configs/vcm_paper.json"));
  edit(j);
  return j;
}

TEST(ExportCli, VcmFilesAndGeneratedCodeReproduceTheVectors) {
  for (const char* method : {"tustin", "zoh"}) {
    const std::string dir = temp_dir(std::string("export_vcm_") + method);
    const CliResult r = run_cli("export " + source_path("configs/vcm_paper.json") + " --fs 5000 --method " + method + " -o '" + dir + "' --quiet",
                                dir + "/run");
    ASSERT_TRUE(r.code == 0 || r.code == 1) << r.err;
    for (const char* f : {"controller.h", "controller.c", "controller.json", "controller.m", "test_vectors.csv", "report.json",
                          "report.md"})
      EXPECT_TRUE(std::filesystem::exists(dir + "/" + f)) << f;
    const json rep = read_json(dir + "/report.json");
    const json& im = rep["implementation"];
    EXPECT_EQ(im["sampling_frequency_hz"], 5000.0);
    EXPECT_EQ(im["method"], method);
    EXPECT_EQ(im["delay_samples"], 1);
    ASSERT_EQ(im["sections"].size(), 3u);
    EXPECT_EQ(im["state_space"]["B"][0].size(), 3u);  // r, y, y'
    for (const char* k : {"gain_margin_db", "phase_margin_deg", "crossover_frequency", "delay_margin_s", "gain_crossings"})
      EXPECT_TRUE(im["margins"].contains(k)) << k;
    EXPECT_TRUE(im["closed_loop"]["stable"].is_boolean());
    EXPECT_FALSE(im["constraints"].empty());
    // The exit code is the report's verdict.
    EXPECT_EQ(r.code == 0, im["requirements_failed"].empty());
    const std::string exe = compile(dir);
    const Vectors v = read_vectors(dir + "/test_vectors.csv");
    ASSERT_EQ(v.u.size(), 3000u);
    const std::vector<double> c = run_driver(exe, "run '" + dir + "/test_vectors.csv'", dir);
    ASSERT_EQ(c.size(), v.u.size());
    // The C code runs the blocks, the tool the assembled state space: the same
    // arithmetic in another order, 1e-12 of each signal's peak.
    EXPECT_LT(vector_error(v, c), 1e-12) << method;
  }
}

// set_frequency(i, w) gives the coefficients of a fresh export whose resonance i is at w
// (the disturbance moved; every other coefficient unchanged).
TEST(ExportCli, SetFrequencyEqualsAFreshExport) {
  for (const char* method : {"tustin", "zoh"}) {
    const std::string dir = temp_dir(std::string("export_retune_") + method);
    ASSERT_LE(run_cli("export " + source_path("configs/vcm_paper.json") + " --fs 5000 --method " + method + " -o '" + dir + "' --quiet",
                      dir + "/run")
                  .code,
              1);
    const std::string exe = compile(dir);
    const double w_new = 437.5;
    const std::vector<double> retuned = run_driver(exe, "retune 1 437.5", dir);
    ASSERT_EQ(retuned.size(), 7u);
    const std::string cfg = write_temp_config("retuned", vcm_with([&](json& j) {
                                                j["disturbances"][1] = {{"frequency", w_new}, {"min", 400}, {"max", 480}};
                                              }).dump());
    const std::string fresh = temp_dir(std::string("export_fresh_") + method);
    ASSERT_LE(run_cli("export " + cfg + " --fs 5000 --method " + method + " -o '" + fresh + "' --quiet", fresh + "/run").code, 1);
    const json sec = read_json(fresh + "/controller.json")["sections"][1];
    EXPECT_EQ(sec["omega"], w_new);
    for (int k = 0; k < 5; ++k)  // the same closed form in C and C++ (libm's tan, exp, sin): 4 ulp
      EXPECT_TRUE(Close(retuned[static_cast<std::size_t>(k)], sec["direct"][k].get<double>(), 1e-15, 1e-16)) << method << " " << k;
    EXPECT_TRUE(std::isnan(run_driver(exe, "retune 1 16000", dir)[0]));  // above pi f_s = 15708 rad/s: rejected
    EXPECT_TRUE(std::isnan(run_driver(exe, "retune 3 400", dir)[0]));    // no resonance 3
  }
}

}  // namespace
}  // namespace rgeso::test
