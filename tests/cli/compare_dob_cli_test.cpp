// `compare --methods ...,dob` end to end (docs/compare.md): configs/vcm_compare_dob.json
// with all four methods; the DOB row against the `dob` command on configs/vcm_dob.json
// (the same VCM in other state coordinates, x = [y, y'] instead of the controllable
// form: the loop's transfer functions, hence its margins, must be the same); the
// position-only VCM (no low-order DOB: exit 2 at /dob, nothing written); the dob
// section's rules; validate's view; and `rgeso-tune schema` against every shipped config.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "cli/cli_util.h"
#include "io/schema_checker.h"

namespace rgeso::test {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

json compare_config() { return read_json(source_path("configs/vcm_compare_dob.json")); }

TEST(CompareDobCli, FourMethodsSideBySide) {
  const std::string out = temp_dir("compare_dob");
  const CliResult r = run_cli("compare " + source_path("configs/vcm_compare_dob.json") +
                              " --methods rgeso,geso,bsf,dob -o " + out);
  ASSERT_EQ(r.code, 0) << r.err;  // every loop stable, the Table 4 RGESO meets the spec
  const json rep = read_json(out + "/report.json");
  const json& rows = rep["comparison"];
  ASSERT_EQ(rows.size(), 7u);  // RGESO, GESO_1..4, BSF, DOB
  std::set<std::string> families;
  for (const json& row : rows) {
    families.insert(row["family"].get<std::string>());
    std::set<std::string> keys, first;
    for (const auto& [k, v] : row.items()) keys.insert(k);
    for (const auto& [k, v] : rows[0].items()) first.insert(k);
    EXPECT_EQ(keys, first) << row["method"];  // the same columns for every method
  }
  EXPECT_EQ(families, (std::set<std::string>{"rgeso", "geso", "bsf", "dob"}));
  const json& d = rows[6];
  EXPECT_EQ(d["method"], "DOB");
  EXPECT_EQ(d["time_domain"], "continuous");
  EXPECT_EQ(d["stable"], true);
  EXPECT_EQ(d["controller_order"], 8);  // p = 7 (bias + 3 harmonics), w = 0, + the integrator
  ASSERT_EQ(d["input_db"].size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    // The internal model: G_d^y vanishes at w_k (rounding level), not in the band around it.
    EXPECT_LT(d["input_db"][k].get<double>(), -250.0);
    EXPECT_GT(d["input_band_db"][k].get<double>(), d["input_db"][k].get<double>() + 100.0);
    EXPECT_GE(d["output_band_db"][k].get<double>(), d["output_db"][k].get<double>() - 1e-9);
  }
  // The dob command on the VCM in the coordinates x = [y, y'] (configs/vcm_dob.json: same
  // tau, harmonics and gamma): the same loop, so the same margins.
  const std::string dout = temp_dir("compare_dob_dob");
  ASSERT_EQ(run_cli("dob " + source_path("configs/vcm_dob.json") + " -o " + dout + " --quiet").code, 0);
  const json m = read_json(dout + "/report.json")["dob"]["loop"]["margins"];
  for (const char* k : {"phase_margin_deg", "delay_margin_s", "gain_margin_db"}) {
    const std::string key = k;
    ASSERT_EQ(m[key].is_null(), d[key].is_null()) << k;
    if (!m[key].is_null()) {
      EXPECT_NEAR(d[key].get<double>(), m[key].get<double>(), 1e-6 * std::abs(m[key].get<double>())) << k;
    }
  }
  EXPECT_NE(slurp(out + "/report.md").find("| DOB | continuous |"), std::string::npos);
  EXPECT_TRUE(fs::exists(out + "/compare_methods_input.svg"));

  // The stdout summary: both responses at each w_i, named in the header; each row's
  // numbers are the report's output_db then input_db (two decimals).
  const std::size_t h = r.out.rfind('\n', r.out.find("output-disturbance"));
  const std::size_t h0 = h == std::string::npos ? 0 : h + 1;
  const std::string header = r.out.substr(h0, r.out.find('\n', h0) - h0);
  EXPECT_NE(header.find("output-disturbance response at w_i (dB)"), std::string::npos) << header;
  EXPECT_NE(header.find("input-disturbance attenuation at w_i (dB)"), std::string::npos) << header;
  for (const json& row : rows) {
    std::string expected = row["method"].get<std::string>();
    const std::size_t at = r.out.find("\n" + expected + " ");
    ASSERT_NE(at, std::string::npos) << expected << "\n" << r.out;
    std::istringstream line(r.out.substr(at + 1 + expected.size(), r.out.find('\n', at + 1) - at - 1 - expected.size()));
    for (const char* key : {"output_db", "input_db"})
      for (const json& v : row[key]) {
        double printed = 0;
        line >> printed;
        EXPECT_NEAR(printed, v.get<double>(), 0.005 + 1e-12) << expected << " " << key;
      }
  }

  // compare_methods_input.svg: the DOB's exact zeros drawn at a floor 20 dB below the
  // lowest other magnitude, which is at most the RGESO's -100 dB at w_i (plotted there).
  const std::string svg = slurp(out + "/compare_methods_input.svg");
  const std::string open = "<g class='zero-floor' data-floor-db='";
  const std::size_t g = svg.find(open);
  ASSERT_NE(g, std::string::npos) << "no floor for the DOB's exact zeros";
  const double floor_db = std::stod(svg.substr(g + open.size()));
  double lowest_other = 0;
  for (const json& row : rows)
    if (row["method"] != "DOB")
      for (const json& v : row["input_db"]) lowest_other = std::min(lowest_other, v.get<double>());
  EXPECT_LE(floor_db, lowest_other - 20.0 + 1e-9);
  EXPECT_GT(floor_db, -250.0);  // far above the -600 dB of the zeros
}

// Issue 27: `compare --methods rgeso,dob` on (s + 3) / ((s + 1)(s + 2)(s + 4)) with y and
// y' measured once ended in exit 3 (docs/dob.md: (17) fixes R at the zero -3). Exit 0
// with nothing on stderr (both loops stable, a spec both meet), the DOB row stable with
// order p + w + 1 = 5, and its margins those of the `dob` command on the same plant
// written in state space (its controllable form: companion A, B = F = e_3, C = [c; c A]
// with c = [3 1 0]).
TEST(CompareDobCli, RFixedAtThePlantZero) {
  json c = compare_config();
  c["plant"] = {{"num", {1, 3}}, {"den", {1, 7, 14, 8}}};
  c["b0"] = 1;
  c["controller"]["gains"] = {100, 20};
  c["disturbances"] = json::parse(R"([{"frequency": 10, "min": 9, "max": 11}])");
  c["spec"]["attenuation_db"] = {-50};
  c["spec"]["band_db"] = {-50};
  c["spec"]["band_fraction"] = {0.02};
  c["spec"]["omega_min"] = 5;
  c["design"] = json::parse(R"({"omega_o": 50, "zeta_n": [10], "zeta_d": [1]})");
  c.erase("bsf");
  c["dob"] = json::parse(R"({"tau": 0.01, "controller": {"characteristic": [[1, 10], [1, 10], [1, 10], [1, 10]]}})");
  const std::string out = temp_dir("compare_zero3");
  const CliResult r = run_cli("compare " + write_temp_config("compare_zero3", c.dump()) + " --methods rgeso,dob -o " + out);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  const json rows = read_json(out + "/report.json")["comparison"];
  ASSERT_EQ(rows.size(), 2u);
  const json& d = rows[1];
  EXPECT_EQ(d["method"], "DOB");
  EXPECT_EQ(d["stable"], true);
  EXPECT_EQ(d["controller_order"], 5);
  const json dc = json::parse(R"({"plant":{"state_space":{"A":[[0,1,0],[0,0,1],[-8,-14,-7]],"B":[[0],[0],[1]],
    "C":[[3,1,0],[0,3,1]],"F":[0,0,1]}},"dob":{"omega":10,"tau":0.01,
    "controller":{"characteristic":[[1,10],[1,10],[1,10],[1,10]]}}})");
  const std::string dout = temp_dir("compare_zero3_dob");
  ASSERT_EQ(run_cli("dob " + write_temp_config("zero3_dob", dc.dump()) + " -o " + dout + " --quiet").code, 0);
  const json m = read_json(dout + "/report.json")["dob"]["loop"]["margins"];
  for (const char* k : {"phase_margin_deg", "delay_margin_s", "gain_margin_db"}) {
    ASSERT_FALSE(m[k].is_null()) << k;
    EXPECT_NEAR(d[k].get<double>(), m[k].get<double>(), 1e-9 * std::abs(m[k].get<double>())) << k;
  }
}

