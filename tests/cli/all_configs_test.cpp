// Every config under configs/ runs through the CLI and its report is checked: the
// command is chosen from the config's content (dob section -> dob, simulation section -> simulate,
// anf section -> anf, design -> margins,
// otherwise tune), the exit code must be a verdict (0 or 1, never 2 or 3), and the
// report must carry the required keys of docs/report.md for that command.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "cli/cli_util.h"

namespace rgeso::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

TEST(AllConfigs, EachShippedConfigRunsAndReports) {
  int count = 0;
  for (const auto& entry : fs::directory_iterator(source_path("configs"))) {
    if (entry.path().extension() != ".json") continue;
    ++count;
    std::ifstream f(entry.path());
    const json cfg = json::parse(f);
    const std::string command =
        cfg.contains("dob") && !cfg.contains("b0") ? "dob"
        : cfg.contains("simulation") ? "simulate"
        : cfg.contains("anf")        ? "anf"
                                     : (cfg.contains("design") ? "margins" : "tune");
    const std::string out = temp_dir("all_" + entry.path().stem().string());
    const CliResult v = run_cli("validate " + entry.path().string() + " --quiet");
    EXPECT_EQ(v.code, 0) << entry.path() << ": " << v.err;
    const CliResult r = run_cli(command + " " + entry.path().string() + " -o " + out + " --quiet");
    EXPECT_TRUE(r.code == 0 || r.code == 1) << entry.path() << " exit " << r.code << ": " << r.err;
    ASSERT_TRUE(fs::exists(out + "/report.json")) << entry.path();
    const json rep = read_json(out + "/report.json");
    EXPECT_EQ(rep["tool"]["name"], "rgeso-tune") << entry.path();
    EXPECT_EQ(rep["command"], command) << entry.path();
    EXPECT_EQ(rep["config"], entry.path().string()) << entry.path();
    if (command == "anf" || command == "dob" || command == "simulate") {
      EXPECT_TRUE(rep.contains(command == "simulate" ? "simulation" : command)) << entry.path();
    } else {
      for (const char* key : {"design", "closed_loop", "margins", "constraints"}) EXPECT_TRUE(rep.contains(key)) << entry.path() << " " << key;
      // Exit 0 exactly when every requirement holds.
      const bool ok = rep["closed_loop"]["stable"].get<bool>() && rep.value("spec_met", true) &&
                      (!rep.contains("robust") || rep["robust"]["verdict"] == "robustly_stable");
      EXPECT_EQ(r.code == 0, ok) << entry.path();
    }
  }
  EXPECT_GE(count, 9);
}

}  // namespace
}  // namespace rgeso::test
