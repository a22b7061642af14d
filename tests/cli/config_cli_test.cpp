// `rgeso-tune schema`, and the one error convention as the user sees it: a value set by
// a flag is named by the flag, once, with the number as given.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli_util.h"

namespace rgeso::test {
namespace {

using json = nlohmann::json;

TEST(ConfigCli, SchemaIsPrintedAsJson) {
  const CliResult r = run_cli("schema");
  ASSERT_EQ(r.code, 0) << r.err;
  const json s = json::parse(r.out);  // stdout is the schema and nothing else
  EXPECT_EQ(s.at("$schema"), "https://json-schema.org/draft/2020-12/schema");
  EXPECT_EQ(s.at("type"), "object");
  const json& c = s.at("oneOf").at(0);  // the RGESO config; [1] is the dob config (docs/config.md)
  for (const char* k : {"plant", "controller", "observer", "disturbances", "spec", "design", "robust", "tuning", "anf"})
    EXPECT_TRUE(c.at("properties").contains(k)) << k;
  EXPECT_EQ(c["properties"]["anf"]["properties"]["methods"]["items"]["enum"], json::array({"rlm", "sgn", "cascaded_rpe"}));
}

TEST(ConfigCli, FlagValuesAreNamedByTheFlag) {
  const std::string cfg = source_path("configs/vcm_paper.json");
  struct Case {
    const char* flags;
    const char* line;
  } cases[] = {
      {"--perturb 1.5", "rgeso-tune: invalid option --perturb: must be in [0, 1), got 1.5\n"},
      {"--variation 1.5", "rgeso-tune: invalid option --variation: must be in [0, 1), got 1.5\n"},
      {"--perturb 0.5 --samples -3", "rgeso-tune: invalid option --samples: must be in [0, 10000000], got -3\n"},
      {"--seed 4", "rgeso-tune: invalid option --seed: --samples and --seed need --perturb F\n"},
  };
  for (const Case& c : cases) {
    const std::string out = temp_dir("flag");
    const CliResult r = run_cli("robust-check " + cfg + " " + c.flags + " -o " + out);
    EXPECT_EQ(r.code, 2) << c.flags << ": " << r.err;
    EXPECT_EQ(r.err, c.line) << c.flags;
    EXPECT_FALSE(std::filesystem::exists(out + "/report.json")) << c.flags;
  }
}

}  // namespace
}  // namespace rgeso::test
