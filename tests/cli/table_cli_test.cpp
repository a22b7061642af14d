// `rgeso-tune table` and `merge` end to end: shards through GNU parallel (or xargs -P)
// merged byte-identical to the unsharded run, --jobs, --resume after a killed run and
// over truncated or foreign point files, the midpoint validation of a deliberately
// coarse tuned table (oracle: the interpolated design analysed here through the
// library), and bad input (exit 2, no work done).
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "cli/cli_util.h"
#include "io/config.h"
#include "observer/analysis.h"
#include "observer/spec.h"
#include "test_util.h"

namespace rgeso::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// configs/vcm_paper.json (the published design) with a margins-mode table of
// nf x nb points over the first disturbance's frequency (min/max following) and b0.
std::string margins_table(const std::string& name, int nf, int nb) {
  std::ifstream f(source_path("configs/vcm_paper.json"));
  EXPECT_TRUE(f.good()) << "configs/vcm_paper.json is missing";
  json c = json::parse(f);
  c["table"] = {{"axes",
                 {{{"pointer", "/disturbances/0/frequency"},
                   {"linspace", {185, 215, nf}},
                   {"follow", {{{"pointer", "/disturbances/0/min"}, {"factor", 0.9}}, {{"pointer", "/disturbances/0/max"}, {"factor", 1.1}}}}},
                  {{"pointer", "/b0"}, {"linspace", {20151, 24629, nb}}}}},
                {"mode", "margins"}};
  return write_temp_config(name, c.dump(2));
}

bool have(const std::string& program) { return std::system(("command -v " + program + " > /dev/null 2>&1").c_str()) == 0; }

TEST(TableCli, ThreeShardsMergedEqualTheUnshardedRun) {
  const std::string cfg = margins_table("shards", 4, 3);
  const std::string whole = temp_dir("whole"), root = temp_dir("shards");
  const CliResult r = run_cli("table " + cfg + " -o " + whole + " --quiet");
  ASSERT_TRUE(r.code == 0 || r.code == 1) << r.err;
  // The three shards as a batch engine runs them: GNU parallel when installed, else xargs -P.
  const std::string one = std::string("'") + RGESO_CLI + "' table " + cfg + " --shard {}/3 -o " + root + "/s{} --quiet";
  const std::string cmd = have("parallel") ? "parallel -j 3 \"" + one + "\" ::: 1 2 3"
                                           : "printf '1\\n2\\n3\\n' | xargs -P 3 -I{} sh -c \"" + one + "\"";
  std::printf("[     INFO ] %s\n", have("parallel") ? "shards through GNU parallel" : "shards through xargs -P");
  (void)std::system(cmd.c_str());  // a shard's verdict (0 or 1) is not the point here
  for (int k = 1; k <= 3; ++k) ASSERT_TRUE(fs::exists(root + "/s" + std::to_string(k) + "/shard.json")) << k;
  // Shard k holds exactly the indices i with i mod 3 = k - 1.
  for (int k = 1; k <= 3; ++k)
    for (int i = 0; i < 12; ++i)
      EXPECT_EQ(fs::exists(root + "/s" + std::to_string(k) + "/points/" + std::to_string(i) + ".json"), i % 3 == k - 1) << k << " " << i;
  const std::string merged = temp_dir("merged");
  const CliResult m = run_cli("merge " + merged + " " + root + "/s1 " + root + "/s2 " + root + "/s3 --quiet");
  EXPECT_EQ(m.code, r.code) << m.err;
  for (const char* file : {"table.csv", "gain_table.h", "table.json", "table.md"}) {
    ASSERT_TRUE(fs::exists(merged + "/" + file)) << file;
    EXPECT_EQ(slurp(merged + "/" + file), slurp(whole + "/" + file)) << file << " differs";
  }
  // --jobs 2 (worker processes) writes the same points and table.
  const std::string jobs = temp_dir("jobs2");
  EXPECT_EQ(run_cli("table " + cfg + " -o " + jobs + " --jobs 2 --quiet").code, r.code);
  EXPECT_EQ(slurp(jobs + "/table.csv"), slurp(whole + "/table.csv"));
  for (int i = 0; i < 12; ++i)
    EXPECT_EQ(slurp(jobs + "/points/" + std::to_string(i) + ".json"), slurp(whole + "/points/" + std::to_string(i) + ".json")) << i;

  // The csv: the contract's header, one row per point in index order.
  const std::string csv = slurp(whole + "/table.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "index,/disturbances/0/frequency,/b0,status,omega_o,zeta_n_1,zeta_n_2,zeta_n_3,zeta_d_1,zeta_d_2,zeta_d_3,"
            "gain_margin_db,phase_margin_deg,delay_margin_s,modulus_margin,robust_verdict");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 13);
  // Each point report is the margins report of its own config: point 5 = (1, 2) =
  // 195 rad/s, b0 = 24629, against `margins` run on that config.
  const json p5 = read_json(whole + "/points/5.json");
  EXPECT_EQ(p5["point"]["index"], 5);
  EXPECT_EQ(p5["point"]["axes"][0]["value"].get<double>(), 195.0);
  EXPECT_EQ(p5["point"]["axes"][1]["value"].get<double>(), 24629.0);
  json c5 = json::parse(slurp(cfg));
  c5.erase("table");
  c5["disturbances"][0] = {{"frequency", 195.0}, {"min", 0.9 * 195.0}, {"max", 1.1 * 195.0}};
  c5["b0"] = 24629.0;
  const std::string dir5 = temp_dir("p5");
  (void)run_cli("margins " + write_temp_config("p5", c5.dump()) + " -o " + dir5 + " --quiet");
  const json m5 = read_json(dir5 + "/report.json");
  EXPECT_EQ(p5["margins"], m5["margins"]);
  EXPECT_EQ(p5["constraints"], m5["constraints"]);
}

