// The output directory is written as a whole (docs/report.md, "Output directory"): a
// manifest that matches the files, no file of an earlier run left behind, a failed run
// that leaves FAILED instead of a stale report, a signal or a kill between the steps of
// the swap that leaves the previous output or nothing, and concurrent runs that never mix.
// The steps are reached through the test hooks of apps/rgeso-tune/output_dir.cpp.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include "cli/cli_util.h"

namespace rgeso::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const std::string kPaper = source_path("configs/vcm_paper.json");
const std::string kGeso = source_path("configs/vcm_geso4.json");

// Every file of `dir` with its contents.
std::map<std::string, std::string> contents(const fs::path& dir) {
  std::map<std::string, std::string> m;
  for (const auto& e : fs::directory_iterator(dir)) m[e.path().filename().string()] = slurp(e.path().string());
  return m;
}

// Entries of dir's parent that are temporaries of `dir` (".<name>.tmp-*", ".<name>.old-*").
std::vector<std::string> temporaries(const fs::path& dir) {
  std::vector<std::string> t;
  for (const auto& e : fs::directory_iterator(dir.parent_path())) {
    const std::string f = e.path().filename().string();
    if (f.rfind("." + dir.filename().string() + ".", 0) == 0) t.push_back(f);
  }
  return t;
}

// The SHA-256 of a file by coreutils' sha256sum: an oracle independent of the tool.
std::string sha256sum(const std::string& path) {
  const fs::path out = scratch("sha") / "sum.txt";
  const std::string cmd = "sha256sum '" + path + "' > '" + out.string() + "'";
  EXPECT_EQ(std::system(cmd.c_str()), 0);
  return slurp(out.string()).substr(0, 64);
}

// The directory is one run's complete output: files.json lists exactly the other files,
// and report.json is the run of the manifest's command on the manifest's config.
json expect_complete_set(const fs::path& dir) {
  const json m = read_json((dir / "files.json").string());
  std::set<std::string> listed, present;
  for (const auto& f : m.at("files")) listed.insert(f.get<std::string>());
  for (const auto& [f, text] : contents(dir))
    if (f != "files.json") present.insert(f);
  EXPECT_EQ(listed, present) << dir;
  EXPECT_EQ(m.at("status"), "complete");
  const json r = read_json((dir / "report.json").string());
  EXPECT_EQ(r.at("command"), m.at("command"));
  EXPECT_EQ(r.at("config"), m.at("config"));
  EXPECT_EQ(m.at("config_sha256"), sha256sum(m.at("config").get<std::string>()));
  EXPECT_EQ(m.at("tool"), r.at("tool"));
  return m;
}

// run_cli with one environment variable set for the child.
CliResult run_with_env(const char* name, const char* value, const std::string& args) {
  ::setenv(name, value, 1);
  const CliResult r = run_cli(args);
  ::unsetenv(name);
  return r;
}

TEST(OutputDir, ManifestListsExactlyTheFilesWritten) {
  const fs::path dir = fs::path(temp_dir("manifest")) / "out";
  const CliResult r = run_cli("margins " + kGeso + " -o " + dir.string() + " --quiet");
  ASSERT_EQ(r.code, 0) << r.err;
  const json m = expect_complete_set(dir);
  EXPECT_EQ(m.at("command"), "margins");
  EXPECT_EQ(m.at("tool").at("version"), RGESO_VERSION_STRING);
  EXPECT_TRUE(temporaries(dir).empty());
}

TEST(OutputDir, ANewRunLeavesNoFileOfAnEarlierOne) {
  const fs::path dir = fs::path(temp_dir("stale_files")) / "out";
  CliResult r = run_cli("robust-check " + kPaper + " -o " + dir.string() + " --quiet");
  ASSERT_EQ(r.code, 0) << r.err;
  ASSERT_TRUE(fs::exists(dir / "value_sets.svg"));
  r = run_cli("margins " + kGeso + " -o " + dir.string() + " --quiet");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_FALSE(fs::exists(dir / "value_sets.svg"));
  EXPECT_FALSE(fs::exists(dir / "value_sets.csv"));
  expect_complete_set(dir);
}

