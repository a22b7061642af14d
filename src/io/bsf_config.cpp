#include "io/bsf_config.h"

#include <set>

#include "algebra/errors.h"
#include "io/config.h"
#include "io/fields_json.h"

namespace rgeso::io {

namespace {

// The section read through its visit() list; attenuation_db given as one number applies
// to every disturbance; the frequencies and the Nyquist bounds come from the disturbances.
bsf::BsfOptions read_options(const json& section, const std::vector<Disturbance>& disturbances) {
  bsf::BsfOptions o;
  std::set<std::string> scalars;
  FieldReader r(section, "/bsf", &scalars);
  o.visit(r);
  r.finish();
  if (scalars.count("/bsf/attenuation_db")) o.attenuation_db.assign(disturbances.size(), o.attenuation_db.front());
  for (const Disturbance& d : disturbances) {
    o.frequencies.push_back(d.frequency);
    o.highest.push_back(d.max == 0.0 ? d.frequency : d.max);
  }
  return o;
}

Origins origins(const BsfSetup& s) {
  Origins o{{"bsf.frequencies", "/disturbances"}, {"bsf.highest", "/disturbances"}};
  if (s.discrete_plant) {
    o["plant.a"] = "/plant/discrete/a";
    o["plant.b"] = "/plant/discrete/b";
    o["plant.d"] = "/plant/discrete/d";
    if (s.options.sampling_frequency_hz == 0.0) o["bsf.sampling_frequency_hz"] = "/plant/discrete/sampling_frequency_hz";
  } else {
    o["plant.a"] = "/plant/den";
    o["plant.b"] = "/plant/num";
  }
  return o;
}

// The continuous plant by ZOH at the section's f_s (0 is not allowed then).
void continuous_plant(BsfSetup& s, const Polynomial& num, const Polynomial& den) {
  if (s.options.sampling_frequency_hz == 0.0)
    throw ConfigError("/bsf/sampling_frequency_hz", "required (> 0) with a continuous plant");
  try {
    s.options.validate(1.0 / s.options.sampling_frequency_hz);
    s.plant = bsf::discretise(num, den, 1.0 / s.options.sampling_frequency_hz, s.options.delay);
  } catch (const InvalidArgument& e) {
    throw_config_error(e, origins(s));
  }
}

}  // namespace

BsfSetup parse_bsf_config(const std::string& text) {
  const json root = parse_json_strict(text);
  if (root.is_object() && root.contains("b0")) return bsf_setup(parse_config(text));
  BsfConfigForm f;
  FieldReader reader(root, "");
  f.visit(reader);
  reader.finish();
  BsfSetup s;
  s.name = f.name;
  s.disturbances = disturbance_ranges(f.disturbances);
  const json& section = root.at("bsf");
  s.options = read_options(section, s.disturbances);
  const bool continuous = !f.plant.num.empty() || !f.plant.den.empty();
  if (continuous && f.plant.discrete) throw ConfigError("/plant", "give either num and den or discrete, not both");
  if (!continuous && !f.plant.discrete) throw ConfigError("/plant", "needs num and den, or discrete");
  if (continuous) {
    if (f.plant.num.empty()) throw missing_key("/plant/num");
    if (f.plant.den.empty()) throw missing_key("/plant/den");
    if (f.plant.den[0] == 0.0) throw ConfigError("/plant/den/0", "leading coefficient must be non-zero");
    continuous_plant(s, Polynomial::from_descending(f.plant.num), Polynomial::from_descending(f.plant.den));
    return s;
  }
  const DiscretePlantForm& p = *f.plant.discrete;
  s.discrete_plant = true;
  const double fs = p.sampling_frequency_hz;
  if (s.options.sampling_frequency_hz != 0.0 && s.options.sampling_frequency_hz != fs)
    throw ConfigError("/bsf/sampling_frequency_hz", "must be 0 or the plant's " + format_value(fs) + " Hz, got " +
                                                        format_value(s.options.sampling_frequency_hz));
  try {
    s.options.validate(1.0 / fs);
    s.plant = bsf::discrete_plant(Polynomial(p.a), Polynomial(p.b), p.d + s.options.delay, 1.0 / fs);
  } catch (const InvalidArgument& e) {
    throw_config_error(e, origins(s));
  }
  return s;
}

BsfSetup bsf_setup(const Config& cfg) {
  if (cfg.bsf.is_null()) throw ConfigError("/bsf", "this command needs a bsf section (docs/bsf.md)");
  BsfSetup s;
  s.name = cfg.name;
  s.disturbances = cfg.disturbances;
  if (s.disturbances.empty()) throw ConfigError("/disturbances", "the bsf design needs at least one disturbance");
  s.options = read_options(cfg.bsf, s.disturbances);
  continuous_plant(s, cfg.loop.plant_num, cfg.loop.plant_den);
  return s;
}

bsf::Design design_of(const BsfSetup& s) {
  try {
    return bsf::design(s.plant, s.options);
  } catch (const InvalidArgument& e) {
    throw_config_error(e, origins(s));
  }
}

json bsf_options_json(const bsf::BsfOptions& o) { return write_fields(o); }

}  // namespace rgeso::io