TEST(TableCli, MergeRejectsMissingDuplicatedForeignAndOtherConfigs) {
  const std::string cfg = margins_table("merge_bad", 3, 2), other = margins_table("merge_other", 3, 3);
  const std::string root = temp_dir("merge_bad");
  for (int k = 1; k <= 2; ++k)
    (void)run_cli("table " + cfg + " --shard " + std::to_string(k) + "/2 -o " + root + "/s" + std::to_string(k) + " --quiet");
  (void)run_cli("table " + other + " --shard 1/2 -o " + root + "/o1 --quiet");
  const std::string out = root + "/out";
  CliResult r = run_cli("merge " + out + " " + root + "/s1");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("missing"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(": 1 3 5"), std::string::npos) << r.err;
  r = run_cli("merge " + out + " " + root + "/s1 " + root + "/s2 " + root + "/s2");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("duplicated"), std::string::npos) << r.err;
  r = run_cli("merge " + out + " " + root + "/s1 " + root + "/o1");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("different configs"), std::string::npos) << r.err;
  // A point file of the other config dropped into a shard: foreign.
  fs::copy_file(root + "/o1/points/2.json", root + "/s2/points/3.json", fs::copy_options::overwrite_existing);
  r = run_cli("merge " + out + " " + root + "/s1 " + root + "/s2");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("foreign"), std::string::npos) << r.err;
  r = run_cli("merge " + out + " " + root + "/nowhere");
  EXPECT_EQ(r.code, 2);
  EXPECT_FALSE(fs::exists(out + "/table.csv"));
}

