// `rgeso-tune bsf` end to end: configs/vcm_bsf.json (a full rgeso config with a bsf
// section) and a bsf-only config with plant.discrete; the report keys of docs/bsf.md
// checked against the identities they must satisfy (recomputed here from the report's
// own polynomials: A S + z^-d B R = P, S monic, the sizes (19) and (28)); bad input
// (exit 2 naming the JSON pointer, nothing written); and `compare --methods`.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli/cli_util.h"

namespace rgeso::test {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

json vcm_bsf() {
  std::ifstream f(source_path("configs/vcm_bsf.json"));
  EXPECT_TRUE(f.good()) << "configs/vcm_bsf.json is missing";
  return json::parse(f);
}

// A bsf-only config: a stable fourth-order discrete plant with one sample of delay.
json discrete_config() {
  return json{{"name", "discrete plant"},
              {"plant",
               {{"discrete",
                 {{"a", {1.0, -1.6, 1.1, -0.4, 0.06}}, {"b", {0.0, 0.3, 0.2, -0.1}}, {"d", 1}, {"sampling_frequency_hz", 800.0}}}}},
              {"disturbances", {{{"frequency", 400.0}}, {{"frequency", 550.0}}}},
              {"bsf", {{"attenuation_db", 40}, {"zeta_d", 0.04}, {"extra_poles", {{"count", 2}, {"radius", 0.42}}}, {"hr1", {1.0, 0.0, -1.0}}}}};
}

std::vector<double> vec(const json& j) { return j.get<std::vector<double>>(); }

std::vector<double> mul(const std::vector<double>& x, const std::vector<double>& y) {
  std::vector<double> r(x.size() + y.size() - 1, 0.0);
  for (std::size_t i = 0; i < x.size(); ++i)
    for (std::size_t j = 0; j < y.size(); ++j) r[i + j] += x[i] * y[j];
  return r;
}

// max |A S + z^-d B R - P| / max |P|, from the report's arrays.
double identity_error(const json& b) {
  std::vector<double> bd(static_cast<std::size_t>(b["d"].get<int>()), 0.0);
  for (double c : vec(b["b"])) bd.push_back(c);
  const std::vector<double> as = mul(vec(b["a"]), vec(b["s"])), br = mul(bd, vec(b["r"])), p = vec(b["p"]);
  const std::size_t n = std::max({as.size(), br.size(), p.size()});
  double err = 0.0, scale = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const double l = (k < as.size() ? as[k] : 0.0) + (k < br.size() ? br[k] : 0.0), r = k < p.size() ? p[k] : 0.0;
    err = std::max(err, std::abs(l - r));
    scale = std::max(scale, std::abs(r));
  }
  return err / scale;
}

TEST(BsfCli, VcmConfigReportsTheContractKeys) {
  const std::string out = temp_dir("bsf_vcm");
  const CliResult r = run_cli("bsf " + source_path("configs/vcm_bsf.json") + " -o " + out + " --quiet");
  ASSERT_EQ(r.code, 0) << r.err;
  const json rep = read_json(out + "/report.json");
  EXPECT_EQ(rep["command"], "bsf");
  const json& b = rep["bsf"];
  for (const char* k : {"a", "b", "d", "r", "s", "q", "p", "bezout_size_direct", "bezout_size_yk", "yk_direct_difference",
                        "attenuation", "max_amplification_db", "margins", "closed_loop"})
    EXPECT_TRUE(b.contains(k)) << k;
  EXPECT_EQ(b["a"][0], 1.0);                         // A monic
  EXPECT_EQ(b["b"][0], 0.0);                         // B = b_1 z^-1 + ...
  EXPECT_NEAR(b["s"][0].get<double>(), 1.0, 1e-14);  // S monic
  EXPECT_LT(identity_error(b), 1e-12);
  // VCM by ZOH: nA = nB = 2, d = 0; hr1 = 1 + z^-1 (nHR1 = 1), hs1 = 1; n = 3.
  EXPECT_EQ(b["bezout_size_direct"], 2 + 2 + 0 + 0 + 1 + 6 - 1);
  EXPECT_EQ(b["bezout_size_yk"], 2 + 0 + 1 + 6 - 1);
  EXPECT_EQ(b["q"].size(), 6u);  // Q of order 2n - 1
  const json cfg = vcm_bsf();
  ASSERT_EQ(b["attenuation"].size(), cfg["disturbances"].size());
  for (std::size_t i = 0; i < b["attenuation"].size(); ++i) {
    const json& a = b["attenuation"][i];
    EXPECT_EQ(a["frequency"], cfg["disturbances"][i]["frequency"]);
    EXPECT_NEAR(a["filter_db"].get<double>(), -cfg["bsf"]["attenuation_db"][i].get<double>(), 1e-9);
    EXPECT_LT(a["value_db"].get<double>(), 0.0);
  }
  EXPECT_TRUE(b["closed_loop"]["stable"].get<bool>());
  EXPECT_LT(b["closed_loop"]["spectral_radius"].get<double>(), 1.0);
  EXPECT_LT(b["closed_loop"]["pole_cross_check"].get<double>(), 1e-8);
  EXPECT_GT(b["margins"]["modulus_margin"].get<double>(), 0.0);
  EXPECT_TRUE(fs::exists(out + "/bsf_syp.svg"));
  EXPECT_TRUE(fs::exists(out + "/report.md"));
}

