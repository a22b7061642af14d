#include "io/anf_config.h"

#include <algorithm>
#include <cmath>

#include "algebra/errors.h"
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

// Prefilter edges left at 0: half the lowest range bound and twice the highest, kept
// below 0.9 pi/dT (docs/anf.md).
void default_prefilter_edges(CampaignOptions& o) {
  estimation::PrefilterOptions& f = o.anf.prefilter;
  if (!f.enabled) return;
  const double nyquist = 3.14159265358979323846 / o.anf.sample_time;
  if (f.low == 0.0) f.low = 0.5 * *std::min_element(o.bounds.omega_min.begin(), o.bounds.omega_min.end());
  if (f.high == 0.0)
    f.high = std::min(2.0 * *std::max_element(o.bounds.omega_max.begin(), o.bounds.omega_max.end()), 0.9 * nyquist);
}

}  // namespace

CampaignOptions parse_anf_options(const json& anf, const std::vector<Disturbance>& disturbances) {
  CampaignOptions o = from_disturbances(disturbances);
  read_fields(anf, "/anf", o);
  default_prefilter_edges(o);
  try {
    o.validate();
  } catch (const InvalidArgument& e) {
    throw_config_error(e, kFromDisturbances);
  }
  return o;
}

json anf_options_json(const CampaignOptions& o) { return write_fields(o); }

}  // namespace rgeso::io