TEST(TableCli, ResumeAfterAKilledRunRecomputesOnlyWhatIsMissingOrUntrusted) {
  const std::string cfg = margins_table("resume", 40, 5);  // 200 points of a few ms each
  const std::string full = temp_dir("resume_full"), dir = temp_dir("resume");
  ASSERT_LE(run_cli("table " + cfg + " -o " + full + " --quiet").code, 1);
  // Killed (SIGKILL) part-way, once 20 point files exist: only complete files are left.
  const std::string kill = "'" + std::string(RGESO_CLI) + "' table " + cfg + " -o " + dir + " --quiet > /dev/null 2>&1 & pid=$!; " +
                           "for i in $(seq 1 2000); do [ $(ls " + dir + "/points 2>/dev/null | wc -l) -ge 20 ] && break; sleep 0.01; done; " +
                           "kill -9 $pid 2> /dev/null; wait $pid 2> /dev/null; true";
  (void)std::system(kill.c_str());
  std::size_t left = 0;
  if (fs::exists(dir + "/points"))
    for (const auto& e : fs::directory_iterator(dir + "/points")) left += e.path().filename().string()[0] != '.';
  std::printf("[     INFO ] the killed run left %zu of 200 point files\n", left);
  // Untrusted files: one truncated, one of another index, one of another config hash.
  fs::create_directories(dir + "/points");
  const std::string p7 = slurp(full + "/points/7.json");
  std::ofstream(dir + "/points/7.json") << p7.substr(0, p7.size() / 2);
  fs::copy_file(full + "/points/9.json", dir + "/points/8.json", fs::copy_options::overwrite_existing);
  json foreign = read_json(full + "/points/11.json");
  foreign["point"]["config_hash"] = "0123456789abcdef";
  std::ofstream(dir + "/points/11.json") << foreign.dump(2);
  // A trusted file is skipped: give point 0 a marker its recomputation would not have.
  json p0 = read_json(full + "/points/0.json");
  p0["resume_marker"] = true;
  std::ofstream(dir + "/points/0.json") << p0.dump(2) << "\n";
  const CliResult r = run_cli("table " + cfg + " -o " + dir + " --resume --quiet");
  EXPECT_LE(r.code, 1) << r.err;
  EXPECT_TRUE(read_json(dir + "/points/0.json").value("resume_marker", false)) << "a trusted point file was recomputed";
  for (int i : {7, 8, 11}) EXPECT_EQ(slurp(dir + "/points/" + std::to_string(i) + ".json"), slurp(full + "/points/" + std::to_string(i) + ".json")) << i;
  EXPECT_EQ(slurp(dir + "/table.csv"), slurp(full + "/table.csv"));
  const json rep = read_json(dir + "/report.json");
  EXPECT_GE(rep["table"]["resumed"].get<int>(), 1);
  EXPECT_EQ(rep["table"]["resumed"].get<int>() + rep["table"]["computed"].get<int>(), 200);
}

TEST(TableCli, BadInputExitsTwoBeforeAnyWork) {
  std::ifstream f(source_path("configs/vcm_paper.json"));
  ASSERT_TRUE(f.good());
  const json base = json::parse(f);
  struct Case {
    json table;
    std::string expect;
  };
  const std::vector<Case> cases = {
      {{{"axes", {{{"pointer", "/disturbances/7/frequency"}, {"values", {1, 2}}}}}}, "/table/axes/0/pointer"},
      {{{"axes", {{{"pointer", "/b0"}, {"values", json::array()}}}}}, "/table/axes/0/values"},
      {{{"axes", {{{"pointer", "/b0"}, {"linspace", {1, 2, 0}}}}}}, "/table/axes/0/linspace/2"},
      {{{"axes", {{{"pointer", "/disturbances/0/frequency"}, {"values", {200, 230}}}}}, {"mode", "margins"}},
       "/disturbances/0/max: table point 1 (/disturbances/0/frequency = 230)"},
  };
  for (const Case& c : cases) {
    json j = base;
    j["table"] = c.table;
    const std::string dir = temp_dir("bad_out");
    const CliResult r = run_cli("table " + write_temp_config("bad", j.dump()) + " -o " + dir);
    EXPECT_EQ(r.code, 2) << c.table.dump();
    EXPECT_NE(r.err.find(c.expect), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir + "/points/0.json")) << "work started: " << c.table.dump();
  }
  const std::string cfg = margins_table("bad_shard", 2, 1);
  for (const char* s : {"0/3", "4/3", "3", "x/3"}) {
    const CliResult r = run_cli("table " + cfg + " --shard " + s + " -o " + temp_dir("bad_shard_out"));
    EXPECT_EQ(r.code, 2) << s;
    EXPECT_NE(r.err.find("--shard"), std::string::npos) << r.err;
  }
  EXPECT_EQ(run_cli("table " + cfg + " --jobs 0 -o " + temp_dir("bad_jobs")).code, 2);
}

// A deliberately coarse tuned table: the first disturbance at 170 and 230 rad/s only.
// Each corner is tuned (and meets the spec there); the design interpolated to 200 rad/s
// is analysed here independently and must be what the tool reports for the cell.
// A config path holding "*/" (and an axis pointer cannot) must not end gain_table.h's
// comment early: the header still compiles as C.
TEST(TableCli, GainTableHeaderCompilesForAPathHoldingACommentEnd) {
  if (!have("cc")) GTEST_SKIP() << "no C compiler";
  json cfg = read_json(source_path("configs/vcm_paper.json"));
  cfg["table"] = {{"mode", "margins"},
                  {"axes", json::array({{{"pointer", "/b0"}, {"linspace", json::array({20151, 24629, 2})}}})}};
  const std::string dir = temp_dir("table_comment") + "/odd*/name";
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/vcm.json";
  std::ofstream(path) << cfg.dump();
  const std::string out = temp_dir("table_comment_out");
  const CliResult r = run_cli("table '" + path + "' -o '" + out + "' --quiet", out + "_run");
  ASSERT_LE(r.code, 1) << r.err;
  const std::string h = slurp(out + "/gain_table.h");
  ASSERT_NE(h.find("odd* /name"), std::string::npos) << h.substr(0, 300);
  const std::string cmd = "cc -std=c99 -Wall -Werror -fsyntax-only -x c '" + out + "/gain_table.h' > '" + out + "/cc.txt' 2>&1";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << slurp(out + "/cc.txt");
}

