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

#include <Eigen/Dense>
#include <complex>

#include "cli/cli_util.h"
#include "nyquist_check.h"
#include "svg_marks.h"
#include "test_util.h"

namespace rgeso::test {
namespace {

using nlohmann::json;

struct Vectors {
  std::vector<std::string> signal;
  std::vector<double> u, f_hat;
};

Vectors read_vectors(const std::string& path) {
  std::ifstream f(path);
  std::string line;
  std::getline(f, line);
  Vectors v;
  while (std::getline(f, line)) {
    v.signal.push_back(line.substr(0, line.find(',')));
    const std::size_t last = line.rfind(','), before = line.rfind(',', last - 1);
    v.u.push_back(std::stod(line.substr(last + 1)));
    v.f_hat.push_back(std::stod(line.substr(before + 1, last - before - 1)));
  }
  return v;
}

// Compiles DIR/<source> with tests/cli/<driver>; returns the driver's path.
std::string compile(const std::string& dir, const std::string& driver = "export_driver.c",
                    const std::string& source = "controller.c") {
  const std::string exe = dir + "/" + driver + ".exe";
  const std::string cmd = "cc -std=c99 -O2 -Wall -Wextra -pedantic -Werror -I'" + dir + "' '" +
                          source_path("tests/cli/" + driver) + "' '" + dir + "/" + source + "' -lm -o '" + exe +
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

// The driver's "run" output: u and f_hat per row.
struct DriverRun {
  std::vector<double> u, f_hat;
};
DriverRun run_vectors(const std::string& exe, const std::string& dir) {
  const std::vector<double> out = run_driver(exe, "run '" + dir + "/test_vectors.csv'", dir);
  DriverRun r;
  for (std::size_t i = 0; i + 1 < out.size(); i += 2) {
    r.u.push_back(out[i]);
    r.f_hat.push_back(out[i + 1]);
  }
  return r;
}

// Largest |x_C - x_tool| relative to the peak |x_tool| of its signal (x = u or f_hat).
double vector_error(const Vectors& v, const std::vector<double>& c, bool f_hat = false) {
  const std::vector<double>& x = f_hat ? v.f_hat : v.u;
  std::map<std::string, double> peak;
  for (std::size_t i = 0; i < x.size(); ++i) peak[v.signal[i]] = std::max(peak[v.signal[i]], std::abs(x[i]));
  double e = 0.0;
  for (std::size_t i = 0; i < x.size() && i < c.size(); ++i) e = std::max(e, std::abs(c[i] - x[i]) / peak[v.signal[i]]);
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
    const DriverRun c = run_vectors(exe, dir);
    ASSERT_EQ(c.u.size(), v.u.size());
    // The C code runs the blocks, the tool the assembled state space: the same
    // arithmetic in another order, 1e-12 of each signal's peak; f_hat (the ANF's input) too.
    EXPECT_LT(vector_error(v, c.u), 1e-12) << method;
    EXPECT_LT(vector_error(v, c.f_hat, true), 1e-12) << method;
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
    // Default compensation with one sample of delay: the predictor (6 taps for 3 resonances).
    ASSERT_EQ(retuned.size(), 7u + 6u);
    const std::string cfg = write_temp_config("retuned", vcm_with([&](json& j) {
                                                           j["disturbances"][1] = {{"frequency", w_new}, {"min", 400}, {"max", 480}};
                                                         }).dump());
    const std::string fresh = temp_dir(std::string("export_fresh_") + method);
    ASSERT_LE(run_cli("export " + cfg + " --fs 5000 --method " + method + " -o '" + fresh + "' --quiet", fresh + "_run").code, 1);
    const json sec = read_json(fresh + "/controller.json")["sections"][1];
    EXPECT_EQ(sec["omega"], w_new);
    for (int k = 0; k < 5; ++k)  // the same closed form in C and C++ (libm's tan, exp, sin): 4 ulp
      EXPECT_TRUE(Close(retuned[static_cast<std::size_t>(k)], sec["direct"][k].get<double>(), 1e-15, 1e-16)) << method << " " << k;
    // The predictor's taps recomputed by the generated set_frequency (the same operations as
    // predictor_taps in C++, libm's sin and cos): those of the fresh export.
    const json p = read_json(fresh + "/controller.json")["predictor"];
    ASSERT_EQ(p.size(), 6u);
    for (std::size_t k = 0; k < 6; ++k)
      EXPECT_TRUE(Close(retuned[7 + k], p[k].get<double>(), 1e-13, 1e-13)) << method << " tap " << k;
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
    const double e = vector_error(v, run_vectors(exe, dir).u);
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

// implementation.delay_s and implementation.compensation: the report gives the whole delay
// and its whole samples, the default compensation follows the delay, --delay-samples
// replaces delay_s; the generated C with a fractional delay and the predictor reproduces
// the tool's vectors and its set_frequency the taps of a fresh export; bad values exit 2
// naming the key.
TEST(ExportCli, FractionalDelayAndCompensationKeys) {
  const double fs = 5000, delay = 1.4 / fs;
  auto exported = [&](const std::string& name, const json& impl, const std::string& flags) {
    const std::string cfg = write_temp_config(name, vcm_with([&](json& j) { j["implementation"] = impl; }).dump());
    const std::string dir = temp_dir("export_" + name);
    const CliResult r = run_cli("export " + cfg + " --fs 5000 " + flags + " -o '" + dir + "' --quiet", dir + "_run");
    EXPECT_LE(r.code, 1) << name << " " << r.err;
    return dir;
  };
  {
    const std::string dir = exported("frac", {{"delay_s", delay}}, "");
    const json im = read_json(dir + "/report.json")["implementation"];
    EXPECT_EQ(im["delay_samples"], 1);
    EXPECT_TRUE(Close(im["delay_s"].get<double>(), delay, 1e-12));
    EXPECT_EQ(im["compensation"], "predictor");
    EXPECT_EQ(im["predictor"].size(), 6u);
    const json cj = read_json(dir + "/controller.json");
    EXPECT_TRUE(Close(cj["delay_fraction"].get<double>(), 0.4, 1e-9));
    ASSERT_EQ(cj["delay_taps"].size(), 3u);  // u_a = 0.6 u[k-1] + 0.4 u[k-2]
    const std::string exe = compile(dir);
    const Vectors v = read_vectors(dir + "/test_vectors.csv");
    const DriverRun c = run_vectors(exe, dir);
    // The blocks (C) against the assembled state space (the vectors): the same arithmetic in
    // another order; the predictor's taps (up to 20) and the delay line's two taps add a
    // little rounding: measured u 9.4e-13, f_hat 1.1e-12 of the peak; bound 1e-11.
    const double eu = vector_error(v, c.u), ef = vector_error(v, c.f_hat, true);
    std::cout << "[ MEASURED ] fractional delay, predictor: C vs vectors u " << eu << ", f_hat " << ef << "\n";
    EXPECT_LT(eu, 1e-11);
    EXPECT_LT(ef, 1e-11);
    const std::vector<double> retuned = run_driver(exe, "retune 1 437.5", dir);
    ASSERT_EQ(retuned.size(), 13u);
    const std::string fresh_cfg = write_temp_config("frac_fresh", vcm_with([&](json& j) {
                                                                    j["implementation"] = {{"delay_s", delay}};
                                                                    j["disturbances"][1] = {{"frequency", 437.5}, {"min", 400}, {"max", 480}};
                                                                  }).dump());
    const std::string fresh = temp_dir("export_frac_fresh");
    ASSERT_LE(run_cli("export " + fresh_cfg + " --fs 5000 -o '" + fresh + "' --quiet", fresh + "_run").code, 1);
    const json p = read_json(fresh + "/controller.json")["predictor"];
    for (std::size_t k = 0; k < 6; ++k) EXPECT_TRUE(Close(retuned[7 + k], p[k].get<double>(), 1e-13, 1e-13)) << k;
  }
  {  // the delta section form with the predictor: the direct form's vectors to 1e-9 of the peak
    const std::string dir = exported("frac_delta", {{"delay_s", delay}, {"section_form", "delta"}}, "");
    const std::string exe = compile(dir);
    const Vectors v = read_vectors(dir + "/test_vectors.csv");
    const DriverRun c = run_vectors(exe, dir);
    EXPECT_LT(vector_error(v, c.u), 1e-9);
    EXPECT_LT(vector_error(v, c.f_hat, true), 1e-9);
    EXPECT_EQ(run_driver(exe, "retune 1 437.5", dir).size(), 13u);
  }
  {  // --fs auto with a delay in seconds: the scan stops where the delay is 100 samples
    const std::string cfg = write_temp_config("frac_auto", vcm_with([&](json& j) { j["implementation"] = {{"delay_s", 1e-3}}; }).dump());
    const std::string dir = temp_dir("export_frac_auto");
    const CliResult r = run_cli("export " + cfg + " --fs auto -o '" + dir + "' --quiet", dir + "_run");
    EXPECT_EQ(r.code, 1) << r.err;
    const json im = read_json(dir + "/report.json")["implementation"];
    EXPECT_FALSE(im["search"]["found"].get<bool>());
    EXPECT_LE(im["search"]["highest_tried_hz"].get<double>(), 1e5);
    EXPECT_LE(im["delay_samples"].get<int>(), 100);
  }
  {  // --delay-samples is the whole delay: it replaces delay_s
    const json im = read_json(exported("flag", {{"delay_s", delay}}, "--delay-samples 2") + "/report.json")["implementation"];
    EXPECT_EQ(im["delay_samples"], 2);
    EXPECT_TRUE(Close(im["delay_s"].get<double>(), 2 / fs, 1e-12));
  }
  {  // no delay: no predictor; an explicit none with a delay
    EXPECT_EQ(read_json(exported("k0", json::object(), "--delay-samples 0") + "/report.json")["implementation"]["compensation"],
              "none");
    const json im = read_json(exported("none", {{"compensation", "none"}}, "") + "/report.json")["implementation"];
    EXPECT_EQ(im["compensation"], "none");
    EXPECT_TRUE(im["predictor"].empty());
  }
  for (const auto& [value, pointer] : std::vector<std::pair<json, std::string>>{
           {{{"delay_s", -1e-4}}, "/implementation/delay_s"},
           {{{"delay_s", 1.0}}, "/implementation/delay_s"},  // 5000 samples > 100
           {{{"compensation", "smith"}}, "/implementation/compensation"}}) {
    const std::string cfg = write_temp_config("bad_delay", vcm_with([&value = value](json& j) { j["implementation"] = value; }).dump());
    const std::string dir = temp_dir("export_bad_delay");
    const CliResult r = run_cli("export " + cfg + " --fs 5000 -o '" + dir + "/out'", dir);
    EXPECT_EQ(r.code, 2) << value.dump() << " " << r.err;
    EXPECT_NE(r.err.find(pointer), std::string::npos) << value.dump() << " " << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir + "/out/report.json"));
  }
}

Eigen::MatrixXd matrix_of(const json& j) {
  Eigen::MatrixXd M(static_cast<Eigen::Index>(j.size()), j.empty() ? 0 : static_cast<Eigen::Index>(j[0].size()));
  for (Eigen::Index i = 0; i < M.rows(); ++i)
    for (Eigen::Index k = 0; k < M.cols(); ++k) M(i, k) = j[static_cast<std::size_t>(i)][static_cast<std::size_t>(k)].get<double>();
  return M;
}

// The exported state space (report.json `implementation.state_space`: inputs r, y, y',
// output u at sample k, the plant-side delay outside) in a sampled-data model built here
// from nothing of the tool: the VCM plant 22390 / (s^2 + 131.5 s + 84.9) with x = (y, y'),
// its sample map integrated by classical RK4 (2000 steps per sub-interval), the held input
// switching at k T + f T, its own delay line u[k-1..k-K]; the closed loop's spectral radius
// and |y/d| at the disturbance frequencies (d added to the held input) against the report's
// `closed_loop.spectral_radius` and `constraints` (attenuation). Fractional with the
// predictor, whole with none.
TEST(ExportCli, StateSpaceInAnIndependentSampledDataModel) {
  struct Case {
    std::string name;
    json impl;
  };
  const double fs = 20000, T = 1 / fs;
  for (const Case& c : {Case{"frac_pred", {{"delay_s", 1.3 * T}}}, Case{"two_none", {{"delay_samples", 2}, {"compensation", "none"}}}}) {
    const std::string cfg = write_temp_config("indep_" + c.name, vcm_with([&](json& j) { j["implementation"] = c.impl; }).dump());
    const std::string dir = temp_dir("export_indep_" + c.name);
    ASSERT_LE(run_cli("export " + cfg + " --fs 20000 -o '" + dir + "' --quiet", dir + "_run").code, 1);
    const json im = read_json(dir + "/report.json")["implementation"];
    const int K = im["delay_samples"].get<int>();
    const double f = im["delay_s"].get<double>() / T - K;
    const Eigen::MatrixXd Ac = matrix_of(im["state_space"]["A"]), Bc = matrix_of(im["state_space"]["B"]),
                          Cc = matrix_of(im["state_space"]["C"]), Dc = matrix_of(im["state_space"]["D"]);
    // The plant's map over h: Phi = e^{A h}, G = int_0^h e^{A s} ds B, by RK4 on [Phi G]' = A [Phi G] + [0 B].
    Eigen::Matrix2d A;
    A << 0, 1, -84.9, -131.5;
    const Eigen::Vector2d B(0, 22390);
    auto sample_map = [&](double h, Eigen::Matrix2d& Phi, Eigen::Vector2d& G) {
      Eigen::Matrix<double, 2, 3> X = Eigen::Matrix<double, 2, 3>::Zero();
      X.leftCols(2).setIdentity();
      Eigen::Matrix<double, 2, 3> F0 = Eigen::Matrix<double, 2, 3>::Zero();
      F0.col(2) = B;
      auto rhs = [&](const Eigen::Matrix<double, 2, 3>& Y) { return Eigen::Matrix<double, 2, 3>(A * Y + F0); };
      const int n = 2000;
      const double dt = h / n;
      for (int i = 0; i < n; ++i) {
        const auto k1 = rhs(X), k2 = rhs(X + 0.5 * dt * k1), k3 = rhs(X + 0.5 * dt * k2), k4 = rhs(X + dt * k3);
        X += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
      }
      Phi = X.leftCols(2);
      G = X.col(2);
    };
    Eigen::Matrix2d Pf, Pr;
    Eigen::Vector2d Gf, Gr;
    sample_map(f * T, Pf, Gf);
    sample_map((1 - f) * T, Pr, Gr);
    // States: controller X, plant x, p[k-1] (the plant input of the previous sample),
    // u[k-1..k-K]; p[k] = u[k-K] + d[k].
    const Eigen::Index nc = Ac.rows(), n = nc + 2 + 1 + K;
    const Eigen::Index ox = nc, op = nc + 2, ol = nc + 3;
    Eigen::RowVectorXd u = Eigen::RowVectorXd::Zero(n);  // u[k] (r = 0)
    u.head(nc) = Cc;
    u(ox) = Dc(0, 1);
    u(ox + 1) = Dc(0, 2);
    Eigen::RowVectorXd p = K > 0 ? Eigen::RowVectorXd(Eigen::RowVectorXd::Unit(n, ol + K - 1)) : u;  // + d
    Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n, n);
    Eigen::VectorXd N = Eigen::VectorXd::Zero(n);
    M.topLeftCorner(nc, nc) = Ac;
    M.block(0, ox, nc, 2) = Bc.rightCols(2);
    M.block(ox, ox, 2, 2) = Pr * Pf;
    M.block(ox, op, 2, 1) = Pr * Gf;
    M.middleRows(ox, 2) += Gr * p;
    N.segment(ox, 2) = Gr;
    M.row(op) = p;
    N(op) = 1;
    for (int j = 0; j < K; ++j) M.row(ol + j) = j == 0 ? u : Eigen::RowVectorXd(Eigen::RowVectorXd::Unit(n, ol + j - 1));
    const Eigen::VectorXcd ev = M.eigenvalues();
    EXPECT_TRUE(Close(ev.cwiseAbs().maxCoeff(), im["closed_loop"]["spectral_radius"].get<double>(), 1e-6)) << c.name;
    for (const json& con : im["constraints"]) {
      if (con["name"] != "attenuation") continue;
      const double w = con["frequency"].get<double>();
      const std::complex<double> z = std::polar(1.0, w * T);
      const Eigen::MatrixXcd Z = z * Eigen::MatrixXcd::Identity(n, n) - M.cast<std::complex<double>>();
      const Eigen::VectorXcd xs = Z.partialPivLu().solve(N.cast<std::complex<double>>());
      const double db = 20 * std::log10(std::abs(xs(ox)));  // y = x_1
      EXPECT_NEAR(db, con["value_db"].get<double>(), 0.01) << c.name << " w " << w;
      std::cout << "[ MEASURED ] " << c.name << " |y/d| at " << w << ": " << db << " dB (report " << con["value_db"].get<double>() << ")\n";
    }
  }
}

// A goal with no frequency of its own (here the modulus margin of a loop whose |S| peaks
// at infinity, reported with a null frequency; likewise a gain margin with no phase
// crossing) bounds no Nyquist frequency. Reproduction of the bug of issue 23: the VCM
// plant with one disturbance at 680 rad/s tuned with the goals of vcm_tune_margins.json,
// then exported at 20 kHz: exit 2 at /implementation/sampling_frequency_hz ("... inf
// rad/s") before the fix.
TEST(ExportCli, AGoalWithoutAFrequencyIsNoNyquistBound) {
  json j = read_json(source_path("configs/vcm_tune_margins.json"));
  j["disturbances"] = json::array({{{"frequency", 680}, {"min", 612}, {"max", 748}}});
  for (const char* k : {"attenuation_db", "band_db", "band_fraction"}) j["spec"][k] = json::array({j["spec"][k][0]});
  const std::string dir = temp_dir("export_gm_inf");
  const CliResult t = run_cli("tune " + write_temp_config("gm_inf_tune", j.dump()) + " -o '" + dir + "/tune' --quiet", dir);
  ASSERT_EQ(t.code, 0) << t.err;
  const json tuned = read_json(dir + "/tune/report.json");
  bool unbounded_goal = false;  // the reproduction holds only with a goal at no finite frequency
  for (const json& c : tuned["constraints"])
    if (c.contains("frequency") && c["frequency"].is_null()) unbounded_goal = true;
  ASSERT_TRUE(unbounded_goal) << tuned["constraints"].dump();
  const json& d = tuned["design"];
  j["design"] = {{"omega_o", d["omega_o"]}, {"zeta_n", d["zeta_n"]}, {"zeta_d", d["zeta_d"]}};
  j.erase("tuning");
  const CliResult r =
      run_cli("export " + write_temp_config("gm_inf_export", j.dump()) + " --fs 20000 -o '" + dir + "/export' --quiet", dir);
  EXPECT_TRUE(r.code == 0 || r.code == 1) << r.err;
  EXPECT_TRUE(std::filesystem::exists(dir + "/export/report.json"));
}

}  // namespace
}  // namespace rgeso::test

