#include "io/tuning_config.h"

#include "algebra/errors.h"

namespace rgeso::io {

namespace {

int as_int(const json& j, const std::string& ptr) {
  const long long v = as_integer(j, ptr);
  if (v < -2147483647LL || v > 2147483647LL) throw ConfigError(ptr, "is out of range for an integer option");
  return static_cast<int>(v);
}

}  // namespace

tuning::Options parse_tuning_options(const json& section, const std::string& ptr) {
  tuning::Options o;
  if (section.is_null()) return o;
  if (!section.is_object()) throw ConfigError(ptr, "must be an object");
  ObjectReader r(section, ptr);
  auto num = [&](const char* k, double& v) {
    if (const json* j = r.optional(k)) v = as_number(*j, r.pointer(k));
  };
  auto integer = [&](const char* k, int& v) {
    if (const json* j = r.optional(k)) v = as_int(*j, r.pointer(k));
  };
  if (const json* j = r.optional("global_algorithm")) {
    try {
      o.global_algorithm = tuning::global_algorithm_from_string(as_string(*j, r.pointer("global_algorithm")));
    } catch (const InvalidArgument& e) {
      throw ConfigError(r.pointer("global_algorithm"), std::string(e.what()).substr(e.field().size() + 2));
    }
  }
  if (const json* j = r.optional("seed")) {
    const long long s = as_integer(*j, r.pointer("seed"));
    if (s < 0 || s > 4294967295LL) throw ConfigError(r.pointer("seed"), "must be in [0, 2^32 - 1], got " + j->dump());
    o.seed = static_cast<unsigned>(s);
  }
  integer("global_evaluations", o.global_evaluations);
  integer("global_runs", o.global_runs);
  integer("polish_starts", o.polish_starts);
  integer("polish_evaluations", o.polish_evaluations);
  integer("starts", o.starts);
  num("start_separation", o.start_separation);
  num("penalty_per_db", o.penalty_per_db);
  num("omega_o_max", o.omega_o_max);
  integer("global_points_per_decade", o.global_points_per_decade);
  integer("max_iterations", o.max_iterations);
  integer("persist_solves", o.persist_solves);
  if (const json* j = r.optional("exact_hessian")) o.exact_hessian = as_bool(*j, r.pointer("exact_hessian"));
  num("tolerance", o.tolerance);
  num("acceptable_tolerance", o.acceptable_tolerance);
  integer("role_moves", o.role_moves);
  integer("exchange_rounds", o.exchange_rounds);
  num("backoff_db", o.backoff_db);
  num("exchange_tolerance_db", o.exchange_tolerance_db);
  num("stability_backoff", o.stability_backoff);
  num("max_seconds", o.max_seconds);
  r.finish();
  try {
    o.validate();
  } catch (const InvalidArgument& e) {
    throw ConfigError("/" + e.field(), std::string(e.what()).substr(e.field().size() + 2));
  }
  return o;
}

}  // namespace rgeso::io
