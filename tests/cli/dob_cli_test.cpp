// `rgeso-tune dob` end to end: the shipped configs (dc_motor_dob.json against Table 1,
// vcm_dob.json), the report keys of docs/report.md, the output files, and bad input
// (exit 2 naming the JSON pointer, no report written).
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <filesystem>
#include <fstream>

#include "cli/cli_util.h"

namespace rgeso::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

json shipped(const std::string& name) {
  const std::string p = source_path("configs/" + name);
  EXPECT_TRUE(fs::exists(p)) << p;  // a shipped example that disappears is a defect
  std::ifstream f(p);
  return json::parse(f);
}

TEST(DobCli, DcMotorConfigIsTable1) {
  const json c = shipped("dc_motor_dob.json");
  // Table 1 in SI units, nominal and real; (36) and (35) computed here independently.
  const double Ra = 0.06, La = 0.229e-3, Kb = 0.0277, Kt = 0.0252, Jm = 94.7e-7, Bm = 0.2108e-3;
  const double a1 = (Ra * Bm + Kt * Kb) / (La * Jm), a2 = (La * Bm + Ra * Jm) / (La * Jm), b = Kt / (La * Jm);
  const json& ss = c["plant"]["state_space"];
  EXPECT_NEAR(ss["A"][2][1].get<double>() / -a1, 1.0, 1e-12);
  EXPECT_NEAR(ss["A"][2][2].get<double>() / -a2, 1.0, 1e-12);
  EXPECT_NEAR(ss["B"][2][0].get<double>() / b, 1.0, 1e-12);
  EXPECT_NEAR(ss["C"][1][1].get<double>() / (Bm / Kt), 1.0, 1e-12);
  EXPECT_NEAR(ss["C"][1][2].get<double>() / (Jm / Kt), 1.0, 1e-12);
  const double rRa = 0.6, rLa = 0.191e-3, rKb = 0.0252, rKt = 0.0277, rJm = 84.9e-7, rBm = 0.2318e-3;
  const json& tp = c["dob"]["simulation"]["plant"];
  EXPECT_NEAR(tp["A"][1][1].get<double>() / (-rBm / rJm), 1.0, 1e-12);
  EXPECT_NEAR(tp["A"][1][2].get<double>() / (rKt / rJm), 1.0, 1e-12);
  EXPECT_NEAR(tp["A"][2][1].get<double>() / (-rKb / rLa), 1.0, 1e-12);
  EXPECT_NEAR(tp["A"][2][2].get<double>() / (-rRa / rLa), 1.0, 1e-12);
  EXPECT_NEAR(tp["B"][2][0].get<double>() * rLa, 1.0, 1e-12);
  EXPECT_NEAR(c["dob"]["omega"].get<double>() / (40 * M_PI), 1.0, 1e-15);
}

TEST(DobCli, DcMotorReport) {
  const std::string out = temp_dir("dob_motor");
  const CliResult r = run_cli("dob " + source_path("configs/dc_motor_dob.json") + " -o " + out + " --quiet");
  ASSERT_EQ(r.code, 0) << r.err;
  const json rep = read_json(out + "/report.json");
  EXPECT_EQ(rep["command"], "dob");
  const json& d = rep["dob"];
  for (const char* k : {"U", "V", "Q", "R", "S", "rank", "order", "full_order", "reduced_order", "condition_19", "b_ratio_range"})
    EXPECT_TRUE(d.contains(k)) << k;
  // Table 2: the proposed observer's order 4; (n + 3, n - l + 3) = (6, 4).
  EXPECT_EQ(d["rank"], 1);
  EXPECT_EQ(d["order"], 4);
  EXPECT_EQ(d["full_order"], 6);
  EXPECT_EQ(d["reduced_order"], 4);
  EXPECT_NEAR(d["R"][0][0].get<double>(), -1000.0, 1e-9);
  // (28): b / b_hat > (alpha_0 - alpha_2 k) / (alpha_2 (alpha_1 - k)), k = (tau w)^2.
  const double k = std::pow(1e-3 * 40 * M_PI, 2);
  EXPECT_NEAR(d["b_ratio_range"][0].get<double>(), (1 - 3 * k) / (3 * (3 - k)), 1e-12);
  EXPECT_TRUE(d["b_ratio_range"][1].is_null());
  EXPECT_TRUE(d["loop"]["closed_loop"]["stable"].get<bool>());
  ASSERT_EQ(d["simulation"]["runs"].size(), 3u);
  const json& prop = d["simulation"]["runs"][0];
  const json& pio = d["simulation"]["runs"][1];
  EXPECT_EQ(prop["method"], "prop");
  EXPECT_GT(pio["harmonic_residual"][0].get<double>(), 100 * prop["harmonic_residual"][0].get<double>());
  for (const char* f : {"report.md", "dob_traces.csv", "dob_theta.svg", "dob_theta_zoom.svg", "bode_gdy_dob.svg"})
    EXPECT_TRUE(fs::exists(out + "/" + f)) << f;
}

