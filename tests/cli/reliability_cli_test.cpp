// The reproductions of issue 27 as a user meets them: each ends in exit 0, 1 or 2 with
// one line on stderr (`rgeso-tune: ...`) naming the key and the rule, and no output
// directory where the input was refused.
#include <gtest/gtest.h>

#include <complex>
#include <filesystem>

#include "cli/cli_util.h"

namespace rgeso::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

json anf_config() { return read_json(source_path("configs/vcm_anf.json")); }

// `rgeso-tune COMMAND` on `config` into a fresh output directory; refused input leaves none.
CliResult run_on(const std::string& command, const json& config, const std::string& name, const std::string& flags = "") {
  const std::string cfg = write_temp_config(name, config.dump());
  return run_cli(command + " " + cfg + " -o " + temp_dir("out_" + name) + "/out " + flags);
}
void expect_refused(const std::string& command, const json& config, const std::string& name, const std::string& needle,
                    const std::string& flags = "") {
  const CliResult r = run_on(command, config, name, flags);
  expect_one_line_exit_2(r, needle);
  EXPECT_FALSE(fs::exists(temp_dir("out_" + name) + "/out"));
}

TEST(Reliability, FortyThousandAnfThreadsAreRefusedByTheirRange) {
  // Issue 27, defect 1: SIGABRT after 5 s and 277 MB.
  json c = anf_config();
  c["anf"]["threads"] = 40000;
  c["anf"]["runs"] = 10;
  c["anf"]["tracking"] = {{"enabled", false}};
  expect_refused("anf", c, "threads", "config error at /anf/threads: must be in [0, 1024], got 40000");
  c["anf"]["threads"] = 1024;  // the top of the range runs (two runs of 200 samples)
  c["anf"]["runs"] = 2;
  c["anf"]["samples"] = 200;
  c["anf"]["trace"] = {{"enabled", false}};
  const CliResult r = run_on("anf", c, "threads_max", "--quiet");
  EXPECT_TRUE(r.code == 0 || r.code == 1) << r.err;
  EXPECT_EQ(r.err, "");
}

TEST(Reliability, AnfCampaignsHaveAWorkBudget) {
  // Issue 27, defect 3: 1 000 000 runs allocated 2.26 GB at once and ran for hours; 1e12
  // samples with tracking.rates [0] ended in exit 3 bad_alloc; with tracking disabled
  // the rejection of samples named /anf/tracking/rates.
  json c = anf_config();
  c["anf"]["runs"] = 1000000;
  expect_refused("anf", c, "runs", "config error at /anf/runs: 36 cases x 1000000 runs + 3 traces = 36000003 runs");
  expect_refused("validate", c, "runs_validate", "config error at /anf/runs:");
  c = anf_config();
  c["anf"]["samples"] = 1000000000000LL;  // 1e12
  c["anf"]["tracking"]["rates"] = {0};
  expect_refused("anf", c, "samples", "config error at /anf/samples: (27 cases x 100 runs + 3 traces) x 1000000000000 samples");
  c["anf"]["tracking"] = {{"enabled", false}};
  expect_refused("anf", c, "samples_untracked", "config error at /anf/samples: (18 cases x 100 runs + 3 traces)");
}

TEST(Reliability, AnAttosecondSampleTimeWritesSmallTraces) {
  // Issue 27, defect 3: anf.sample_time 1e-18 wrote three SVGs of 177 MB (x ticks every
  // 2e-15 s up to 1e-9 s) although trace.points is 1000.
  json c = anf_config();
  c["anf"]["sample_time"] = 1e-18;
  c["anf"]["runs"] = 2;
  c["anf"]["samples"] = 3000;
  c["anf"]["tracking"] = {{"enabled", false}};
  const std::string out = temp_dir("out_attosecond") + "/out";
  const CliResult r = run_cli("anf " + write_temp_config("attosecond", c.dump()) + " -o " + out + " --quiet");
  ASSERT_TRUE(r.code == 0 || r.code == 1) << r.err;
  std::size_t svgs = 0;
  for (const auto& f : fs::directory_iterator(out)) {
    if (f.path().extension() != ".svg") continue;
    ++svgs;
    EXPECT_LT(fs::file_size(f.path()), 200000u) << f.path();
    // Each polyline (3 estimates, 3 truths) holds at most trace.points = 1000 points.
    const std::string svg = slurp(f.path().string());
    for (std::size_t at = svg.find("points='"); at != std::string::npos; at = svg.find("points='", at + 1)) {
      const std::size_t end = svg.find('\'', at + 8);
      EXPECT_LE(std::count(svg.begin() + static_cast<long>(at), svg.begin() + static_cast<long>(end), ','), 1000) << f.path();
    }
  }
  EXPECT_EQ(svgs, 3u);
}

