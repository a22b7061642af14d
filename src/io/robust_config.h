// The config's optional "robust" section (docs/robust.md): parsing into
// robust::RobustOptions and friends, and the --sweep flag. Units: rad/s, seconds.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "io/json_reader.h"
#include "robust/plant_robustness.h"
#include "robust/robust_check.h"

namespace rgeso::io {

// What the "robust" section sets (every key optional; docs/robust.md):
//   variation        F in [0, 1): ranges f_i (1 -+ F) instead of the disturbances' min/max
//   sweep            {"from": F1, "to": F2, "step": S}: also check every F1 + k S <= F2
//   certified_variation (bool), variation_resolution, variation_max,
//   points_per_decade, max_box_splits, max_tests, max_box_depth, random_members, seed,
//   error_safety     -> robust::RobustOptions
//   plant_perturbation {"fraction", "samples", "seed", "corners"} -> Monte Carlo (Sec. 6.3)
//   delay            bool (default true): delay tolerance vs delay margin
//   delay_pade_order int (default 8)
struct RobustSettings {
  std::optional<double> variation;
  std::vector<double> sweep;
  robust::RobustOptions options;
  std::optional<robust::PlantPerturbationOptions> perturbation;
  bool delay = true;
  robust::DelayOptions delay_options;
};

// `robust` is the config's "robust" value (null = every default). Throws ConfigError
// naming the JSON pointer (e.g. /robust/variation) for unknown keys, wrong types,
// non-finite numbers and values that break a rule.
RobustSettings parse_robust_settings(const json& robust);

// "F1:F2:STEP" (0 <= F1 <= F2 < 1, STEP > 0) -> F1, F1 + STEP, ..., <= F2 (at most 1000
// values). Throws InvalidArgument whose field is `option` (e.g. "--sweep").
std::vector<double> parse_sweep(const std::string& text, const std::string& option = "--sweep");

}  // namespace rgeso::io