// Exit 2 naming `pointer` (and `what` in the message), no report written.
void expect_rejected(const json& c, const std::string& methods, const std::string& pointer, const std::string& what) {
  const std::string path = write_temp_config("compare_dob_bad", c.dump());
  const std::string out = temp_dir("compare_dob_bad_out");
  const CliResult r = run_cli("compare " + path + " --methods " + methods + " -o " + out + " --quiet");
  EXPECT_EQ(r.code, 2) << pointer << ": " << r.err;
  EXPECT_NE(r.err.find(pointer), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(what), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out + "/report.json")) << pointer;
}

TEST(CompareDobCli, PositionOnlyVcmHasNoLowOrderDob) {
  json c = compare_config();
  c["measured_derivatives"] = 1;  // y only: C = [y], (17a) and (17b) have no common solution
  c["observer"]["plant_states"] = 1;
  expect_rejected(c, "rgeso,dob", "/dob", "no low-order DOB of this form exists");
  // The other methods run on the same config (the DOB design is the dob method's).
  const CliResult r = run_cli("compare " + write_temp_config("q1", c.dump()) + " --methods rgeso,geso --quiet");
  EXPECT_TRUE(r.code == 0 || r.code == 1) << r.err;
}

TEST(CompareDobCli, DobSectionRules) {
  json c = compare_config();
  c["dob"].erase("controller");
  expect_rejected(c, "dob", "/dob/controller", "required");
  c = compare_config();
  c["dob"]["simulation"] = json::object();
  expect_rejected(c, "dob", "/dob/simulation", "plant.state_space");
  c = compare_config();
  c["dob"]["tau"] = -1;
  expect_rejected(c, "rgeso", "/dob/tau", "");  // every section present is validated
  c = compare_config();
  c["dob"]["controller"]["characteristic"] = json::array({json::array({1, 100})});  // degree 1, not n + 1 = 3
  expect_rejected(c, "rgeso,dob", "/dob/controller", "");
  c = compare_config();
  c.erase("dob");
  expect_rejected(c, "rgeso,dob", "/dob", "needs a dob section");
}