TEST(Reliability, TablesAndDobSimulationsHaveAWorkBudget) {
  // Issue 27, defect 3 (budgets of the other commands): a grid of 1000 x 1000 points, and
  // a DOB simulation recording 1.2e6 steps (dob_traces.csv: one row per step and method).
  json t = read_json(source_path("configs/vcm_table.json"));
  t["table"]["axes"][0]["linspace"] = {180, 220, 1000};
  t["table"]["axes"][1]["linspace"] = {20151, 24629, 1000};
  expect_refused("table", t, "grid",
                 "config error at /table/axes/1: the grid has 1000000 points up to this axis (the product of the axes' "
                 "sizes), more than the budget of 100000 points");
  json d = read_json(source_path("configs/dc_motor_dob.json"));
  d["dob"]["simulation"]["record_every"] = 1;  // 120 001 recorded steps of 1e-5 s over 1.2 s
  expect_refused("dob", d, "record", "invalid input at /dob/simulation/record_every: keeps 120001 of the 120000 steps, "
                                      "more than the budget of 100000 recorded steps of a run");
  EXPECT_NE(run_on("dob", d, "record_msg").err.find("needs at least 2"), std::string::npos);
}

TEST(Reliability, KeysOfEmptyObjectsAreJudgedInOnePass) {
  // Issue 27, defect 2: one key of 99 999 empty objects took 10 s, 20 keys over 2 minutes.
  std::string objects = "[";
  for (int i = 0; i < 99999; ++i) objects += i ? ",{}" : "{}";
  objects += "]";
  std::string text = slurp(source_path("configs/vcm_paper.json"));
  const std::size_t close = text.rfind('}');
  std::string one = text, twenty = text;
  one.insert(close, ",\"x\":" + objects);
  std::string keys;
  for (int k = 0; k < 20; ++k) keys += ",\"x" + std::to_string(k) + "\":" + objects;
  twenty.insert(close, keys);
  expect_one_line_exit_2(run_cli("validate " + write_temp_config("objects_1", one)), "config error at /x: unknown key");
  expect_one_line_exit_2(run_cli("validate " + write_temp_config("objects_20", twenty)),
                         "values in all (the limit of a config)");
}

TEST(Reliability, CommandLineErrorsAreOneLineWithThePrefix) {
  // Issue 27, defect 7: CLI11's "Could not convert: --samples = 99999999999" came as two
  // lines without the prefix.
  const std::string paper = source_path("configs/vcm_paper.json");
  const std::string dir = temp_dir("flags");
  const std::string out = " -o " + dir + "/out";
  expect_one_line_exit_2(run_cli("robust-check " + paper + out + " --perturb 0.1 --samples 99999999999"),
                         "rgeso-tune: command line: Could not convert: --samples = 99999999999");
  expect_one_line_exit_2(run_cli("margins " + paper + out + " --frobnicate"), "rgeso-tune: command line: ");
  expect_one_line_exit_2(run_cli("margins"), "rgeso-tune: command line: ");
  expect_one_line_exit_2(run_cli("frobnicate.json --fs"), "rgeso-tune: command line: ");
  EXPECT_FALSE(fs::exists(dir + "/out"));
}

TEST(Reliability, CompareRefusesALimitNoGesoReaches) {
  // Issue 27, defect 5: compare ended in exit 3 on a spec asking -4946 dB.
  json c = read_json(source_path("configs/vcm_paper.json"));
  c["spec"]["attenuation_db"] = -4946;
  expect_refused("compare", c, "unreachable",
                 "invalid input at /spec/attenuation_db: compare designs each GESO by (66) for the limit S = -4946 dB");
}

TEST(Reliability, ABsfDesignTheSylvesterSolveCannotSeparateIsBadInput) {
  // Issue 27, defect 5: validate ended in exit 3 "Sylvester matrix singular" on a bsf
  // section whose plant 22390 (s + 21.03/22390) over a quartic is sampled at 10 kHz: the
  // slow pole at -2 x 21.03/22390 rad/s, the zero and the pole at -0.1 crowd at z = 1.
  // den = (s^2 + 131.5 s + 84.9)(s + 2 x 21.03/22390)(s + 0.1).
  json c = read_json(source_path("configs/vcm_bsf.json"));
  c["plant"] = {{"num", {22390, 21.03}},
                {"den", {1.0, 131.60187851719516, 98.29721286288523, 8.67418861098705, 0.01594861098704779}}};
  c["relative_order"] = 3;
  c["controller"] = {{"bandwidth", 100}};
  c["observer"] = {{"type", "rgeso"}, {"plant_states", 2}, {"disturbance_states", 1}};
  c["bsf"]["sampling_frequency_hz"] = 10000;
  expect_refused("bsf", c, "sylvester", "config error at /plant/num: Bezout equation: the Sylvester matrix (9 x 9) is singular");
  const CliResult v = run_on("validate", c, "sylvester_validate");
  EXPECT_EQ(v.code, 0) << v.err;  // valid for other commands; bsf's reason is listed
  EXPECT_NE(v.out.find("bsf: /plant/num: Bezout equation"), std::string::npos) << v.out;
}

