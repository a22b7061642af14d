// Hostile or careless input as the user sees it (issue 16): a config far too large, too
// deeply nested or with keys holding control characters ends in exit 2 with one line on
// stderr naming where, fast, and with no output written.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "cli/cli_util.h"

namespace rgeso::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const std::string kPaper = source_path("configs/vcm_paper.json");

TEST(HostileInput, A50MegabyteConfigIsRejectedUnread) {
  const fs::path root = temp_dir("huge");
  const fs::path cfg = root / "huge.json";
  {
    std::ofstream f(cfg, std::ios::binary);
    f << slurp(kPaper);
    f << std::string(50u << 20, ' ');  // valid JSON, 50 MB
  }
  const CliResult v = run_cli("validate " + cfg.string());
  expect_one_line_exit_2(v, "bytes, more than the limit of 8388608 (8 MiB)");
  const CliResult m = run_cli("margins " + cfg.string() + " -o " + (root / "out").string());
  expect_one_line_exit_2(m, "more than the limit");
  EXPECT_FALSE(fs::exists(root / "out"));
}

TEST(HostileInput, DeepNestingAndLongArrays) {
  json j = read_json(kPaper);
  j.erase("robust");
  std::string t = j.dump();
  const std::string deep = t.substr(0, t.size() - 1) + ",\"robust\":" + std::string(200000, '[') + std::string(200000, ']') + "}";
  expect_one_line_exit_2(run_cli("validate " + write_temp_config("deep", deep)),
                         "config error at /robust: arrays and objects nested deeper than 64 levels");
  expect_one_line_exit_2(run_cli("validate " + write_temp_config("unclosed", std::string(5000000, '['))),
                         "nested deeper than 64 levels");
  std::string longer = t.substr(0, t.size() - 1) + ",\"robust\":[0";
  for (int i = 1; i < 1000000; ++i) longer += ",0";
  longer += "]}";
  expect_one_line_exit_2(run_cli("validate " + write_temp_config("long", longer)),
                         "config error at /robust/100000: an array has more than 100000 entries");
}

TEST(HostileInput, ControlCharactersInAKeyStayOnOneLine) {
  std::string t = slurp(kPaper);
  t.insert(t.find('{') + 1, "\"\\u00f1\\r\\nx\": 1,");
  const CliResult r = run_cli("validate " + write_temp_config("control", t));
  expect_one_line_exit_2(r, "config error at /\xc3\xb1\\r\\nx: unknown key");
  std::string s = slurp(kPaper);
  s.insert(s.find('{') + 1, "\"a/b~c\\\\d\": 1,");
  expect_one_line_exit_2(run_cli("validate " + write_temp_config("escapes", s)),
                         "config error at /a~1b~0c\\\\d: unknown key");
}

// At the supported limit of N (11 disturbances on the VCM) margins runs to an answer:
// every closed-loop pole certified (tests/observer/scale_test.cpp has the oracles).
TEST(HostileInput, ElevenDisturbancesRunToAnAnswer) {
  json j = read_json(kPaper);
  j.erase("spec");
  j["disturbances"] = json::array();
  for (int k = 1; k <= 11; ++k) j["disturbances"].push_back({{"frequency", 200.0 * k}});
  j["design"] = {{"omega_o", 3000}, {"zeta_n", std::vector<double>(11, 33.85)}, {"zeta_d", std::vector<double>(11, 0.23)}};
  const std::string out = temp_dir("n11") + "/out";
  const CliResult r = run_cli("margins " + write_temp_config("n11", j.dump()) + " -o " + out + " --quiet");
  ASSERT_TRUE(r.code == 0 || r.code == 1) << r.err;
  const json rep = read_json(out + "/report.json");
  EXPECT_LE(rep.at("closed_loop").at("pole_cross_check").get<double>(), 1e-6);
  EXPECT_EQ(rep.at("design").at("resonance_frequencies").size(), 11u);
}

// One validation per command: `validate` says which commands a config is valid for,
// with the same requirements the commands check, and every command checks every section
// present.
TEST(HostileInput, ValidateAgreesWithTheCommands) {
  const std::string geso = source_path("configs/vcm_geso4.json");
  const CliResult v = run_cli("validate " + geso + " --json");
  ASSERT_EQ(v.code, 0) << v.err;
  const json j = json::parse(v.out);
  const json& c = j.at("commands");
  EXPECT_TRUE(c.at("margins").at("valid").get<bool>());
  EXPECT_TRUE(c.at("tune").at("valid").get<bool>());
  EXPECT_FALSE(c.at("compare").at("valid").get<bool>());
  EXPECT_EQ(c.at("compare").at("pointer"), "/observer/type");
  EXPECT_FALSE(c.at("robust-check").at("valid").get<bool>());
  EXPECT_EQ(c.at("robust-check").at("pointer"), "/disturbances");
  EXPECT_FALSE(c.contains("validate"));
  EXPECT_FALSE(c.contains("schema"));
  // What validate says, the command does: before any computation, with the same message.
  const std::string out = temp_dir("geso_robust") + "/out";
  const CliResult r = run_cli("robust-check " + geso + " -o " + out);
  expect_one_line_exit_2(r, "config error at /disturbances: robust-check: the family needs one range per resonance");
  EXPECT_NE(r.err.find(c.at("robust-check").at("error").get<std::string>()), std::string::npos) << r.err;
  EXPECT_EQ(run_cli("margins " + geso + " -o " + out + " --quiet").code, 0);

  // An invalid section that margins does not use still fails margins (and validate).
  json bad = read_json(source_path("configs/vcm_paper.json"));
  bad["anf"] = {{"trace", {{"points", 123456789}}}};
  std::string text = bad.dump();
  text.replace(text.find("123456789"), 9, "1.8e308");  // overflows a double
  const std::string cfg = write_temp_config("bad_anf", text);
  expect_one_line_exit_2(run_cli("validate " + cfg), "/anf/trace/points");
  expect_one_line_exit_2(run_cli("margins " + cfg + " -o " + temp_dir("bad_anf_out") + "/out"), "/anf/trace/points");
}

}  // namespace
}  // namespace rgeso::test