namespace rgeso::test {
namespace {

// anf_vectors.csv: k,v,omega0..,true0..: the C++ estimates and the truth per row.
struct AnfRows {
  std::vector<std::vector<double>> estimates, truth;
};
AnfRows read_anf_vectors(const std::string& path, std::size_t n) {
  std::ifstream f(path);
  std::string line;
  std::getline(f, line);
  AnfRows r;
  while (std::getline(f, line)) {
    std::stringstream ss(line);
    std::string tok;
    std::vector<double> x;
    while (std::getline(ss, tok, ',')) x.push_back(std::stod(tok));
    r.estimates.emplace_back(x.begin() + 2, x.begin() + 2 + static_cast<long>(n));
    r.truth.emplace_back(x.begin() + 2 + static_cast<long>(n), x.end());
  }
  return r;
}

json vcm_with_anf(const json& anf, const std::string& precision) {
  return vcm_with([&](json& j) {
    j["anf"] = anf;
    j["implementation"] = {{"precision", precision}, {"delay_samples", 0}};
  });
}

// The generated ANF (anf.c) run on anf_vectors.csv reproduces the C++ estimator of
// src/estimation (the tool's own run, anf_vectors.csv) sample for sample. The C code
// does the C++ code's operations in the same order in double, so the recursion (nonlinear:
// a difference could grow) stays within 1e-12 relative; measured: 0 (bit-identical).
// Each estimator of the config's choice: RLM with supervision, SGN without, the
// cascaded RPE with the prefilter.
TEST(ExportCli, AnfReproducesTheEstimatorSampleForSample) {
  const std::vector<json> anfs = {
      json{{"methods", {"rlm"}}, {"supervision", {false, true}}},
      json{{"methods", {"sgn"}}, {"supervision", false}},
      json{{"methods", {"cascaded_rpe"}}, {"supervision", true}, {"prefilter", {{"enabled", true}}}},
  };
  for (const json& anf : anfs) {
    const std::string name = anf["methods"][0].get<std::string>();
    const std::string cfg = write_temp_config("anf_" + name, vcm_with_anf(anf, "double").dump());
    const std::string dir = temp_dir("export_anf_" + name);
    const CliResult r = run_cli("export " + cfg + " --fs 5000 -o '" + dir + "' --quiet", dir + "_run");
    ASSERT_LE(r.code, 1) << r.err;
    const json aj = read_json(dir + "/anf.json");
    EXPECT_EQ(aj["method"], name);
    EXPECT_EQ(aj["sample_time"], 1.0 / 5000);
    EXPECT_EQ(aj["supervision"], name != "sgn");
    const std::size_t n = aj["notches"].get<std::size_t>();
    ASSERT_EQ(n, 3u);
    EXPECT_EQ(read_json(dir + "/report.json")["implementation"]["anf"]["method"], name);
    const AnfRows cpp = read_anf_vectors(dir + "/anf_vectors.csv", n);
    const std::vector<double> c = run_driver(compile(dir, "anf_driver.c", "anf.c"), "'" + dir + "/anf_vectors.csv'", dir);
    ASSERT_EQ(c.size(), cpp.estimates.size() * n);
    double worst = 0.0;
    for (std::size_t k = 0; k < cpp.estimates.size(); ++k)
      for (std::size_t i = 0; i < n; ++i)
        worst = std::max(worst, std::abs(c[k * n + i] - cpp.estimates[k][i]) / cpp.estimates[k][i]);
    std::cout << "[ MEASURED ] " << name << " ANF C vs C++: " << worst << "\n";
    EXPECT_LE(worst, 1e-12) << name;
    // The truth of the vectors: the nominal frequencies, then the step into the upper half.
    EXPECT_EQ(cpp.truth.front(), (std::vector<double>{200, 400, 600}));
    EXPECT_EQ(cpp.truth.back(), (std::vector<double>{210, 420, 630}));
  }
  // One notch (N = 1) on the n = 3, q = 1 loop at 2 kHz: the direct and the cascaded ANF.
  for (const char* method : {"rlm", "cascaded_rpe"}) {
    json j = third_order_config("double");
    j["disturbances"] = json::array({{{"frequency", 40}, {"min", 30}, {"max", 50}}});
    j["anf"] = {{"methods", {method}}, {"supervision", true}};
    const std::string dir = temp_dir(std::string("export_anf_n1_") + method);
    ASSERT_LE(run_cli("export " + write_temp_config(std::string("anf_n1_") + method, j.dump()) + " -o '" + dir + "' --quiet",
                      dir + "_run")
                  .code,
              1);
    EXPECT_EQ(read_json(dir + "/anf.json")["sample_time"], 1.0 / 2000);
    const AnfRows cpp = read_anf_vectors(dir + "/anf_vectors.csv", 1);
    EXPECT_EQ(cpp.truth.back(), std::vector<double>{45});
    const std::vector<double> c = run_driver(compile(dir, "anf_driver.c", "anf.c"), "'" + dir + "/anf_vectors.csv'", dir);
    ASSERT_EQ(c.size(), cpp.estimates.size());
    double worst = 0.0;
    for (std::size_t k = 0; k < c.size(); ++k) worst = std::max(worst, std::abs(c[k] - cpp.estimates[k][0]) / cpp.estimates[k][0]);
    EXPECT_LE(worst, 1e-12) << method;
  }
}

// anf.delta_normalised (delta relative to the running power of psi_theta, docs/anf.md):
// the shipped configs/vcm_simulate.json (RLM, delta_normalised with delta_max 1, the
// prefilter, P(0) = 0.01 I) exports, and its anf.c reproduces the C++ estimator of its
// anf_vectors.csv within 1e-12 (the same operations in the same order: bit-identical,
// measured 0). The oracle that the option is on in the C code: the same config with
// delta_normalised false gives other C++ estimates, and the C build of the normalised
// export does not reproduce those.
TEST(ExportCli, AnfDeltaNormalisedReproducesTheEstimator) {
  json j;
  {
    std::ifstream f(source_path("configs/vcm_simulate.json"));
    j = json::parse(f);
  }
  auto run = [&](bool normalised, const std::string& tag) {
    json k = j;
    k["anf"]["delta_normalised"] = normalised;
    const std::string dir = temp_dir("export_anf_dn_" + tag);
    const CliResult r = run_cli("export " + write_temp_config("anf_dn_" + tag, k.dump()) + " -o '" + dir + "' --quiet",
                                dir + "_run");
    EXPECT_LE(r.code, 1) << r.err;
    return dir;
  };
  const std::string dir = run(true, "on"), off = run(false, "off");
  const json lm = read_json(dir + "/anf.json")["levenberg_marquardt"];
  EXPECT_EQ(lm["delta_normalised"], true);
  EXPECT_EQ(lm["delta_max"], 1.0);
  EXPECT_EQ(read_json(off + "/anf.json")["levenberg_marquardt"]["delta_normalised"], false);
  const AnfRows cpp = read_anf_vectors(dir + "/anf_vectors.csv", 3), cpp_off = read_anf_vectors(off + "/anf_vectors.csv", 3);
  const std::vector<double> c = run_driver(compile(dir, "anf_driver.c", "anf.c"), "'" + dir + "/anf_vectors.csv'", dir);
  ASSERT_EQ(c.size(), cpp.estimates.size() * 3);
  ASSERT_EQ(cpp_off.estimates.size(), cpp.estimates.size());
  double worst = 0.0, apart = 0.0;
  for (std::size_t k = 0; k < cpp.estimates.size(); ++k)
    for (std::size_t i = 0; i < 3; ++i) {
      worst = std::max(worst, std::abs(c[k * 3 + i] - cpp.estimates[k][i]) / cpp.estimates[k][i]);
      apart = std::max(apart, std::abs(c[k * 3 + i] - cpp_off.estimates[k][i]) / cpp_off.estimates[k][i]);
    }
  std::cout << "[ MEASURED ] rlm delta_normalised ANF C vs C++: " << worst << ", vs the absolute delta's C++ run: " << apart
            << "\n";
  EXPECT_LE(worst, 1e-12);
  EXPECT_GT(apart, 1e-6);  // the option changes the estimates, so the match above is a witness
}

// precision float: the ANF in float against the double C++ run. The recursions differ
// from the first rounding on, so the bound is on the estimates, not the bits. The
// cascaded RPE stays within 1e-3 of each estimate (measured in docs/implementation.md);
// the direct RLM does not (its float run ends in NaN on this signal; with
// delta_normalised it stays finite but leaves the double run, docs/implementation.md),
// which the export states as a warning, with either delta.
TEST(ExportCli, AnfFloatStaysNearTheDoubleEstimator) {
  for (const bool normalised : {false, true}) {
    const json anf = {{"methods", {"rlm"}}, {"supervision", true}, {"delta_normalised", normalised}};
    const std::string dir = temp_dir("export_anf_float_rlm");
    const CliResult r = run_cli("export " + write_temp_config("anf_float_rlm", vcm_with_anf(anf, "float").dump()) +
                                    " --fs 5000 -o '" + dir + "' --quiet",
                                dir + "_run");
    ASSERT_LE(r.code, 1);
    const json w = read_json(dir + "/report.json")["implementation"]["warnings"];
    EXPECT_TRUE(std::any_of(w.begin(), w.end(), [](const json& x) { return x.get<std::string>().find("ANF") != std::string::npos; }))
        << normalised << " " << w.dump();
  }
  const json anf = {{"methods", {"cascaded_rpe"}}, {"supervision", true}};
  const std::string cfg = write_temp_config("anf_float", vcm_with_anf(anf, "float").dump());
  const std::string dir = temp_dir("export_anf_float");
  ASSERT_LE(run_cli("export " + cfg + " --fs 5000 -o '" + dir + "' --quiet", dir + "_run").code, 1);
  const AnfRows cpp = read_anf_vectors(dir + "/anf_vectors.csv", 3);
  const std::vector<double> c = run_driver(compile(dir, "anf_driver.c", "anf.c"), "'" + dir + "/anf_vectors.csv'", dir);
  ASSERT_EQ(c.size(), cpp.estimates.size() * 3);
  double worst = 0.0;
  for (std::size_t k = 0; k < cpp.estimates.size(); ++k)
    for (std::size_t i = 0; i < 3; ++i) worst = std::max(worst, std::abs(c[k * 3 + i] - cpp.estimates[k][i]) / cpp.estimates[k][i]);
  std::cout << "[ MEASURED ] cascaded_rpe ANF float C vs double C++: " << worst << "\n";
  EXPECT_LT(worst, 1e-3);
}

// The delta form (implementation.section_form "delta") runs the same controller: the
// VCM at 20 kHz reproduces the (direct-form) vectors within 1e-9 of each signal's peak
// (the two realisations round differently; measured in docs/implementation.md), and
// set_frequency gives the delta coefficients of a fresh export.
TEST(ExportCli, DeltaFormReproducesTheVectorsAndRetunes) {
  for (const char* method : {"tustin", "zoh"}) {
    auto vcm_delta = [&](double w1) {
      return vcm_with([&](json& j) {
        j["implementation"] = {{"section_form", "delta"}, {"delay_samples", 0}, {"method", method}};
        if (w1 > 0) j["disturbances"][1] = {{"frequency", w1}, {"min", 400}, {"max", 480}};
      });
    };
    const std::string dir = temp_dir(std::string("export_delta_") + method);
    ASSERT_LE(run_cli("export " + write_temp_config("delta", vcm_delta(0).dump()) + " --fs 20000 -o '" + dir + "' --quiet",
                      dir + "_run")
                  .code,
              1);
    EXPECT_EQ(read_json(dir + "/controller.json")["section_form"], "delta");
    EXPECT_NE(slurp(dir + "/controller.h").find("SECTION_FORM_DELTA 1"), std::string::npos);
    const std::string exe = compile(dir);
    const Vectors v = read_vectors(dir + "/test_vectors.csv");
    const DriverRun c = run_vectors(exe, dir);
    const double e = vector_error(v, c.u), ef = vector_error(v, c.f_hat, true);
    std::cout << "[ MEASURED ] delta form (" << method << ") vs direct-form vectors: u " << e << ", f_hat " << ef << "\n";
    EXPECT_LT(e, 1e-9) << method;
    EXPECT_LT(ef, 1e-9) << method;
    const std::vector<double> retuned = run_driver(exe, "retune 1 437.5", dir);
    ASSERT_EQ(retuned.size(), 7u);  // K = 0: no predictor
    const std::string fresh = temp_dir(std::string("export_delta_fresh_") + method);
    ASSERT_LE(run_cli("export " + write_temp_config("delta_fresh", vcm_delta(437.5).dump()) + " --fs 20000 -o '" + fresh +
                          "' --quiet",
                      fresh + "_run")
                  .code,
              1);
    const json sec = read_json(fresh + "/controller.json")["sections"][1];
    for (int k = 0; k < 5; ++k)
      EXPECT_TRUE(Close(retuned[static_cast<std::size_t>(k)], sec["delta_realisation"][k].get<double>(), 1e-14, 1e-300))
          << method << " " << k;
  }
}

// Small w_i T in float: 20 kHz, a resonance at 50 rad/s (w T = 2.5e-3). The float
// direct form keeps the section's pole in the last digits of a1, a2; the delta form keeps
// them in d1, d2. Against the double build, the float response of the section to a sine
// at w_i (controller_section_step, 40000 samples) is measurably closer in the delta form
// (the ratio of the errors asserted >= 100; measured in docs/implementation.md). "auto"
// picks the delta form here (w T < 1e-2 in float). (The whole controller's u is no
// witness here: its float error, 1e-5, comes from the observer core, the same in both.)
TEST(ExportCli, DeltaFormIsCloserInFloatAtSmallOmegaT) {
  auto cfg_with = [&](const char* precision, const char* form) {
    json j = third_order_config(precision);
    j["disturbances"] = json::array({{{"frequency", 50}}});
    j["design"] = {{"omega_o", 150}, {"zeta_n", {8}}, {"zeta_d", {0.4}}};
    j["implementation"] = {{"sampling_frequency_hz", 20000}, {"delay_samples", 1}, {"precision", precision},
                           {"section_form", form}};
    return write_temp_config(std::string("small_wT_") + precision + form, j.dump());
  };
  auto response = [&](const char* precision, const char* form) {
    const std::string dir = temp_dir(std::string("export_small_wT_") + precision + form);
    EXPECT_LE(run_cli("export " + cfg_with(precision, form) + " -o '" + dir + "' --quiet", dir + "_run").code, 1);
    EXPECT_EQ(read_json(dir + "/report.json")["implementation"]["section_form"],
              std::string(form) == "auto" ? std::string(std::string(precision) == "float" ? "delta" : "direct") : form);
    return run_driver(compile(dir), "section 0 50 40000", dir);
  };
  const std::vector<double> ref = response("double", "direct");
  auto error = [&](const std::vector<double>& x) {
    double e = 0.0, peak = 0.0;
    for (std::size_t k = 0; k < ref.size() && k < x.size(); ++k) {
      e = std::max(e, std::abs(x[k] - ref[k]));
      peak = std::max(peak, std::abs(ref[k]));
    }
    return e / peak;
  };
  const double direct = error(response("float", "direct")), delta = error(response("float", "auto"));
  std::cout << "[ MEASURED ] float at w T = 2.5e-3: direct " << direct << ", delta " << delta << ", ratio " << direct / delta
            << "\n";
  EXPECT_GE(direct / delta, 100.0);
  EXPECT_EQ(response("double", "auto").size(), ref.size());  // double: auto keeps the direct form (w T > 1e-4)
}

TEST(ExportCli, BadSectionFormAndAnfNameTheKey) {
  const std::vector<std::pair<json, std::string>> cases = {
      {vcm_with([](json& j) { j["implementation"] = {{"section_form", "coupled"}}; }), "/implementation/section_form"},
      {vcm_with([](json& j) { j["implementation"] = {{"section_form", 1}}; }), "/implementation/section_form"},
      {vcm_with([](json& j) { j["anf"] = {{"methods", {"lms"}}}; }), "/anf/methods"},
      {vcm_with([](json& j) { j["anf"] = {{"lambda_0", 2}}; }), "/anf/lambda_0"},
      {vcm_with([](json& j) { j["anf"] = {{"delta_normalised", 1}}; }), "/anf/delta_normalised"},
  };
  for (const auto& [cfg, names] : cases) {
    const std::string dir = temp_dir("export_bad_form");
    const CliResult r = run_cli("export " + write_temp_config("bad_form", cfg.dump()) + " --fs 5000 -o '" + dir + "/out'", dir);
    EXPECT_EQ(r.code, 2) << names << "\n" << r.err;
    EXPECT_NE(r.err.find(names), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir + "/out/report.json")) << names;
  }
}

}  // namespace
}  // namespace rgeso::test

