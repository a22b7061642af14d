#include "io/tradeoff_config.h"

#include <cmath>

#include "algebra/errors.h"
#include "io/fields_json.h"
#include "tuning/tradeoff.h"

namespace rgeso::io {

namespace {
constexpr std::size_t kMaxValues = 1000;
}

TradeoffSettings parse_tradeoff_settings(const json& section) {
  TradeoffSettings s;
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

json tradeoff_settings_json(const TradeoffSettings& s) { return write_fields(s); }

std::vector<double> parse_tradeoff_values(const std::string& text) {
  const std::string field = "tradeoff.values";
  const std::string rule = "expected A:B:STEPS with finite A, B and an integer STEPS in [1, 1000], got '" + text + "'";
  std::vector<double> part;
  std::size_t start = 0;
  for (int i = 0; i < 3; ++i) {
    const std::size_t colon = text.find(':', start);
    if ((i < 2) != (colon != std::string::npos)) throw InvalidArgument(field, rule);
    const std::string tok = text.substr(start, i < 2 ? colon - start : std::string::npos);
    std::size_t used = 0;
    double x = 0.0;
    try {
      x = std::stod(tok, &used);
    } catch (const std::exception&) {
      throw InvalidArgument(field, rule);
    }
    if (tok.empty() || used != tok.size() || !std::isfinite(x)) throw InvalidArgument(field, rule);
    part.push_back(x);
    start = colon + 1;
  }
  const double steps = part[2];
  if (!(steps >= 1.0 && steps <= static_cast<double>(kMaxValues) && steps == std::floor(steps)))
    throw InvalidArgument(field, rule);
  return tuning::sweep_values(part[0], part[1], static_cast<int>(steps));
}

}  // namespace rgeso::io
