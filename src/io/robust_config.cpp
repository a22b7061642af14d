#include "io/robust_config.h"

#include <algorithm>
#include <cstdint>

#include "algebra/errors.h"
#include "io/fields_json.h"
#include "io/format.h"

namespace rgeso::io {

namespace {

std::vector<double> sweep_values(double from, double to, double step) {
  std::vector<double> v;
  for (int k = 0;; ++k) {
    const double f = from + k * step;
    if (f > to * (1 + 1e-12) + 1e-15) break;
    v.push_back(std::min(f, to));
    if (v.size() > 1000) break;
  }
  return v;
}

}  // namespace

workflow::RobustRunOptions parse_robust_options(const json& robust) {
  workflow::RobustRunOptions s;
  read_fields(robust, "/robust", s);
  if (s.sweep_range) {
    const workflow::SweepRange& w = *s.sweep_range;
    if (w.to < w.from) throw ConfigError("/robust/sweep/to", "must be at least from");
    if ((w.to - w.from) / w.step > 1000) throw ConfigError("/robust/sweep/step", "gives more than 1000 sweep points");
    s.sweep = sweep_values(w.from, w.to, w.step);
  }
  return s;
}

std::vector<double> parse_sweep(const std::string& text) {
  const std::string option = "robust.sweep";
  const std::string rule = "expected F1:F2:STEP with 0 <= F1 <= F2 < 1 and STEP > 0, got '" + text + "'";
  const std::vector<double> part = colon_triple(text, option, rule);
  const double from = part[0], to = part[1], step = part[2];
  if (!(from >= 0.0 && to >= from && to < 1.0 && step > 0.0)) throw InvalidArgument(option, rule);
  if ((to - from) / step > 1000) throw InvalidArgument(option, "more than 1000 sweep points in '" + text + "'");
  return sweep_values(from, to, step);
}

}  // namespace rgeso::io
