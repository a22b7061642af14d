// The config's optional "robust" section (docs/robust.md): robust::RobustOptions and
// friends read and written through their visit() lists, and the --sweep flag.
// Units: rad/s, seconds.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "algebra/fields.h"
#include "io/json_reader.h"
#include "robust/plant_robustness.h"
#include "robust/robust_check.h"

namespace rgeso::io {

// `sweep`: {"from": F1, "to": F2, "step": S}, also check every F1 + k S <= F2.
struct SweepRange {
  double from = 0.0, to = 0.0, step = 0.0;
  template <class Archive>
  void visit(Archive& a) {
    a("from", from, "first F", "1", in_right_open(0, 1).required());
    a("to", to, "last F, at least from", "1", in_right_open(0, 1).required());
    a("step", step, "step of F (at most 1000 points)", "1", above(0).required());
  }
};

// What the "robust" section sets (every key optional; docs/robust.md).
struct RobustSettings {
  std::optional<double> variation;         // F: ranges f_i (1 -+ F) instead of min/max
  std::optional<SweepRange> sweep_range;   // as given in the config
  std::vector<double> sweep;               // the F values to check (config or --sweep)
  robust::RobustOptions options;
  std::optional<robust::PlantPerturbationOptions> perturbation;
  bool delay = true;
  robust::DelayOptions delay_options;

  template <class Archive>
  void visit(Archive& a) {
    a("variation", variation, "ranges f_i (1 -+ F) instead of the disturbances' min/max", "1", in_right_open(0, 1));
    a.section("sweep", sweep_range, "also check every F = from + k step <= to (report key robust.sweep)");
    a.flatten(options);
    a.section("plant_perturbation", perturbation, "plant Monte Carlo (Section 6.3)");
    a("delay", delay, "delay tolerance vs delay margin");
    a.flatten(delay_options);
  }
};

// `robust` is the config's "robust" value (null = every default). Throws ConfigError
// naming the JSON pointer (e.g. /robust/variation) for unknown keys, wrong types,
// non-finite numbers and values that break a rule.
RobustSettings parse_robust_settings(const json& robust);

// Every field of `s` (the section as parse_robust_settings reads it back).
json robust_settings_json(const RobustSettings& s);

// "F1:F2:STEP" (0 <= F1 <= F2 < 1, STEP > 0) -> F1, F1 + STEP, ..., <= F2 (at most 1000
// values). Throws InvalidArgument("robust.sweep", rule).
std::vector<double> parse_sweep(const std::string& text);

}  // namespace rgeso::io
