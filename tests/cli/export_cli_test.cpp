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
#include <iostream>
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
                                dir + "_run");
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
                      dir + "_run")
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
    ASSERT_LE(run_cli("export " + cfg + " --fs 5000 --method " + method + " -o '" + fresh + "' --quiet", fresh + "_run").code, 1);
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

namespace rgeso::test {
namespace {

// Gp = 2 / ((s + 1)(s + 2)(s + 5)), n = 3, q = 1, full observer (n_o = 3), one
// resonance (tests/implementation/loops.h has the same loop for the library tests).
json third_order_config(const std::string& precision) {
  return json::parse(R"({
    "name": "n = 3, q = 1",
    "plant": {"num": [2], "den": [1, 8, 17, 10]},
    "b0": 2, "relative_order": 3, "measured_derivatives": 1,
    "controller": {"bandwidth": 20, "state_feedback": "observer"},
    "observer": {"type": "rgeso", "plant_states": 3, "disturbance_states": 1},
    "disturbances": [{"frequency": 40}],
    "design": {"omega_o": 150, "zeta_n": [8], "zeta_d": [0.4]},
    "implementation": {"sampling_frequency_hz": 2000, "method": "tustin", "delay_samples": 1, "precision": ")" +
                     precision + R"("}
  })");
}

// The generated C of a q = 1, n = 3 loop, double and float. Float: the measured error of
// the float build against the double vectors, relative to each signal's peak, stays below
// 1e-5 (measured 3.4e-7, docs/implementation.md); double: 1e-12.
TEST(ExportCli, ThirdOrderLoopDoubleAndFloat) {
  for (const char* precision : {"double", "float"}) {
    const std::string cfg = write_temp_config(std::string("n3_") + precision, third_order_config(precision).dump());
    const std::string dir = temp_dir(std::string("export_n3_") + precision);
    const CliResult r = run_cli("export " + cfg + " -o '" + dir + "' --quiet", dir + "_run");
    ASSERT_LE(r.code, 1) << r.err;
    const json im = read_json(dir + "/report.json")["implementation"];
    EXPECT_EQ(im["precision"], precision);
    EXPECT_EQ(im["state_space"]["B"][0].size(), 2u);  // r, y
    if (std::string(precision) == "float") {
      EXPECT_TRUE(im.contains("rounded"));
    }
    const std::string exe = compile(dir);
    const Vectors v = read_vectors(dir + "/test_vectors.csv");
    const double e = vector_error(v, run_driver(exe, "run '" + dir + "/test_vectors.csv'", dir));
    std::cout << "[ MEASURED ] " << precision << " C build vs double vectors: " << e << "\n";
    EXPECT_LT(e, std::string(precision) == "double" ? 1e-12 : 1e-5);
  }
}

// --fs auto: the bracket the search ends on is honest (the lowest f_s found passes, the
// failing end of the bracket fails), and the continuous rule W_c / pi is reported beside it.
TEST(ExportCli, FsAutoBracket) {
  const std::string dir = temp_dir("export_auto");
  const CliResult r = run_cli("export " + source_path("configs/vcm_paper.json") + " --fs auto --delay-samples 0 -o '" + dir +
                                  "' --quiet",
                              dir + "_run");
  ASSERT_EQ(r.code, 0) << r.err;
  const json im = read_json(dir + "/report.json")["implementation"];
  const double fmin = im["minimum_sampling_frequency_hz"].get<double>();
  const double fail = im["search"]["highest_failing_hz"].get<double>();
  EXPECT_TRUE(im["continuous_rule_sampling_frequency_hz"].is_number());
  ASSERT_GT(fail, 0.0);
  EXPECT_LT(fmin / fail, 1.0051);
  auto code_at = [&](double fs) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.17g", fs);
    return run_cli("export " + source_path("configs/vcm_paper.json") + " --fs " + buf + " --delay-samples 0 -o '" + dir +
                       "/at' --quiet",
                   dir + "/run_at")
        .code;
  };
  EXPECT_EQ(code_at(fmin), 0);
  EXPECT_EQ(code_at(fail), 1);
}

TEST(ExportCli, BadInputNamesTheKeyAndWritesNothing) {
  struct Case {
    std::string args;
    std::string names;
  };
  const std::string vcm = source_path("configs/vcm_paper.json");
  auto with = [&](const char* name, const char* ptr, json value) {
    json j = read_json(vcm);
    j[json::json_pointer(ptr)] = value;
    return write_temp_config(name, j.dump());
  };
  const std::vector<Case> cases = {
      {vcm + " --fs 0", "--fs"},
      {vcm + " --fs -5", "--fs"},
      {vcm + " --fs fast", "--fs"},
      {vcm + " --fs 100", "--fs"},  // Nyquist 314 rad/s below the disturbances' 660 rad/s
      {vcm + " --fs 5000 --method bilinear", "--method"},
      {vcm + " --fs 5000 --delay-samples -1", "--delay-samples"},
      {with("neg_delay", "/implementation", {{"delay_samples", -1}}) + " --fs 5000", "/implementation/delay_samples"},
      {with("bad_method", "/implementation", {{"method", "bilinear"}}) + " --fs 5000", "/implementation/method"},
      {with("zero_fs", "/implementation", {{"sampling_frequency_hz", 0}}), "/implementation/sampling_frequency_hz"},
      {with("low_fs", "/implementation", {{"sampling_frequency_hz", 200}}), "/implementation/sampling_frequency_hz"},
  };
  for (const Case& c : cases) {
    const std::string dir = temp_dir("export_bad");
    const CliResult r = run_cli("export " + c.args + " -o '" + dir + "/out'", dir);
    EXPECT_EQ(r.code, 2) << c.args << "\n"
                         << r.err;
    EXPECT_NE(r.err.find(c.names), std::string::npos) << c.args << "\n"
                                                      << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir + "/out/report.json")) << c.args;
  }
}

}  // namespace
}  // namespace rgeso::test
