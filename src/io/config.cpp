#include "io/config.h"

#include <cmath>

#include "algebra/errors.h"
#include "io/anf_config.h"
#include "io/fields_json.h"
#include "io/tuning_config.h"

namespace rgeso::io {

namespace {

Polynomial read_poly(const std::vector<double>& c, const std::string& ptr) {
  if (c[0] == 0.0) throw ConfigError(child_pointer(ptr, std::size_t{0}), "leading coefficient must be non-zero");
  return Polynomial::from_descending(c);
}

// plant, b0, relative_order, measured_derivatives.
void build_plant(const ConfigForm& f, LoopStructure& loop) {
  loop.plant_num = read_poly(f.plant.num, "/plant/num");
  loop.plant_den = read_poly(f.plant.den, "/plant/den");
  if (loop.plant_num.degree() > loop.plant_den.degree())
    throw ConfigError("/plant", "improper plant: degree of num (" + std::to_string(loop.plant_num.degree()) +
                                    ") exceeds degree of den (" + std::to_string(loop.plant_den.degree()) + ")");
  loop.b0 = f.b0;
  if (loop.b0 == 0.0) throw ConfigError("/b0", "must be non-zero");
  loop.n = f.relative_order;
  const int n = loop.n, q = f.measured_derivatives;
  if (q < 1 || q > n)
    throw ConfigError("/measured_derivatives", "must satisfy 1 <= q <= relative_order (" + std::to_string(n) + "), got " +
                                                   std::to_string(q));
  loop.q = q;
}

// controller: gains, or bandwidth (+ damping) by (47).
void build_controller(const ControllerForm& k, LoopStructure& loop) {
  const int n = loop.n;
  loop.reference = k.reference;
  loop.feedback = k.state_feedback;
  if (k.gains && (k.bandwidth || k.damping))
    throw ConfigError("/controller", "give either gains or bandwidth (+ damping), not both");
  if (k.gains) {
    loop.k = *k.gains;
    if (static_cast<int>(loop.k.size()) != n)
      throw ConfigError("/controller/gains", "needs relative_order = " + std::to_string(n) + " gains (k_1..k_n), got " +
                                                 std::to_string(loop.k.size()));
  } else if (k.bandwidth) {
    if (!k.damping && n == 2) throw ConfigError("/controller/damping", "required with bandwidth when relative_order = 2");
    if (k.damping && n != 2)
      throw ConfigError("/controller/damping", "only used when relative_order = 2 (other orders place every pole at -bandwidth)");
    loop.k = controller_gains_from_bandwidth(n, *k.bandwidth, k.damping.value_or(1.0));
  } else {
    throw ConfigError("/controller", "needs gains or bandwidth");
  }
}

void build_observer(const ObserverForm& o, LoopStructure& loop) {
  const int n = loop.n, q = loop.q;
  loop.observer = o.type;
  if (o.plant_states < n - q || o.plant_states > n)
    throw ConfigError("/observer/plant_states", "must satisfy n - q <= n_o <= n (" + std::to_string(n - q) +
                                                    " <= n_o <= " + std::to_string(n) + "), got " +
                                                    std::to_string(o.plant_states));
  loop.n_o = o.plant_states;
  loop.m = o.disturbance_states;
}

// Absent min, max (0) are the frequency; min <= frequency <= max.
std::vector<Disturbance> build_disturbances(const ConfigForm& f) {
  std::vector<Disturbance> out = f.disturbances;
  for (std::size_t i = 0; i < out.size(); ++i) {
    Disturbance& x = out[i];
    const std::string p = child_pointer("/disturbances", i);
    if (x.min == 0.0) x.min = x.frequency;
    if (x.max == 0.0) x.max = x.frequency;
    if (x.min > x.frequency) throw ConfigError(p + "/min", "must satisfy min <= frequency <= max (min > frequency)");
    if (x.max < x.frequency) throw ConfigError(p + "/max", "must satisfy min <= frequency <= max (max < frequency)");
  }
  if (f.observer.type == ObserverType::rgeso && out.empty())
    throw ConfigError("/disturbances", "an rgeso observer needs at least one disturbance");
  return out;
}

// Per-disturbance lists: a number applies to every disturbance, a list needs N values.
Spec build_spec(const Spec& given, const std::set<std::string>& scalars, std::size_t n) {
  Spec spec = given;
  for (auto& [v, key] : {std::pair{&spec.attenuation_db, "attenuation_db"}, {&spec.band_db, "band_db"},
                         {&spec.band_fraction, "band_fraction"}}) {
    if (v->empty()) continue;
    const std::string p = child_pointer("/spec", key);
    if (n == 0) throw ConfigError(p, "needs disturbances to apply to");
    if (scalars.count(p)) *v = std::vector<double>(n, v->front());
    if (v->size() != n)
      throw ConfigError(p, "needs one value per disturbance (" + std::to_string(n) + "), got " + std::to_string(v->size()));
  }
  if (!spec.band_db.empty() && spec.band_fraction.empty())
    throw ConfigError("/spec/band_fraction", "required when band_db is given");
  if (spec.band_db.empty() && !spec.band_fraction.empty())
    throw ConfigError("/spec/band_db", "required when band_fraction is given");
  if (!(spec.zeta_max > spec.zeta_min)) throw ConfigError("/spec/zeta_max", "must be greater than zeta_min");
  return spec;
}

// rgeso: zeta_n, zeta_d with one value per disturbance; geso: omega_o only.
DesignInput build_design(const DesignInput& d, ObserverType type, std::size_t n) {
  for (const auto& [v, key] : {std::pair{&d.zeta_n, "zeta_n"}, {&d.zeta_d, "zeta_d"}}) {
    const std::string p = child_pointer("/design", key);
    if (type == ObserverType::geso) {
      if (!v->empty()) throw ConfigError(p, "a geso design gives omega_o only");
    } else if (v->empty()) {
      throw ConfigError(p, "required key is missing");
    } else if (v->size() != n) {
      throw ConfigError(p, "needs one value per disturbance (" + std::to_string(n) + "), got " + std::to_string(v->size()));
    }
  }
  return d;
}

}  // namespace

Config parse_config(const std::string& text) {
  const json root = parse_json_strict(text);
  Config c;
  std::set<std::string> scalars;
  FieldReader reader(root, "", &scalars);
  c.form.visit(reader);
  reader.finish();
  const ConfigForm& f = c.form;
  c.name = f.name;
  build_plant(f, c.loop);
  build_controller(f.controller, c.loop);
  build_observer(f.observer, c.loop);
  c.disturbances = build_disturbances(f);
  const std::size_t N = c.disturbances.size();
  if (f.spec) c.spec = build_spec(*f.spec, scalars, N);
  if (f.design) c.design = build_design(*f.design, f.observer.type, N);
  c.robust = f.robust;
  c.tuning = f.tuning;
  c.anf = f.anf;
  c.tradeoff = f.tradeoff;

  // Rules the library enforces on the assembled structure.
  try {
    c.loop.validate();
    if (c.spec) c.spec->validate(N);
    if (c.design) (void)c.closed_loop_of_design();
  } catch (const InvalidArgument& e) {
    throw_config_error(e);
  }
  return c;
}

json config_json(const Config& c) {
  ConfigForm f = c.form;
  f.disturbances = c.disturbances;
  f.spec = c.spec;
  if (!f.robust.is_null()) f.robust = robust_settings_json(parse_robust_settings(f.robust));
  if (!f.tuning.is_null()) f.tuning = tuning_options_json(parse_tuning_options(f.tuning));
  if (!f.anf.is_null()) f.anf = anf_options_json(parse_anf_options(f.anf, c.disturbances));
  if (!f.tradeoff.is_null()) f.tradeoff = tradeoff_settings_json(parse_tradeoff_settings(f.tradeoff));
  return write_fields(f);
}

json config_schema() {
  json s = schema_of<ConfigForm>();
  s["$schema"] = "https://json-schema.org/draft/2020-12/schema";
  s["title"] = "rgeso-tune config";
  return s;
}

std::vector<double> Config::resonance_frequencies() const {
  return design_frequencies(disturbances, spec ? spec->design_frequencies : DesignFrequencies::nominal);
}

ClosedLoop Config::closed_loop(const DesignInput& d) const { return closed_loop(d, resonance_frequencies()); }

ClosedLoop Config::closed_loop(const DesignInput& d, const std::vector<double>& w) const {
  ObserverDesign od;
  od.omega_o = d.omega_o;
  if (loop.observer == ObserverType::rgeso)
    for (std::size_t i = 0; i < w.size(); ++i) od.resonances.push_back({w[i], d.zeta_n.at(i), d.zeta_d.at(i)});
  return ClosedLoop(loop, od);
}

ClosedLoop Config::closed_loop_of_design() const {
  if (!design) throw ConfigError("/design", "this command needs a design (omega_o, and zeta_n, zeta_d for rgeso)");
  return closed_loop(*design);
}

}  // namespace rgeso::io
