#include "io/anf_config.h"

#include <algorithm>
#include <cmath>

#include "algebra/errors.h"
#include "estimation/prefilter_defaults.h"
#include "io/fields_json.h"

namespace rgeso::io {
namespace {

using estimation::CampaignOptions;

// Options the section does not hold: they come from the disturbances.
const Origins kFromDisturbances{{"anf.frequencies", "/disturbances"}, {"anf.bounds", "/disturbances"}};

// From the disturbances: frequencies and supervision bounds (46).
CampaignOptions from_disturbances(const std::vector<Disturbance>& disturbances) {
  if (disturbances.empty()) throw ConfigError("/disturbances", "the anf command needs at least one disturbance");
  CampaignOptions o;
  for (const Disturbance& d : disturbances) {
    o.frequencies.push_back(d.frequency);
    o.bounds.omega_min.push_back(d.min);
    o.bounds.omega_max.push_back(d.max);
  }
  return o;
}

// Prefilter edges left at 0 take the area's defaults (estimation/prefilter_defaults.h).
void default_prefilter_edges(CampaignOptions& o) {
  estimation::PrefilterOptions& f = o.anf.prefilter;
  if (!f.enabled) return;
  if (f.low == 0.0) f.low = estimation::default_prefilter_low(o.bounds);
  if (f.high == 0.0) f.high = estimation::default_prefilter_high(o.bounds, o.anf.sample_time);
}

}  // namespace

CampaignOptions read_anf_section(const json& anf, const std::vector<Disturbance>& disturbances) {
  CampaignOptions o = from_disturbances(disturbances);
  read_fields(anf, "/anf", o);
  return o;
}

CampaignOptions parse_anf_options(const json& anf, const std::vector<Disturbance>& disturbances) {
  return resolve_anf_options(read_anf_section(anf, disturbances));
}

CampaignOptions resolve_anf_options(CampaignOptions written) {
  default_prefilter_edges(written);
  try {
    written.validate();
  } catch (const InvalidArgument& e) {
    throw_config_error(e, kFromDisturbances);
  }
  return written;
}

}  // namespace rgeso::io