TEST(OutputDir, AFailedRunReplacesTheReportByFailed) {
  const fs::path root = temp_dir("failed");
  const fs::path dir = root / "out";
  ASSERT_EQ(run_cli("margins " + kGeso + " -o " + dir.string() + " --quiet").code, 0);
  json bad = read_json(kGeso);
  bad["b0"] = 0;
  const std::string cfg = write_temp_config("failed_b0", bad.dump());
  const CliResult r = run_cli("margins " + cfg + " -o " + dir.string() + " --quiet");
  ASSERT_EQ(r.code, 2) << r.err;
  EXPECT_EQ(contents(dir).size(), 2u);  // FAILED and files.json only: no stale report
  const std::string failed = slurp((dir / "FAILED").string());
  EXPECT_EQ(failed, "rgeso-tune margins failed (exit 2): config error at /b0: must be non-zero\n");
  const json m = read_json((dir / "files.json").string());
  EXPECT_EQ(m.at("status"), "failed");
  EXPECT_EQ(m.at("exit_code"), 2);
  EXPECT_EQ(m.at("files"), json::array({"FAILED"}));
  EXPECT_EQ(m.at("config_sha256"), sha256sum(cfg));
  // The next successful run replaces the marker.
  ASSERT_EQ(run_cli("margins " + kGeso + " -o " + dir.string() + " --quiet").code, 0);
  EXPECT_FALSE(fs::exists(dir / "FAILED"));
  expect_complete_set(dir);
  // A failure into a directory that does not exist creates nothing.
  const fs::path absent = root / "absent";
  EXPECT_EQ(run_cli("margins " + cfg + " -o " + absent.string() + " --quiet").code, 2);
  EXPECT_FALSE(fs::exists(absent));
}

TEST(OutputDir, ADirectoryWithOtherFilesIsRefused) {
  const fs::path dir = fs::path(temp_dir("foreign")) / "mine";
  fs::create_directories(dir / "sub");
  std::ofstream(dir / "notes.txt") << "keep me\n";
  const CliResult r = run_cli("margins " + kPaper + " -o " + dir.string() + " --quiet");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, "rgeso-tune: output directory '" + dir.string() +
                       "' holds files rgeso-tune did not write (no files.json): give a new or empty directory\n");
  EXPECT_EQ(slurp((dir / "notes.txt").string()), "keep me\n");
  EXPECT_FALSE(fs::exists(dir / "report.json"));
  EXPECT_FALSE(fs::exists(dir / "FAILED"));
}

TEST(OutputDir, ASignalBeforeTheSwapKeepsThePreviousOutput) {
  const fs::path dir = fs::path(temp_dir("term_before_swap")) / "out";
  ASSERT_EQ(run_cli("robust-check " + kPaper + " -o " + dir.string() + " --quiet").code, 0);
  const auto before = contents(dir);
  for (const char* step : {"written=term", "locked=term"}) {
    const CliResult r = run_with_env("RGESO_TEST_HOOK", step, "margins " + kGeso + " -o " + dir.string() + " --quiet");
    EXPECT_EQ(r.code, 143) << step << ": " << r.err;
    EXPECT_EQ(contents(dir), before) << step;
    EXPECT_TRUE(temporaries(dir).empty()) << step;
  }
}

