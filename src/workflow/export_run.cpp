#include "workflow/export_run.h"

#include "algebra/errors.h"
#include "implementation/codegen.h"

namespace rgeso::workflow {

bool ExportRun::ok() const {
  return degradation.ok() && (!rounded || rounded_degradation.ok()) && (!search || search->found);
}

ExportRun run_export(const ClosedLoop& loop, const std::vector<Disturbance>& disturbances, const Spec* spec,
                     const std::vector<double>& resonance_frequencies, implementation::ImplementationOptions options) {
  using namespace rgeso::implementation;
  ExportRun run;
  run.continuous = analyse(loop);
  if (spec) run.continuous_constraints = evaluate_constraints(loop, run.continuous, *spec, resonance_frequencies);
  Requirements req;
  req.spec = spec;
  req.design_frequencies = resonance_frequencies;
  if (options.sampling_frequency_hz) {
    const double wmax = highest_required_frequency(loop, disturbances, run.continuous_constraints);
    const double nyquist = 3.14159265358979323846 * *options.sampling_frequency_hz;
    if (!(nyquist > wmax))
      throw InvalidArgument("implementation.sampling_frequency_hz",
                            "the Nyquist frequency pi f_s = " + format_value(nyquist) +
                                " rad/s must lie above the highest disturbance, resonance and constraint frequency " +
                                format_value(wmax) + " rad/s");
  } else {
    run.search =
        minimum_sampling_frequency(loop, run.continuous, run.continuous_constraints, disturbances, options, req);
    options.sampling_frequency_hz = run.search->sampling_frequency_hz;
  }
  run.options = options;
  run.controller = discretise(loop, 1.0 / *options.sampling_frequency_hz, options);
  run.sampled = analyse_sampled(loop, run.continuous, run.controller, spec, resonance_frequencies);
  run.degradation = compare(run.continuous, run.continuous_constraints, run.sampled);
  if (options.precision == Precision::single_precision) {
    const DiscreteController rounded = rounded_to_float(run.controller);
    run.rounded = analyse_sampled(loop, run.continuous, rounded, spec, resonance_frequencies);
    run.rounded_degradation = compare(run.continuous, run.continuous_constraints, *run.rounded);
    run.shifts = float_section_shifts(run.controller);
  }
  run.section_form = resolve_section_form(run.controller, options.precision, options.section_form);
  return run;
}

}  // namespace rgeso::workflow