TEST(Reliability, AConfigPathOutsideUtf8IsWrittenEscaped) {
  // Issue 27, defect 4: margins on a copy of vcm_paper.json named with the bytes \xff\xfe
  // (or a Latin-1 name) computed, then ended in exit 3 "[json.exception.type_error.316]
  // invalid UTF-8 byte" writing the path into report.json. The oracle of the exit code
  // and of validate's verdict: the same config under an ASCII name.
  const std::string plain = source_path("configs/vcm_paper.json");
  const CliResult margins_plain = run_cli("margins " + plain + " -o " + temp_dir("utf8_plain") + "/out --quiet");
  const CliResult validate_plain = run_cli("validate " + plain + " --json");
  ASSERT_TRUE(margins_plain.code == 0 || margins_plain.code == 1) << margins_plain.err;
  ASSERT_EQ(validate_plain.code, 0) << validate_plain.err;
  const json commands = json::parse(validate_plain.out)["commands"];
  int n = 0;
  for (const auto& [name, shown] : {std::pair<std::string, std::string>{"p\xff\xfe.json", "p\\xff\\xfe.json"},
                                    {"caf\xe9.json", "caf\\xe9.json"}}) {
    const std::string dir = temp_dir("utf8_" + std::to_string(n++));
    const std::string cfg = dir + "/" + name;
    fs::copy_file(plain, cfg);
    const std::string out = dir + "/out";
    const CliResult m = run_cli("margins '" + cfg + "' -o " + out + " --quiet", dir + "/run");
    EXPECT_EQ(m.code, margins_plain.code) << m.err;
    EXPECT_EQ(m.err, "");
    EXPECT_EQ(read_json(out + "/report.json")["config"], dir + "/" + shown);
    const json manifest = read_json(out + "/files.json");
    EXPECT_EQ(manifest["config"], dir + "/" + shown);
    EXPECT_EQ(manifest["status"], "complete");
    const CliResult v = run_cli("validate '" + cfg + "' --json", dir + "/run");
    EXPECT_EQ(v.code, 0) << v.err;
    const json vj = json::parse(v.out);
    EXPECT_EQ(vj["config"], dir + "/" + shown);
    EXPECT_EQ(vj["commands"], commands);
    EXPECT_EQ(run_cli("validate '" + cfg + "'", dir + "/run").code, 0);
    // A missing file of such a name: one line, the bytes escaped; the output directory of
    // the run before is marked failed by a manifest that parses.
    const CliResult missing = run_cli("margins '" + cfg + ".gone' -o " + out, dir + "/run");
    expect_one_line_exit_2(missing, "cannot read config file '" + dir + "/" + shown + ".gone'");
    const json failed = read_json(out + "/files.json");
    EXPECT_EQ(failed["status"], "failed");
    EXPECT_EQ(failed["config"], dir + "/" + shown + ".gone");
    EXPECT_NE(failed["error"].get<std::string>().find(shown), std::string::npos) << failed.dump();
  }
}

TEST(Reliability, EmptyListsAndSchedulesAndTablePointersAreJudgedByEveryCommand) {
  // Issue 27, defect 6: accepted although invalid. An empty per-disturbance list read as
  // the key's absence (the schema says minItems 1); a schedule with times and no
  // frequencies, and a follow pointer that is an array, were refused by simulate and
  // table only, while every other command (and validate) accepted the config.
  json c = read_json(source_path("configs/vcm_paper.json"));
  for (const char* key : {"attenuation_db", "band_db", "band_fraction"}) {
    json e = c;
    e["spec"][key] = json::array();
    const std::string rule = "config error at /spec/" + std::string(key) + ": must not be empty (one number, or one per disturbance)";
    expect_refused("margins", e, std::string("empty_") + key, rule);
    expect_refused("validate", e, std::string("empty_validate_") + key, rule);
  }
  json s = read_json(source_path("configs/vcm_simulate.json"));
  ASSERT_FALSE(s["simulation"]["disturbances"][1]["times"].empty());
  s["simulation"]["disturbances"][1]["frequencies"] = json::array();
  const std::string schedule = "config error at /simulation/disturbances/1/frequencies: one frequency per schedule time (3), got 0";
  expect_refused("simulate", s, "schedule", schedule);
  expect_refused("margins", s, "schedule_margins", schedule);
  expect_refused("validate", s, "schedule_validate", schedule);
  json t = read_json(source_path("configs/vcm_table.json"));
  ASSERT_FALSE(t["table"]["axes"][0]["follow"].empty());
  t["table"]["axes"][0]["follow"][0]["pointer"] = json::array();
  const std::string pointer = "config error at /table/axes/0/follow/0/pointer: must be a string, got array";
  expect_refused("table", t, "follow", pointer);
  expect_refused("margins", t, "follow_margins", pointer);
  expect_refused("validate", t, "follow_validate", pointer);
}