TEST(BsfCli, DiscretePlantConfig) {
  const std::string out = temp_dir("bsf_discrete");
  const std::string path = write_temp_config("bsf_discrete", discrete_config().dump());
  const CliResult r = run_cli("bsf " + path + " -o " + out + " --quiet");
  ASSERT_EQ(r.code, 0) << r.err;
  const json b = read_json(out + "/report.json")["bsf"];
  EXPECT_EQ(b["d"], 1);
  EXPECT_EQ(b["sampling_frequency_hz"], 800.0);
  EXPECT_LT(identity_error(b), 1e-12);
  // nA = 4, nB = 3, d = 1, nHS1 = 0, nHR1 = 2, n = 2.
  EXPECT_EQ(b["bezout_size_direct"], 4 + 3 + 1 + 0 + 2 + 4 - 1);
  EXPECT_EQ(b["bezout_size_yk"], 3 + 1 + 2 + 4 - 1);
  // H_R1 = 1 - z^-2 opens the loop at 0 and Nyquist: R(1) = R(-1) = 0.
  double r1 = 0.0, rm1 = 0.0, scale = 0.0;
  const std::vector<double> rc = vec(b["r"]);
  for (std::size_t k = 0; k < rc.size(); ++k) {
    r1 += rc[k];
    rm1 += (k % 2 ? -1.0 : 1.0) * rc[k];
    scale = std::max(scale, std::abs(rc[k]));
  }
  EXPECT_NEAR(r1, 0.0, 1e-12 * scale);
  EXPECT_NEAR(rm1, 0.0, 1e-12 * scale);
}

struct BadCase {
  const char* what;
  bool discrete;  // on discrete_config(), else on vcm_bsf()
  const char* pointer;
  json value;
  const char* expected;  // the pointer named in the message
};

TEST(BsfCli, BadInputExitsTwoNamingTheKey) {
  const std::vector<BadCase> cases = {
      {"M_i = 0", false, "/bsf/attenuation_db/1", 0, "/bsf/attenuation_db/1"},
      {"M_i < 0", false, "/bsf/attenuation_db/0", -3, "/bsf/attenuation_db/0"},
      {"M_i not a number", false, "/bsf/attenuation_db/2", "inf", "/bsf/attenuation_db/2"},
      {"zeta_d = 1", false, "/bsf/zeta_d", 1.0, "/bsf/zeta_d"},
      {"zeta_d = 0", false, "/bsf/zeta_d", 0.0, "/bsf/zeta_d"},
      {"Nyquist below 660 rad/s", false, "/bsf/sampling_frequency_hz", 200, "/bsf/sampling_frequency_hz"},
      {"extra poles outside the unit disc", false, "/bsf/extra_poles/radius", 1.5, "/bsf/extra_poles/radius"},
      {"too many extra poles", false, "/bsf/extra_poles/count", 9, "/bsf/extra_poles/count"},
      {"hs1 not monic", false, "/bsf/hs1", json::array({2.0}), "/bsf/hs1/0"},
      {"unknown key", false, "/bsf/zeta", 0.1, "/bsf/zeta"},
      {"unstable discrete plant", true, "/plant/discrete/a", json::array({1.0, -2.5, 1.0}), "/plant/discrete/a"},
      {"discrete B with a direct term", true, "/plant/discrete/b", json::array({0.1, 0.3}), "/plant/discrete/b"},
      {"hr1 sharing the plant's pole z = 0.5", true, "/plant/discrete/a", json::array({1.0, -0.5}), "/bsf/hr1"},
      {"Nyquist of the discrete plant below 550 rad/s", true, "/plant/discrete/sampling_frequency_hz", 150,
       "/plant/discrete/sampling_frequency_hz"},
  };
  for (const BadCase& c : cases) {
    json j = c.discrete ? discrete_config() : vcm_bsf();
    j[json::json_pointer(c.pointer)] = c.value;
    if (std::string(c.what).rfind("hr1", 0) == 0) j["bsf"]["hr1"] = json::array({1.0, -0.5});
    const std::string out = temp_dir("bsf_bad");
    const CliResult r = run_cli("bsf " + write_temp_config("bad", j.dump()) + " -o " + out + " --quiet");
    EXPECT_EQ(r.code, 2) << c.what << ": " << r.err;
    EXPECT_NE(r.err.find(c.expected), std::string::npos) << c.what << ": " << r.err;
    EXPECT_FALSE(fs::exists(out + "/report.json")) << c.what;
  }
  // An unstable continuous plant (a pole at s = +1): its ZOH pole e^T is outside the unit disc.
  json j = vcm_bsf();
  j["plant"]["den"] = {1.0, 0.0, -1.0};
  const CliResult r = run_cli("bsf " + write_temp_config("unstable", j.dump()) + " --quiet");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("/plant/den"), std::string::npos) << r.err;
  // No bsf section.
  json k = vcm_bsf();
  k.erase("bsf");
  const CliResult s = run_cli("bsf " + write_temp_config("nobsf", k.dump()) + " --quiet");
  EXPECT_EQ(s.code, 2) << s.err;
  EXPECT_NE(s.err.find("/bsf"), std::string::npos) << s.err;
}