TEST(DobCli, VcmStateSpaceConfig) {
  const std::string out = temp_dir("dob_vcm");
  const CliResult r = run_cli("dob " + source_path("configs/vcm_dob.json") + " -o " + out + " --quiet");
  ASSERT_EQ(r.code, 0) << r.err;
  const json d = read_json(out + "/report.json")["dob"];
  // y and y' measured: nothing unmeasured, w = 0, the order is p = 2 * 3 + 1.
  EXPECT_EQ(d["rank"], 0);
  EXPECT_EQ(d["order"], 7);
  // The internal model: |G_d^y| at each harmonic far below its peak.
  for (const json& h : d["loop"]["gdy"]["at_harmonics"])
    EXPECT_LT(h["value_db"].get<double>(), d["loop"]["gdy"]["peak_db"].get<double>() - 150.0);
  const CliResult v = run_cli("validate " + source_path("configs/vcm_dob.json") + " --quiet");
  EXPECT_EQ(v.code, 0) << v.err;
}

// Issue 27: (s + 3) / ((s + 1)(s + 2)(s + 4)) with y and y' measured once ended in exit
// 3 (a design of Q, S ~ 1e17 whose loop was rounding noise). (17) fixes R at the plant's
// zero -3 (docs/dob.md): exit 0, nothing on stderr, R = -3 with the target -1 / tau not
// reached, and the closed-loop poles those of the separation, gamma = (s + 10)^4,
// Delta(tau s) with every root at -1 / tau = -100 and R: their sum (-343) and product
// (10^4 100^3 3) and the spectral abscissa -3.
TEST(DobCli, RFixedAtThePlantZero) {
  const json c = json::parse(R"({"plant":{"state_space":{"A":[[0,1,0],[0,0,1],[-8,-14,-7]],"B":[[0],[0],[1]],
    "C":[[3,1,0],[0,3,1]],"F":[0,0,1]}},"dob":{"omega":10,"tau":0.01,
    "controller":{"characteristic":[[1,10],[1,10],[1,10],[1,10]]}}})");
  const std::string out = temp_dir("dob_zero3");
  const CliResult r = run_cli("dob " + write_temp_config("dob_zero3", c.dump()) + " -o " + out + " --quiet");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  const json d = read_json(out + "/report.json")["dob"];
  EXPECT_EQ(d["rank"], 1);
  EXPECT_NEAR(d["R"][0][0].get<double>(), -3.0, 1e-12);
  EXPECT_EQ(d["R_target_reached"], false);
  const json& cl = d["loop"]["closed_loop"];
  EXPECT_EQ(cl["stable"], true);
  EXPECT_NEAR(cl["spectral_abscissa"].get<double>(), -3.0, 1e-9);
  std::complex<double> sum = 0.0, product = 1.0;
  for (const json& p : cl["poles"]) {
    const std::complex<double> z(p[0].get<double>(), p[1].get<double>());
    sum += z;
    product *= z;
  }
  EXPECT_NEAR(sum.real(), -343.0, 1e-9 * 343);
  EXPECT_NEAR(std::abs(sum.imag()), 0.0, 1e-9);
  EXPECT_NEAR(product.real(), 3e10, 1e-9 * 3e10);
  EXPECT_NEAR(product.imag(), 0.0, 1e-9 * 3e10);
}

// Exit 2, the pointer in the message, no report.
void expect_rejected(json c, const std::string& pointer, const std::string& what) {
  const std::string path = write_temp_config("dob_bad", c.dump());
  const std::string out = temp_dir("dob_bad_out");
  const CliResult r = run_cli("dob " + path + " -o " + out + " --quiet");
  EXPECT_EQ(r.code, 2) << what << ": " << r.err;
  EXPECT_NE(r.err.find(pointer), std::string::npos) << what << ": " << r.err;
  EXPECT_FALSE(fs::exists(out + "/report.json")) << what;
}