// 22390 / (s + 51.876) with relative_order 6, y measured, n_o = 6 and m = 8 (the shipped
// design, every controller pole at -1000): the closed loop has a pole near -1e18 rad/s
// beside poles of 1e2 rad/s, which no pole certificate can bridge (once exit 3, "pole
// not certified"); outside the supported range of closed-loop poles (docs/config.md),
// so every command refuses it at /relative_order with the rule.
TEST(Reliability, ClosedLoopPolesDecadesBeyondTheRestAreBadInput) {
  json c = read_json(source_path("configs/vcm_paper.json"));
  c["plant"] = {{"num", {22390}}, {"den", {1, 51.876}}};
  c["relative_order"] = 6;
  c["measured_derivatives"] = 1;
  c["observer"] = {{"type", "rgeso"}, {"plant_states", 6}, {"disturbance_states", 8}};
  c["controller"] = {{"bandwidth", 1000}};
  const std::string needle =
      "config error at /relative_order: is 6, above the plant's relative degree 1: the closed loop of the design has "
      "a pole of magnitude at least ";
  for (const char* command : {"margins", "robust-check", "compare", "validate"})
    expect_refused(command, c, std::string("fast_pole_") + (command[0] == 'r' ? "robust" : command), needle);
  // y, y' of the VCM with n = 4, n_o = 2, m = 6: the same rule at about 7e9 rad/s.
  json v = read_json(source_path("configs/vcm_paper.json"));
  v["relative_order"] = 4;
  v["observer"] = {{"type", "rgeso"}, {"plant_states", 2}, {"disturbance_states", 6}};
  v["controller"] = {{"bandwidth", 1000}};
  expect_refused("margins", v, "fast_pole_vcm", "config error at /relative_order: is 4, above the plant's relative degree 2");
  // The VCM measuring y only with n = n_o = m = 7: closed-loop poles below 1e9 rad/s, but
  // the controller's roots near 1e18 rad/s, where L(jw) leaves double's range (exit 3
  // "frequency response is not finite" before): refused by the controller's own limit.
  json w = read_json(source_path("configs/vcm_paper.json"));
  w["relative_order"] = 7;
  w["measured_derivatives"] = 1;
  w["observer"] = {{"type", "rgeso"}, {"plant_states", 7}, {"disturbance_states", 7}};
  w["controller"] = {{"bandwidth", 10}};
  expect_refused("margins", w, "fast_controller_root",
                 "config error at /relative_order: is 7, above the plant's relative degree 2: the controller of the design "
                 "has a pole or zero of magnitude at least ");
}

// The last exit 3 of the relative-order sweeps: the VCM measuring y, y' with a model of
// relative order 3 (plant_states 1, disturbance_states 6, controller.bandwidth 10) splits
// the controller's triple pole at -10 by 4e-4, which only the extended-precision
// inclusion disks certify (docs/margins.md). margins answers (exit 0 or 1) with every
// pole certified to 1e-6. (robust-check on it still meets a member whose cluster is
// tighter, 2e-4: exit 3, noted on issue 27.)
TEST(Reliability, ATightlySplitTriplePoleIsCertified) {
  json c = read_json(source_path("configs/vcm_paper.json"));
  c["relative_order"] = 3;
  c["observer"] = {{"type", "rgeso"}, {"plant_states", 1}, {"disturbance_states", 6}};
  c["controller"] = {{"bandwidth", 10}};
  const CliResult r = run_on("margins", c, "split_triple", "--quiet");
  ASSERT_TRUE(r.code == 0 || r.code == 1) << r.err;
  const json rep = read_json((scratch_root() / "out_split_triple" / "out" / "report.json").string());
  EXPECT_LE(rep["closed_loop"]["pole_cross_check"].get<double>(), 1e-6);
  int near_ten = 0;
  for (const json& p : rep["closed_loop"]["poles"])
    if (std::abs(std::complex<double>(p[0].get<double>(), p[1].get<double>()) + 10.0) < 0.01) ++near_ten;
  EXPECT_EQ(near_ten, 3);
}

}  // namespace
}  // namespace rgeso::test
