#include "io/robust_config.h"

#include <algorithm>
#include <cstdint>

#include "algebra/errors.h"

namespace rgeso::io {

namespace {

int integer_in(const json& j, const std::string& ptr, long long lo, long long hi) {
  const long long v = as_integer(j, ptr);
  if (v < lo || v > hi) throw ConfigError(ptr, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + std::to_string(v));
  return static_cast<int>(v);
}

double fraction_in(const json& j, const std::string& ptr, bool allow_zero) {
  const double v = as_number(j, ptr);
  if (!(v < 1.0) || (allow_zero ? !(v >= 0.0) : !(v > 0.0)))
    throw ConfigError(ptr, std::string("must be in ") + (allow_zero ? "[0, 1)" : "(0, 1)") + ", got " + j.dump());
  return v;
}

std::uint64_t seed_of(const json& j, const std::string& ptr) {
  const long long v = as_integer(j, ptr);
  if (v < 0) throw ConfigError(ptr, "must be non-negative, got " + j.dump());
  return static_cast<std::uint64_t>(v);
}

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

RobustSettings parse_robust_settings(const json& j) {
  RobustSettings s;
  if (j.is_null()) return s;
  if (!j.is_object()) throw ConfigError("/robust", "must be an object");
  ObjectReader r(j, "/robust");
  auto& o = s.options;
  if (const json* v = r.optional("variation")) s.variation = fraction_in(*v, r.pointer("variation"), true);
  if (const json* v = r.optional("sweep")) {
    ObjectReader w(*v, r.pointer("sweep"));
    const double from = fraction_in(w.required("from"), w.pointer("from"), true);
    const double to = fraction_in(w.required("to"), w.pointer("to"), true);
    const double step = as_positive(w.required("step"), w.pointer("step"));
    w.finish();
    if (to < from) throw ConfigError(w.pointer("to"), "must be at least from");
    if ((to - from) / step > 1000) throw ConfigError(w.pointer("step"), "gives more than 1000 sweep points");
    s.sweep = sweep_values(from, to, step);
  }
  if (const json* v = r.optional("certified_variation")) o.certify_variation = as_bool(*v, r.pointer("certified_variation"));
  if (const json* v = r.optional("variation_resolution")) {
    o.variation_resolution = as_positive(*v, r.pointer("variation_resolution"));
    if (o.variation_resolution > 0.5) throw ConfigError(r.pointer("variation_resolution"), "must be at most 0.5");
  }
  if (const json* v = r.optional("variation_max")) o.variation_max = fraction_in(*v, r.pointer("variation_max"), false);
  if (const json* v = r.optional("points_per_decade")) o.points_per_decade = integer_in(*v, r.pointer("points_per_decade"), 1, 10000);
  if (const json* v = r.optional("max_box_splits")) o.max_box_splits = integer_in(*v, r.pointer("max_box_splits"), 0, 100000000);
  if (const json* v = r.optional("max_tests")) o.max_tests = integer_in(*v, r.pointer("max_tests"), 1, 1000000000);
  if (const json* v = r.optional("max_box_depth")) o.max_box_depth = integer_in(*v, r.pointer("max_box_depth"), 0, 60);
  if (const json* v = r.optional("random_members")) o.random_members = integer_in(*v, r.pointer("random_members"), 0, 10000000);
  if (const json* v = r.optional("seed")) o.seed = seed_of(*v, r.pointer("seed"));
  if (const json* v = r.optional("error_safety")) {
    o.error_safety = as_number(*v, r.pointer("error_safety"));
    if (!(o.error_safety >= 1.0)) throw ConfigError(r.pointer("error_safety"), "must be at least 1");
  }
  if (const json* v = r.optional("plant_perturbation")) {
    ObjectReader p(*v, r.pointer("plant_perturbation"));
    robust::PlantPerturbationOptions mc;
    if (const json* x = p.optional("fraction")) mc.fraction = fraction_in(*x, p.pointer("fraction"), true);
    if (const json* x = p.optional("samples")) mc.samples = integer_in(*x, p.pointer("samples"), 0, 10000000);
    if (const json* x = p.optional("seed")) mc.seed = seed_of(*x, p.pointer("seed"));
    if (const json* x = p.optional("corners")) mc.corners = as_bool(*x, p.pointer("corners"));
    p.finish();
    s.perturbation = mc;
  }
  if (const json* v = r.optional("delay")) s.delay = as_bool(*v, r.pointer("delay"));
  if (const json* v = r.optional("delay_pade_order")) s.delay_options.pade_order = integer_in(*v, r.pointer("delay_pade_order"), 1, 20);
  r.finish();
  return s;
}

std::vector<double> parse_sweep(const std::string& text, const std::string& option) {
  const std::string rule = "expected F1:F2:STEP with 0 <= F1 <= F2 < 1 and STEP > 0, got '" + text + "'";
  std::vector<double> part;
  std::size_t start = 0;
  for (int i = 0; i < 3; ++i) {
    const std::size_t colon = text.find(':', start);
    if ((i < 2) != (colon != std::string::npos)) throw InvalidArgument(option, rule);
    const std::string tok = text.substr(start, i < 2 ? colon - start : std::string::npos);
    std::size_t used = 0;
    double x = 0.0;
    try {
      x = std::stod(tok, &used);
    } catch (const std::exception&) {
      throw InvalidArgument(option, rule);
    }
    if (used != tok.size() || !std::isfinite(x)) throw InvalidArgument(option, rule);
    part.push_back(x);
    start = colon + 1;
  }
  const double from = part[0], to = part[1], step = part[2];
  if (!(from >= 0.0 && to >= from && to < 1.0 && step > 0.0)) throw InvalidArgument(option, rule);
  if ((to - from) / step > 1000) throw InvalidArgument(option, "more than 1000 sweep points in '" + text + "'");
  return sweep_values(from, to, step);
}

}  // namespace rgeso::io