TEST(TableCli, MidpointValidationCatchesACoarseTable) {
  std::ifstream f(source_path("configs/vcm_tune.json"));
  ASSERT_TRUE(f.good()) << "configs/vcm_tune.json is missing";
  json c = json::parse(f);
  c["table"] = {{"axes",
                 {{{"pointer", "/disturbances/0/frequency"},
                   {"values", {170, 230}},
                   {"follow", {{{"pointer", "/disturbances/0/min"}, {"factor", 0.9}}, {{"pointer", "/disturbances/0/max"}, {"factor", 1.1}}}}}}}};
  const std::string dir = temp_dir("coarse");
  const CliResult r = run_cli("table " + write_temp_config("coarse", c.dump()) + " -o " + dir + " --jobs 2 --quiet");
  ASSERT_TRUE(r.code == 0 || r.code == 1) << r.err;
  const json a = read_json(dir + "/points/0.json"), b = read_json(dir + "/points/1.json");
  ASSERT_EQ(a["point"]["status"], "ok");
  ASSERT_EQ(b["point"]["status"], "ok");
  // The oracle: mean of the corner designs at the midpoint config (200 rad/s, 180..220).
  json mid = c;
  mid.erase("table");
  mid["disturbances"][0] = {{"frequency", 200.0}, {"min", 180.0}, {"max", 220.0}};
  const io::Config cfg = io::parse_config(mid.dump());
  io::DesignInput d;
  d.omega_o = 0.5 * (a["design"]["omega_o"].get<double>() + b["design"]["omega_o"].get<double>());
  for (int i = 0; i < 3; ++i) {
    d.zeta_n.push_back(0.5 * (a["design"]["zeta_n"][i].get<double>() + b["design"]["zeta_n"][i].get<double>()));
    d.zeta_d.push_back(0.5 * (a["design"]["zeta_d"][i].get<double>() + b["design"]["zeta_d"][i].get<double>()));
  }
  const ClosedLoop loop = cfg.closed_loop(d);
  const LoopAnalysis an = analyse(loop);
  const auto cs = evaluate_constraints(loop, an, *cfg.spec, cfg.resonance_frequencies());
  const bool violated = !an.poles.stable || !all_satisfied(cs);
  EXPECT_TRUE(violated) << "the coarse table's midpoint meets the spec: this case no longer tests the validation";
  const json t = read_json(dir + "/table.json");
  ASSERT_EQ(t["cells"].size(), 1u);
  const json& cell = t["cells"][0];
  EXPECT_EQ(cell["status"] == "ok", !violated);
  EXPECT_EQ(r.code == 1, violated);
  EXPECT_EQ(t["validation"]["violations"], violated ? json::array({0}) : json::array());
  ASSERT_EQ(cell["constraints"].size(), cs.size());
  double worst = 0.0;
  for (std::size_t k = 0; k < cs.size(); ++k) {
    EXPECT_EQ(cell["constraints"][k]["satisfied"].get<bool>(), cs[k].satisfied) << k;
    // Same design and config: the analysis agrees to rounding.
    EXPECT_TRUE(Close(cell["constraints"][k]["violation"].get<double>(), cs[k].violation, 1e-9, 1e-9)) << k;
    worst = std::max(worst, cs[k].violation);
  }
  EXPECT_TRUE(Close(t["validation"]["worst"]["constraint"]["violation"].get<double>(), worst, 1e-9, 1e-9));
  ASSERT_TRUE(an.margins.phase_margin_deg.has_value());
  EXPECT_TRUE(Close(cell["margins"]["phase_margin_deg"].get<double>(), *an.margins.phase_margin_deg, 1e-9));
}

}  // namespace
}  // namespace rgeso::test
