#include "workflow/robust_goal.h"

namespace rgeso::workflow {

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

tuning::Certifier certifier_of(const Spec& spec, const std::vector<Disturbance>& disturbances,
                               const robust::RobustOptions& options) {
  if (!spec.has_robust_goal()) return {};
  return robust_goal_certifier(robust_goal_box(spec, disturbances), options);
}

}  // namespace rgeso::workflow