namespace rgeso::test {
namespace {

// The sampled loop's plots: bode_loop_sampled.svg marks exactly the crossings of
// report.json's implementation.margins (the sampled analysis) with their margins, and
// both Bode plots have the vertical line at the Nyquist frequency pi f_s on their log
// axis, up to which the sampled curves reach; nyquist_sampled.svg marks the sampled
// modulus margin on its curve (tests/nyquist_check.h). On the VCM at 20 kHz (at 5 kHz the
// sampled loop is unstable: no disk margin to check) and on the
// q = 1, n = 3 loop at 2 kHz.
TEST(ExportCli, SampledPlotsMarkTheSampledMargins) {
  const std::string n3 = write_temp_config("n3_plots", third_order_config("double").dump());
  for (const std::string& cfg : {source_path("configs/vcm_paper.json") + " --fs 20000", n3}) {
    SCOPED_TRACE(cfg);
    const std::string dir = temp_dir("export_plots_" + std::to_string(cfg.size()));
    const CliResult r = run_cli("export " + cfg + " -o '" + dir + "' --quiet", dir + "_run");
    ASSERT_LE(r.code, 1) << r.err;
    const json im = read_json(dir + "/report.json")["implementation"];
    const double nyquist = M_PI * im["sampling_frequency_hz"].get<double>();
    const json& m = im["margins"];
    const std::string loop = slurp(dir + "/bode_loop_sampled.svg");
    struct Kind {
      const char *cls, *list, *margin;
    };
    for (const Kind& k : {Kind{"gain-crossing", "gain_crossings", "phase_margin_deg"},
                          Kind{"phase-crossing", "phase_crossings", "gain_margin_db"}}) {
      const auto groups = svg_groups(loop, k.cls);
      ASSERT_EQ(groups.size(), m[k.list].size()) << k.cls;
      for (std::size_t i = 0; i < groups.size(); ++i) {  // both in increasing frequency
        EXPECT_TRUE(Close(std::stod(groups[i].data.at("frequency")), m[k.list][i]["frequency"].get<double>(), 1e-11));
        EXPECT_TRUE(Close(std::stod(groups[i].data.at("margin")), m[k.list][i][k.margin].get<double>(), 1e-11));
      }
    }
    EXPECT_FALSE(m["gain_crossings"].empty());
    for (const char* file : {"bode_loop_sampled.svg", "bode_gdy_sampled.svg"}) {
      const std::string svg = slurp(dir + "/" + file);
      const auto line = svg_groups(svg, "frequency-line");
      ASSERT_EQ(line.size(), 1u) << file;
      EXPECT_TRUE(Close(std::stod(line[0].data.at("frequency")), nyquist, 1e-11)) << file;
      const double x = svg_log_x(svg_decade_ticks(svg), nyquist);
      ASSERT_EQ(line[0].lines.size(), 2u);
      for (const auto& l : line[0].lines) EXPECT_NEAR(l.x1, x, 0.05) << file;  // pixels to 2 decimals
      // The sampled curve (the first polyline) ends at or below pi f_s, the continuous
      // one (the third: magnitude, phase, then the next series) goes beyond it.
      double sampled_end = 0, continuous_end = 0;
      for (const auto& [px, py] : svg_polyline(svg, 0)) sampled_end = std::max(sampled_end, px);
      for (const auto& [px, py] : svg_polyline(svg, 2)) continuous_end = std::max(continuous_end, px);
      EXPECT_LE(sampled_end, x + 0.05) << file;
      EXPECT_GT(continuous_end, x + 10) << file;
    }
    expect_nyquist_marks(slurp(dir + "/nyquist_sampled.svg"), im["modulus_margin"].get<double>());
  }
}

}  // namespace
}  // namespace rgeso::test