// A running `tune` stopped by SIGTERM or SIGINT: exit 143 / 130, the previous output
// untouched, no temporary left. The signal comes 0.1 s after the start: vcm_tune.json's
// tune takes about 0.8 s on an idle machine, so a later signal can miss it (a signal
// that arrives before the handler is installed ends the process with the same status).
// The script runs in bash with job control (set -m): a shell without it starts a
// background command with SIGINT ignored, and an INT that came before the handler was
// then lost (the run went on and exited 0: the sanitizer build's start-up takes longer
// than 0.1 s).
TEST(OutputDir, ASignalDuringTuneKeepsThePreviousOutput) {
  const fs::path root = temp_dir("signal_tune");
  const fs::path dir = root / "out";
  ASSERT_EQ(run_cli("margins " + kGeso + " -o " + dir.string() + " --quiet").code, 0);
  const auto before = contents(dir);
  const std::string cli = std::string("'") + RGESO_CLI + "'";
  for (const auto& [sig, code] : {std::pair{"TERM", 143}, std::pair{"INT", 130}}) {
    const fs::path script = root / "signal.sh";
    {
      std::ofstream out(script);
      out << "set -m\ncd '" << root.string() << "'\n"
          << cli << " tune " << source_path("configs/vcm_tune.json") << " -o out --quiet &\n"
          << "pid=$!\nsleep 0.1\nkill -" << sig << " $pid\nwait $pid\necho $? > rc\n";
    }
    ASSERT_EQ(std::system(("bash '" + script.string() + "' 2> /dev/null").c_str()), 0);
    EXPECT_EQ(slurp((root / "rc").string()), std::to_string(code) + "\n") << sig;
    EXPECT_EQ(contents(dir), before) << sig;
    EXPECT_TRUE(temporaries(dir).empty()) << sig;
  }
}

TEST(OutputDir, AKillDuringTheSwapLeavesTheOldSetOrNothing) {
  const fs::path dir = fs::path(temp_dir("kill_swap")) / "out";
  ASSERT_EQ(run_cli("robust-check " + kPaper + " -o " + dir.string() + " --quiet").code, 0);
  const auto before = contents(dir);
  // SIGKILL once the new set is written (the exchange not begun): the old set, whole.
  CliResult r = run_with_env("RGESO_TEST_HOOK", "locked=kill", "margins " + kGeso + " -o " + dir.string() + " --quiet");
  EXPECT_EQ(r.code, 128 + 9) << r.err;  // as the shell reports a SIGKILL
  EXPECT_EQ(contents(dir), before);
  EXPECT_EQ(temporaries(dir).size(), 1u);  // the dead run's temporary directory
  // Between the two renames of the fallback swap: no directory at all, never a mix.
  ::setenv("RGESO_TEST_NO_EXCHANGE", "1", 1);
  r = run_with_env("RGESO_TEST_HOOK", "between-renames=kill", "margins " + kGeso + " -o " + dir.string() + " --quiet");
  ::unsetenv("RGESO_TEST_NO_EXCHANGE");
  EXPECT_EQ(r.code, 128 + 9) << r.err;
  EXPECT_FALSE(fs::exists(dir));
  // The next run writes a whole set and removes the dead runs' temporaries.
  r = run_cli("margins " + kGeso + " -o " + dir.string() + " --quiet");
  EXPECT_EQ(r.code, 0) << r.err;
  expect_complete_set(dir);
  EXPECT_TRUE(temporaries(dir).empty());
  // The two-rename swap on its own gives the same whole set.
  ::setenv("RGESO_TEST_NO_EXCHANGE", "1", 1);
  r = run_cli("robust-check " + kPaper + " -o " + dir.string() + " --quiet");
  ::unsetenv("RGESO_TEST_NO_EXCHANGE");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(expect_complete_set(dir).at("command"), "robust-check");
}

TEST(OutputDir, ConcurrentRunsIntoOneDirectoryNeverMix) {
  // Two runs with different file sets, each holding the lock for a second before its
  // swap, so that the second waits for the first: the result is one run's whole set.
  const fs::path root = temp_dir("concurrent");
  const fs::path dir = root / "out";
  const std::string cli = std::string("'") + RGESO_CLI + "'";
  const std::string cmd = "cd '" + root.string() + "'; (RGESO_TEST_HOOK=locked=sleep " + cli + " robust-check " + kPaper +
                          " -o out --quiet; echo $? > a.rc) & (RGESO_TEST_HOOK=locked=sleep " + cli + " margins " + kGeso +
                          " -o out --quiet; echo $? > b.rc) & wait";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  EXPECT_EQ(slurp((root / "a.rc").string()), "0\n");
  EXPECT_EQ(slurp((root / "b.rc").string()), "0\n");  // vcm_geso4 meets its spec
  const json m = expect_complete_set(dir);
  EXPECT_TRUE(m.at("command") == "robust-check" || m.at("command") == "margins") << m;
  EXPECT_TRUE(temporaries(dir).empty());
}

}  // namespace
}  // namespace rgeso::test
