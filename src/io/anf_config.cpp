#include "io/anf_config.h"

#include <algorithm>
#include <cmath>

#include "algebra/errors.h"
#include "estimation/prefilter_defaults.h"

namespace rgeso::io {
namespace {

using estimation::CampaignOptions;
using estimation::CampaignResult;
using estimation::Method;

long long as_count(const json& j, const std::string& ptr, long long min_value) {
  const long long v = as_integer(j, ptr);
  if (v < min_value) throw ConfigError(ptr, "must be an integer >= " + std::to_string(min_value));
  return v;
}

Method as_method(const json& j, const std::string& ptr) {
  const std::string s = as_string(j, ptr);
  try {
    return estimation::method_from_string(s);
  } catch (const InvalidArgument&) {
    throw ConfigError(ptr, "must be one of \"rlm\", \"sgn\", \"cascaded_rpe\", got \"" + s + "\"");
  }
}

std::vector<Method> as_method_list(const json& j, const std::string& ptr) {
  if (!j.is_array() || j.empty()) throw ConfigError(ptr, "must be a non-empty array of method names");
  std::vector<Method> out;
  for (std::size_t i = 0; i < j.size(); ++i) {
    const Method m = as_method(j[i], child_pointer(ptr, i));
    if (std::find(out.begin(), out.end(), m) != out.end())
      throw ConfigError(child_pointer(ptr, i), "lists a method twice");
    out.push_back(m);
  }
  return out;
}

// The JSON pointer of an option named by InvalidArgument::field().
std::string pointer_of_field(const std::string& field) {
  if (field == "frequencies" || field == "bounds" || field == "bounds.omega_min" || field == "bounds.omega_max")
    return "/disturbances";
  if (field == "ramp_rates") return "/anf/tracking/rates";
  if (field == "trace_snr_db") return "/anf/trace/snr_db";
  if (field == "trace_rate") return "/anf/trace/rate";
  if (field == "trace_points") return "/anf/trace/points";
  if (field.rfind("prefilter.", 0) == 0) return "/anf/prefilter/" + field.substr(10);
  return "/anf/" + field;
}

}  // namespace

CampaignOptions parse_anf_options(const json& anf, const std::vector<Disturbance>& disturbances) {
  CampaignOptions o;
  if (disturbances.empty()) throw ConfigError("/disturbances", "the anf command needs at least one disturbance");
  for (const Disturbance& d : disturbances) {
    o.frequencies.push_back(d.frequency);
    o.bounds.omega_min.push_back(d.min);
    o.bounds.omega_max.push_back(d.max);
  }
  bool prefilter_low_given = false, prefilter_high_given = false;
  if (!anf.is_null()) {
    if (!anf.is_object()) throw ConfigError("/anf", "must be an object");
    ObjectReader r(anf, "/anf");
    auto number = [&](const char* key, double& target) {
      if (const json* v = r.optional(key)) target = as_number(*v, r.pointer(key));
    };
    if (const json* v = r.optional("methods")) o.methods = as_method_list(*v, r.pointer("methods"));
    if (const json* v = r.optional("supervision")) {
      const std::string p = r.pointer("supervision");
      if (v->is_boolean()) {
        o.supervision = {v->get<bool>()};
      } else {
        if (!v->is_array() || v->empty() || v->size() > 2)
          throw ConfigError(p, "must be a boolean or an array of one or two distinct booleans");
        o.supervision.clear();
        for (std::size_t i = 0; i < v->size(); ++i) o.supervision.push_back(as_bool((*v)[i], child_pointer(p, i)));
        if (o.supervision.size() == 2 && o.supervision[0] == o.supervision[1])
          throw ConfigError(p, "lists the same value twice");
      }
    }
    number("sample_time", o.anf.sample_time);
    if (const json* v = r.optional("samples")) o.samples = static_cast<std::size_t>(as_count(*v, r.pointer("samples"), 2));
    if (const json* v = r.optional("runs")) o.runs = static_cast<std::size_t>(as_count(*v, r.pointer("runs"), 1));
    if (const json* v = r.optional("snr_db")) o.snr_db = as_number_list(*v, r.pointer("snr_db"));
    if (const json* v = r.optional("seed")) o.seed = static_cast<std::uint64_t>(as_count(*v, r.pointer("seed"), 0));
    if (const json* v = r.optional("threads")) o.threads = static_cast<unsigned>(as_count(*v, r.pointer("threads"), 0));
    number("initial_fraction", o.initial_fraction);
    number("tolerance", o.tolerance);
    if (const json* v = r.optional("amplitudes")) o.amplitudes = as_number_list(*v, r.pointer("amplitudes"));
    number("lambda_0", o.anf.lambda_0);
    number("lambda_r", o.anf.lambda_r);
    number("lambda_inf", o.anf.lambda_inf);
    number("gamma_0", o.anf.gamma_0);
    number("gamma_r", o.anf.gamma_r);
    number("gamma_inf", o.anf.gamma_inf);
    number("p_0", o.anf.p_0);
    number("delta_0", o.anf.delta_0);
    number("epsilon", o.anf.epsilon);
    number("kappa", o.anf.kappa);
    if (const json* v = r.optional("delta_max")) {
      if (!v->is_null()) o.anf.delta_max = as_number(*v, r.pointer("delta_max"));
    }
    if (const json* v = r.optional("cascaded_gradient")) {
      const std::string p = r.pointer("cascaded_gradient");
      const std::string s = as_string(*v, p);
      if (s != "exact" && s != "printed") throw ConfigError(p, "must be \"exact\" or \"printed\", got \"" + s + "\"");
      o.anf.cascaded_gradient = estimation::cascaded_gradient_from_string(s);
    }
    if (const json* v = r.optional("prefilter")) {
      ObjectReader f(*v, r.pointer("prefilter"));
      if (const json* e = f.optional("enabled")) o.anf.prefilter.enabled = as_bool(*e, f.pointer("enabled"));
      if (const json* e = f.optional("low")) {
        o.anf.prefilter.low = as_positive(*e, f.pointer("low"));
        prefilter_low_given = true;
      }
      if (const json* e = f.optional("high")) {
        o.anf.prefilter.high = as_positive(*e, f.pointer("high"));
        prefilter_high_given = true;
      }
      f.finish();
    }
    if (const json* v = r.optional("tracking")) {
      ObjectReader t(*v, r.pointer("tracking"));
      if (const json* e = t.optional("enabled")) o.tracking = as_bool(*e, t.pointer("enabled"));
      if (const json* e = t.optional("rates")) o.ramp_rates = as_number_list(*e, t.pointer("rates"));
      if (const json* e = t.optional("methods")) o.tracking_methods = as_method_list(*e, t.pointer("methods"));
      if (const json* e = t.optional("supervision")) o.tracking_supervision = as_bool(*e, t.pointer("supervision"));
      t.finish();
    }
    if (const json* v = r.optional("trace")) {
      ObjectReader t(*v, r.pointer("trace"));
      if (const json* e = t.optional("enabled")) o.traces = as_bool(*e, t.pointer("enabled"));
      if (const json* e = t.optional("snr_db")) o.trace_snr_db = as_number(*e, t.pointer("snr_db"));
      if (const json* e = t.optional("rate")) o.trace_rate = as_number(*e, t.pointer("rate"));
      if (const json* e = t.optional("supervision")) o.trace_supervision = as_bool(*e, t.pointer("supervision"));
      if (const json* e = t.optional("points"))
        o.trace_points = static_cast<std::size_t>(as_count(*e, t.pointer("points"), 2));
      t.finish();
    }
    r.finish();
  }
  // Prefilter edges not given: estimation/prefilter_defaults.h.
  if (o.anf.prefilter.enabled) {
    if (!prefilter_low_given) o.anf.prefilter.low = estimation::default_prefilter_low(o.bounds);
    if (!prefilter_high_given) o.anf.prefilter.high = estimation::default_prefilter_high(o.bounds, o.anf.sample_time);
  }
  try {
    o.validate();
  } catch (const InvalidArgument& e) {
    const std::string what = e.what();
    throw ConfigError(pointer_of_field(e.field()), what.substr(std::min(what.size(), e.field().size() + 2)));
  }
  return o;
}

}  // namespace rgeso::io
