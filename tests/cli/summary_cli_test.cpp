// What people read after `rgeso-tune tune`: the status of the tuning run appears once on
// stdout and once in report.md (it used to be printed twice, "tuning optimal: optimal:
// ..."), for an optimal and for an infeasible run; and a first argument that names no
// subcommand is a config for `tune`.
#include <gtest/gtest.h>

#include <filesystem>

#include "cli/cli_util.h"

namespace rgeso::test {
namespace {

// Runs `tune` on a shipped config and checks the status words in stdout and report.md.
void expect_status_once(const std::string& config, const std::string& status, int code) {
  const std::string dir = temp_dir("summary_" + status);
  const CliResult r = run_cli("tune " + source_path(config) + " -o " + dir + "/out", dir);
  ASSERT_EQ(r.code, code) << r.err;
  const nlohmann::json report = read_json(dir + "/out/report.json");
  ASSERT_EQ(report["tuning"]["status"], status);
  // stdout: the line starts with the status, which appears nowhere else in that line.
  const std::string line = r.out.substr(0, r.out.find('\n'));
  const std::string prefix = "tuning " + status + ": ";
  EXPECT_EQ(line.rfind(prefix, 0), 0u) << line;
  EXPECT_EQ(line.find(status, prefix.size()), std::string::npos) << line;
  // report.md: "Status: **<status>**: <what the tuner says>", the status once in the line.
  const std::string md = slurp(dir + "/out/report.md");
  const std::size_t at = md.find("Status: **" + status + "**: ");
  ASSERT_NE(at, std::string::npos) << md;
  const std::string md_line = md.substr(at, md.find('\n', at) - at);
  EXPECT_EQ(md_line.find(status, std::string("Status: **" + status).size()), std::string::npos) << md_line;
  // The report key keeps the tuner's whole message.
  EXPECT_NE(report["tuning"]["message"].get<std::string>().find(line.substr(prefix.size())), std::string::npos);
}

TEST(SummaryCli, OptimalStatusIsPrintedOnce) { expect_status_once("configs/vcm_tune.json", "optimal", 0); }

TEST(SummaryCli, InfeasibleStatusIsPrintedOnce) { expect_status_once("configs/vcm_infeasible.json", "infeasible", 1); }

TEST(SummaryCli, EveryRegisteredSubcommandIsListedAndNotTakenForAConfig) {
  const CliResult help = run_cli("--help");
  ASSERT_EQ(help.code, 0) << help.err;
  for (const char* c : {"tune", "compare", "margins", "validate", "robust-check", "anf"}) {
    EXPECT_NE(help.out.find(std::string("  ") + c + " "), std::string::npos) << c << "\n" << help.out;
    // A registered name is the subcommand, not a config path for `tune`: without its
    // config it is a usage error naming the missing positional.
    const CliResult r = run_cli(c);
    EXPECT_EQ(r.code, 2) << c;
    EXPECT_NE(r.err.find("config"), std::string::npos) << c << ": " << r.err;
  }
}

}  // namespace
}  // namespace rgeso::test