TEST(CompareMethodsCli, OneTableOfEveryMethodWithBothResponses) {
  const std::string out = temp_dir("compare_methods");
  const CliResult r =
      run_cli("compare " + source_path("configs/vcm_bsf.json") + " --methods rgeso,geso,bsf -o " + out + " --quiet");
  ASSERT_TRUE(r.code == 0 || r.code == 1) << r.err;
  const json rep = read_json(out + "/report.json");
  const json& rows = rep["comparison"];
  ASSERT_EQ(rows.size(), 6u);
  const std::vector<std::string> names = {"RGESO", "GESO_1", "GESO_2", "GESO_3", "GESO_4", "BSF"};
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(rows[i]["method"], names[i]);
    EXPECT_FALSE(rows[i]["output_response"].get<std::string>().empty());
    EXPECT_FALSE(rows[i]["input_response"].get<std::string>().empty());
    EXPECT_EQ(rows[i]["output_db"].size(), 3u);
    EXPECT_EQ(rows[i]["input_db"].size(), 3u);
    for (std::size_t k = 0; k < 3; ++k)  // the band's worst is no better than its centre
      EXPECT_GE(rows[i]["output_band_db"][k].get<double>(), rows[i]["output_db"][k].get<double>() - 1e-9);
    EXPECT_GT(rows[i]["modulus_margin"].get<double>(), 0.0);
  }
  EXPECT_EQ(rows[5]["time_domain"], "discrete");
  EXPECT_EQ(rows[5]["redesign_system_size"], 9);  // (28) + 1 for the VCM
  // The BSF row's S_yp at w_i is the bsf command's (an independent run of the design).
  const std::string bout = temp_dir("compare_methods_bsf");
  ASSERT_EQ(run_cli("bsf " + source_path("configs/vcm_bsf.json") + " -o " + bout + " --quiet").code, 0);
  const json b = read_json(bout + "/report.json")["bsf"];
  for (std::size_t k = 0; k < 3; ++k)
    EXPECT_NEAR(rows[5]["output_db"][k].get<double>(), b["attenuation"][k]["value_db"].get<double>(), 1e-9);
  // The RGESO row's G_d^y at w_i is the spec's attenuation constraint value (observer/spec.h).
  int checked = 0;
  for (const json& c : rep["constraints"])
    if (c["name"] == "attenuation") {
      EXPECT_NEAR(rows[0]["input_db"][c["index"].get<std::size_t>()].get<double>(), c["value_db"].get<double>(), 1e-6);
      ++checked;
    }
  EXPECT_EQ(checked, 3);
  EXPECT_TRUE(fs::exists(out + "/compare_methods_output.svg"));
  EXPECT_TRUE(fs::exists(out + "/compare_methods_input.svg"));
  // An unknown method names the flag.
  const CliResult u = run_cli("compare " + source_path("configs/vcm_bsf.json") + " --methods rgeso,lqg --quiet");
  EXPECT_EQ(u.code, 2) << u.err;
  EXPECT_NE(u.err.find("--methods"), std::string::npos) << u.err;
}

}  // namespace
}  // namespace rgeso::test
