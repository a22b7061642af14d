// The config's optional "tradeoff" section (docs/tuning.md, "Trade-off curves") and the
// --values flag of `rgeso-tune tradeoff`: which spec goal sweeps and over which limits.
#pragma once

#include <string>
#include <vector>

#include "algebra/fields.h"
#include "io/json_reader.h"

namespace rgeso::io {

struct TradeoffSettings {
  std::string goal;            // a scalar numeric key of `spec` (hinf_db, omega_min, ...)
  std::vector<double> values;  // the goal's limits, in sweep order

  template <class Archive>
  void visit(Archive& a) {
    a("goal", goal, "the scalar numeric spec key whose limit sweeps (e.g. hinf_db, omega_min)");
    a("values", values, "the goal's limits in sweep order (at most 1000; the flag takes A:B:STEPS)", "goal's unit",
      any_value().non_empty());
  }
};

// `section` is the config's "tradeoff" value (null = absent: goal and values empty).
// Throws ConfigError naming the JSON pointer (/tradeoff/values/2) for unknown keys,
// wrong types, non-finite numbers, an empty or over-long list.
TradeoffSettings parse_tradeoff_settings(const json& section);

// Every field of `s`.
json tradeoff_settings_json(const TradeoffSettings& s);

// "A:B:STEPS" (finite A and B, integer STEPS in [1, 1000]) -> A, ..., B in STEPS equal
// steps (STEPS = 1: A alone). Throws InvalidArgument("tradeoff.values", rule).
std::vector<double> parse_tradeoff_values(const std::string& text);

}  // namespace rgeso::io
