#include "io/bsf_config.h"

#include <set>

#include "algebra/errors.h"
#include "io/fields_json.h"

namespace rgeso::io {

bsf::BsfOptions read_bsf_options(const json& section, const std::vector<Disturbance>& disturbances) {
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

namespace {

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

BsfSetup bsf_setup(const std::string& name, const Polynomial& num, const Polynomial& den,
                   const std::vector<Disturbance>& disturbances, const bsf::BsfOptions& options) {
  BsfSetup s;
  s.name = name;
  s.disturbances = disturbances;
  s.options = options;
  continuous_plant(s, num, den);
  return s;
}

BsfSetup bsf_setup(const std::string& name, const DiscretePlantForm& p, const std::vector<Disturbance>& disturbances,
                   const bsf::BsfOptions& options) {
  BsfSetup s;
  s.name = name;
  s.disturbances = disturbances;
  s.options = options;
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

bsf::Design design_of(const BsfSetup& s) {
  try {
    return bsf::design(s.plant, s.options);
  } catch (const InvalidArgument& e) {
    throw_config_error(e, origins(s));
  }
}

}  // namespace rgeso::io
