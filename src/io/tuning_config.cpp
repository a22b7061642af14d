#include "io/tuning_config.h"

#include "io/fields_json.h"

namespace rgeso::io {

tuning::TuningOptions parse_tuning_options(const json& section, const std::string& pointer) {
  tuning::TuningOptions o;
  read_fields(section, pointer, o);
  try {
    o.validate();
  } catch (const InvalidArgument& e) {
    throw_config_error(e, {{"tuning", pointer}});  // the section may sit elsewhere than /tuning
  }
  return o;
}

json tuning_options_json(const tuning::TuningOptions& o) { return write_fields(o); }

std::vector<Disturbance> robust_goal_box(const Spec& spec, const std::vector<Disturbance>& disturbances) {
  return spec.robust_ranges ? disturbances : robust::with_variation(disturbances, spec.robust_variation.value_or(0.0));
}

tuning::Certifier robust_goal_certifier(const std::vector<Disturbance>& box, const robust::RobustOptions& options) {
  robust::RobustOptions ro = options;
  ro.certify_variation = false;
  return [ro, box](const ClosedLoop& loop) {
    const robust::RobustResult r = robust::check_family(loop, box, ro);
    tuning::Certificate c;
    c.certified = r.verdict == robust::Verdict::robustly_stable;
    c.verdict = robust::to_string(r.verdict);
    c.critical_frequency = r.critical_frequency;
    if (r.worst_case) {
      c.member = r.worst_case->omega;
      c.member_abscissa = r.worst_case->spectral_abscissa;
    }
    return c;
  };
}

}  // namespace rgeso::io
