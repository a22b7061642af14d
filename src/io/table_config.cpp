#include "io/table_config.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <set>

#include "algebra/errors.h"
#include "digital/sampled_tune.h"
#include "io/implementation_config.h"
#include "io/tuning_config.h"
#include "robust/robust_check.h"

namespace rgeso::io {

std::string config_hash(const json& config) {
  std::uint64_t h = 14695981039346656037ull;  // FNV-1a offset basis
  for (const unsigned char c : config.dump()) {
    h ^= c;
    h *= 1099511628211ull;  // FNV prime
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

std::vector<double> axis_values(const table::Axis& axis, const std::string& pointer) {
  const int given = (axis.values ? 1 : 0) + (axis.linspace ? 1 : 0) + (axis.logspace ? 1 : 0);
  if (given != 1) throw ConfigError(pointer, "needs exactly one of values, linspace, logspace");
  if (axis.values) {
    if (axis.values->empty()) throw ConfigError(child_pointer(pointer, "values"), "has no values");
    return *axis.values;
  }
  const bool lin = axis.linspace.has_value();
  const std::vector<double>& s = lin ? *axis.linspace : *axis.logspace;
  const std::string p = child_pointer(pointer, lin ? "linspace" : "logspace");
  if (s.size() != 3) throw ConfigError(p, "must be [a, b, n], got " + std::to_string(s.size()) + " numbers");
  const double a = s[0], b = s[1], n_real = s[2];
  if (!(n_real >= 1) || n_real != std::floor(n_real) || n_real > 1e6)
    throw ConfigError(child_pointer(p, std::size_t{2}), "n must be an integer >= 1, got " + format_value(n_real));
  const auto n = static_cast<std::size_t>(n_real);
  if (n > 1 && !(b > a)) throw ConfigError(p, "needs a < b when n > 1, got a = " + format_value(a) + ", b = " + format_value(b));
  if (!lin && !(a > 0 && b > 0)) throw ConfigError(p, "needs a > 0 and b > 0 (the values, not exponents)");
  std::vector<double> v(n);
  for (std::size_t j = 0; j < n; ++j) {
    const double t = n == 1 ? 0.0 : static_cast<double>(j) / static_cast<double>(n - 1);
    v[j] = lin ? a + (b - a) * t : a * std::pow(b / a, t);
  }
  if (n > 1) v.back() = b;  // the end exactly as written
  return v;
}

namespace {

// The numeric key at pointer `p` of the config (ConfigError at `where` otherwise).
void check_target(const json& root, const std::string& p, const std::string& where) {
  if (p.empty() || p[0] != '/') throw ConfigError(where, "must be a JSON pointer starting with /, got \"" + p + "\"");
  if (p == "/table" || p.rfind("/table/", 0) == 0) throw ConfigError(where, "must not point into the table section");
  json::json_pointer jp;
  try {
    jp = json::json_pointer(p);
  } catch (const json::exception&) {
    throw ConfigError(where, "is not a valid JSON pointer: \"" + p + "\"");
  }
  if (!root.contains(jp)) throw ConfigError(where, "\"" + p + "\" does not resolve in the config");
  if (!root.at(jp).is_number()) throw ConfigError(where, "\"" + p + "\" must name a number, it is " + root.at(jp).type_name());
}

}  // namespace

TablePlan plan_table(const std::string& config_text) { return plan_table(parse_json_strict(config_text)); }

TablePlan plan_table(const json& config) {
  TablePlan plan;
  plan.base = config;
  plan.hash = config_hash(config);
  if (!config.is_object() || !config.contains("table")) throw ConfigError("/table", "the table command needs a table section");
  read_fields(config.at("table"), "/table", plan.settings);
  std::vector<std::vector<double>> axes;
  std::set<std::string> set_keys;
  double points = 1.0;  // of the axes so far
  for (std::size_t k = 0; k < plan.settings.axes.size(); ++k) {
    const table::Axis& a = plan.settings.axes[k];
    const std::string ptr = child_pointer("/table/axes", k);
    check_target(config, a.pointer, child_pointer(ptr, "pointer"));
    if (!set_keys.insert(a.pointer).second) throw ConfigError(child_pointer(ptr, "pointer"), "\"" + a.pointer + "\" is set by an earlier axis or follow key");
    for (std::size_t f = 0; f < a.follow.size(); ++f) {
      const std::string fp = child_pointer(child_pointer(child_pointer(ptr, "follow"), f), "pointer");
      check_target(config, a.follow[f].pointer, fp);
      if (!set_keys.insert(a.follow[f].pointer).second)
        throw ConfigError(fp, "\"" + a.follow[f].pointer + "\" is set by an earlier axis or follow key");
    }
    std::vector<double> v = axis_values(a, ptr);
    points *= static_cast<double>(v.size());
    if (points > kMaxTablePoints)
      throw ConfigError(ptr, "the grid has " + format_value(points) + " points up to this axis (the product of the axes' sizes), more than the budget of " +
                                 format_value(kMaxTablePoints) + " points of a table");
    for (std::size_t j = 1; j < v.size(); ++j)
      if (!(v[j] > v[j - 1]))
        throw ConfigError(a.values ? child_pointer(child_pointer(ptr, "values"), j) : ptr,
                          "values must be strictly increasing, got " + format_value(v[j - 1]) + " then " + format_value(v[j]));
    axes.push_back(std::move(v));
    plan.pointers.push_back(a.pointer);
  }
  plan.grid = table::Grid(axes);
  const json& obs = config.value("observer", json::object());
  const bool geso = obs.is_object() && obs.value("type", std::string("rgeso")) == "geso";
  const json& dist = config.value("disturbances", json::array());
  plan.disturbances = geso || !dist.is_array() ? 0 : dist.size();
  return plan;
}

json point_config_json(const TablePlan& plan, const std::vector<double>& x) {
  json c = plan.base;
  c.erase("table");
  for (std::size_t k = 0; k < plan.settings.axes.size(); ++k) {
    const table::Axis& a = plan.settings.axes[k];
    c[json::json_pointer(a.pointer)] = x[k];
    for (const table::Follow& f : a.follow) c[json::json_pointer(f.pointer)] = f.factor * x[k];
  }
  return c;
}

std::string point_label(const TablePlan& plan, const std::string& what, const std::vector<double>& x) {
  std::string s = what + " (";
  for (std::size_t k = 0; k < x.size(); ++k) s += (k ? ", " : "") + plan.pointers[k] + " = " + format_value(x[k]);
  return s + ")";
}

}  // namespace rgeso::io
