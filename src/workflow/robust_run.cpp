#include "workflow/robust_run.h"

#include "workflow/robust_goal.h"

namespace rgeso::workflow {

std::vector<Disturbance> robust_ranges(const std::vector<Disturbance>& disturbances,
                                       const std::optional<double>& variation) {
  return variation ? robust::with_variation(disturbances, *variation) : disturbances;
}

bool RobustRun::ok() const {
  return result.verdict == robust::Verdict::robustly_stable && (!monte_carlo || monte_carlo->all_stable());
}

RobustRun run_robust(const ClosedLoop& loop, const std::vector<Disturbance>& disturbances,
                     const RobustRunOptions& options) {
  RobustRun run;
  run.ranges = robust_ranges(disturbances, options.variation);
  run.result = robust::check_family(loop, run.ranges, options.options);
  robust::RobustOptions sweep_options = options.options;
  sweep_options.certify_variation = false;
  for (double F : options.sweep) {
    robust::RobustResult e = robust::check_family(loop, robust_ranges(disturbances, F), sweep_options);
    e.certified_variation = run.result.certified_variation;
    run.sweep.push_back(std::move(e));
  }
  if (options.perturbation) run.monte_carlo = robust::plant_monte_carlo(loop, *options.perturbation);
  if (options.delay) run.delay = robust::delay_tolerance(loop, options.delay_options);
  return run;
}

robust::RobustResult check_tuned_design(const ClosedLoop& loop, const Spec* spec,
                                        const std::vector<Disturbance>& disturbances,
                                        const std::optional<double>& variation, const robust::RobustOptions& options) {
  const std::vector<Disturbance> box = spec && spec->has_robust_goal() ? robust_goal_box(*spec, disturbances)
                                                                       : robust_ranges(disturbances, variation);
  return robust::check_family(loop, box, options);
}

}  // namespace rgeso::workflow
