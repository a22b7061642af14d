#include "io/tradeoff_config.h"

#include <cmath>

#include "algebra/errors.h"
#include "io/fields_json.h"
#include "io/format.h"
#include "tuning/tradeoff.h"

namespace rgeso::io {

namespace {
constexpr std::size_t kMaxValues = 1000;
}

workflow::TradeoffOptions parse_tradeoff_options(const json& section) {
  workflow::TradeoffOptions s;
  if (section.is_null()) return s;
  read_fields(section, "/tradeoff", s);
  try {
    check_fields(s, "tradeoff");
    if (s.values.size() > kMaxValues)
      throw InvalidArgument("tradeoff.values", "must hold at most 1000 values, got " + std::to_string(s.values.size()));
  } catch (const InvalidArgument& e) {
    throw_config_error(e);
  }
  return s;
}

std::vector<double> parse_tradeoff_values(const std::string& text) {
  const std::string field = "tradeoff.values";
  const std::string rule = "expected A:B:STEPS with finite A, B and an integer STEPS in [1, 1000], got '" + text + "'";
  const std::vector<double> part = colon_triple(text, field, rule);
  const double steps = part[2];
  if (!(steps >= 1.0 && steps <= static_cast<double>(kMaxValues) && steps == std::floor(steps)))
    throw InvalidArgument(field, rule);
  return tuning::sweep_values(part[0], part[1], static_cast<int>(steps));
}

}  // namespace rgeso::io