TEST(DobCli, BadInput) {
  const json base = shipped("vcm_dob.json");
  json c = base;
  c["plant"]["state_space"]["A"][1] = {1.0};
  expect_rejected(c, "/plant/state_space/A/1", "short row of A");
  c = base;
  c["plant"]["state_space"]["C"] = {{1, 0}, {2, 0}};
  expect_rejected(c, "/plant/state_space/C", "C without full row rank");
  c = base;
  c["plant"]["state_space"]["F"] = {0, 0};
  expect_rejected(c, "/plant/state_space/F", "F = 0");
  c = base;
  c["plant"]["state_space"]["B"] = {{0}};
  expect_rejected(c, "/plant/state_space/B", "B of n - 1 rows");
  c = base;
  c["dob"]["tau"] = 0;
  expect_rejected(c, "/dob/tau", "tau = 0");
  c = base;
  c["dob"]["alpha"] = {100, 1, 1, 1, 1, 1, 1};
  expect_rejected(c, "/dob/alpha", "non-Hurwitz alpha");
  c = base;
  c["dob"]["unknown"] = 1;
  expect_rejected(c, "/dob/unknown", "unknown key");
  // No solution of (17): four states in a chain, one measurement (x4), d entering x1:
  // w = 2 and [V^T; C; C A] (4 rows) cannot also satisfy (17b).
  c = base;
  c["plant"]["state_space"] = {{"A", {{0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}, {-1, -2, -3, -4}}},
                               {"B", {{0}, {0}, {0}, {1}}},
                               {"C", {{0, 0, 0, 1}}},
                               {"F", {1, 0, 0, 0}}};
  c["dob"].erase("controller");
  const std::string path = write_temp_config("dob_19", c.dump());
  const CliResult r = run_cli("dob " + path + " --quiet -o " + temp_dir("dob_19_out"));
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("no low-order DOB of this form exists"), std::string::npos) << r.err;
}

// `rgeso-tune CONFIG` without a command runs the one command the config's form allows:
// dob for a dob config (it has no b0, no spec: tune would refuse it). Oracle: the same
// report as `rgeso-tune dob CONFIG`.
TEST(DobCli, NoCommandRunsDob) {
  const std::string with = temp_dir("dob_cmd"), without = temp_dir("dob_nocmd");
  const CliResult a = run_cli("dob " + source_path("configs/dc_motor_dob.json") + " -o " + with + " --quiet");
  const CliResult b = run_cli(source_path("configs/dc_motor_dob.json") + " -o " + without + " --quiet");
  ASSERT_EQ(a.code, 0) << a.err;
  ASSERT_EQ(b.code, 0) << b.err;
  const json ra = read_json(with + "/report.json"), rb = read_json(without + "/report.json");
  EXPECT_EQ(rb["command"], "dob");
  EXPECT_EQ(rb["dob"], ra["dob"]);
  const CliResult v = run_cli(source_path("configs/vcm_dob.json") + " --json");
  EXPECT_EQ(v.code, 0) << v.err;
  EXPECT_EQ(json::parse(v.out)["command"], "dob");
  // An RGESO config still means tune (docs/report.md): without a spec, tune's own refusal.
  json rgeso = shipped("vcm_paper.json");
  rgeso.erase("spec");
  const CliResult t = run_cli(write_temp_config("rgeso_no_spec", rgeso.dump()) + " --quiet -o " + temp_dir("nospec"));
  EXPECT_EQ(t.code, 2) << t.err;
  EXPECT_NE(t.err.find("tune needs a spec"), std::string::npos) << t.err;
}

// F as an n x 1 matrix and R as R I_w (the forms of the paper and of MATLAB) give the
// report of the flat forms; a matrix of another form is exit 2 at its pointer.
TEST(DobCli, MatrixFormsOfFAndR) {
  json c = shipped("dc_motor_dob.json");
  const std::string flat_out = temp_dir("dob_flat");
  ASSERT_EQ(run_cli("dob " + source_path("configs/dc_motor_dob.json") + " -o " + flat_out + " --quiet").code, 0);
  json rows = json::array();
  for (const json& x : c["plant"]["state_space"]["F"]) rows.push_back(json::array({x}));
  c["plant"]["state_space"]["F"] = rows;
  c["dob"]["R"] = json::array({json::array({c["dob"]["R"]})});  // w = 1 (Table 2)
  const std::string path = write_temp_config("dob_matrix_forms", c.dump());
  const std::string out = temp_dir("dob_matrix_out");
  const CliResult r = run_cli("dob " + path + " -o " + out + " --quiet");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(read_json(out + "/report.json")["dob"], read_json(flat_out + "/report.json")["dob"]);

  json bad = c;
  bad["plant"]["state_space"]["F"][1] = {0, 0};
  expect_rejected(bad, "/plant/state_space/F/1", "a row of F with two numbers");
  bad = c;
  bad["dob"]["R"] = {{-1000, 0}, {0, -1000}};
  expect_rejected(bad, "/dob/R", "R of 2 x 2 for w = 1");
  bad = c;
  bad["dob"]["R"] = {{-1000, 0.5}, {0, -1000}};
  expect_rejected(bad, "/dob/R/0/1", "R not a multiple of the identity");
}

}  // namespace
}  // namespace rgeso::test
