// One input of the fuzz target (issues 16 and 27): a config text run through every
// stage its sections allow, on the library's own entry points (io/commands.h, shared by
// the CLI and the Python module), each on a budget that keeps one input well under a
// second. The libFuzzer target (config_fuzzer.cpp) and the corpus replay
// (fuzz_replay.cpp, a ctest of every build) both call run_input.
//
// A stage's outcome is an answer, bad input (io::ConfigError, InvalidArgument) or a
// numerical failure (NumericalError: a defect when the input is valid, exit 3 in the
// CLI, but not a memory error); any other exception leaves run_input, so the fuzzer
// reports it as a crash and the replay fails.
#pragma once

#include <array>
#include <string>

namespace rgeso::fuzz {

// The stages, in the order run_input runs them.
enum class Stage {
  config,     // parse_config: the text's limits, the supported ranges, every section present
  margins,    // the margins command's analysis of the design, with the spec's constraints
  robust,     // the robust check of an RGESO design with disturbances (tight budget)
  bsf,        // the bsf command: a full config's bsf section or a bsf-only config
  dob,        // the dob command: a dob config (plant.state_space, dob)
  exporting,  // the export command's run without files: an implementation section with a rate
  tune,       // the tune command (continuous, or on the sampled loop with a rate) on a tight budget
};
inline constexpr int kStages = 7;
const char* to_string(Stage s);

enum class Outcome { not_run,
                     answer,
                     bad_input,
                     numerical_failure };
const char* to_string(Outcome o);

using Outcomes = std::array<Outcome, kStages>;  // indexed by Stage

// Runs `text` through every stage that applies. Throws whatever a stage throws that is
// not one of the three outcomes above.
Outcomes run_input(const std::string& text);

}  // namespace rgeso::fuzz