TEST(CompareDobCli, ValidateSaysWhichCommands) {
  const CliResult v = run_cli("validate " + source_path("configs/vcm_compare_dob.json") + " --json --quiet");
  ASSERT_EQ(v.code, 0) << v.err;
  const json j = json::parse(v.out);
  EXPECT_EQ(j["commands"]["compare"]["valid"], true);
  EXPECT_EQ(j["commands"]["bsf"]["valid"], true);
  EXPECT_EQ(j["commands"]["dob"]["valid"], false);  // a dob config has plant.state_space and no b0
  EXPECT_NE(j["commands"]["dob"]["error"].get<std::string>().find("compare --methods dob"), std::string::npos);
}

TEST(SchemaCli, EveryShippedConfigMatchesOneBranchOfThePrintedSchema) {
  const CliResult r = run_cli("schema");
  ASSERT_EQ(r.code, 0) << r.err;
  const json s = json::parse(r.out);
  ASSERT_EQ(s["oneOf"].size(), 2u);
  int dob_configs = 0, configs = 0;
  for (const auto& e : fs::directory_iterator(source_path("configs"))) {
    if (e.path().extension() != ".json") continue;
    const json c = read_json(e.path().string());
    const auto errors = schema_errors(s, c);
    EXPECT_TRUE(errors.empty()) << e.path().filename() << ": " << (errors.empty() ? "" : errors.front());
    ++configs;
    if (!c.contains("b0")) {
      ++dob_configs;
      EXPECT_TRUE(schema_errors(s["oneOf"][1], c).empty()) << e.path().filename();
    }
  }
  EXPECT_GE(dob_configs, 2);  // dc_motor_dob, vcm_dob
  EXPECT_GE(configs, 10);
  // What the readers reject, the schema rejects: a wrong matrix type, F missing, the
  // simulation in an RGESO config's dob section, a positive R.
  json d = read_json(source_path("configs/vcm_dob.json"));
  d["plant"]["state_space"]["A"] = "identity";
  EXPECT_FALSE(schema_errors(s, d).empty());
  d = read_json(source_path("configs/vcm_dob.json"));
  d["plant"]["state_space"].erase("F");
  EXPECT_FALSE(schema_errors(s, d).empty());
  d["dob"]["R"] = 5;
  EXPECT_FALSE(schema_errors(s, d).empty());
  json c = compare_config();
  c["dob"]["simulation"] = json::object();
  EXPECT_FALSE(schema_errors(s, c).empty());
  c = compare_config();
  c["dob"].erase("controller");
  EXPECT_FALSE(schema_errors(s, c).empty());
}

}  // namespace
}  // namespace rgeso::test
