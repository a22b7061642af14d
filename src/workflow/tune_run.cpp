#include "workflow/tune_run.h"

#include <chrono>

#include "implementation/codegen.h"
#include "workflow/robust_goal.h"

namespace rgeso::workflow {

tuning::Result run_tuner(const TuneRequest& request) {
  const tuning::Certifier certify = certifier_of(request.spec, request.disturbances, request.robust.options);
  tuning::Result r = tuning::tune(request.loop, request.disturbances, request.spec, request.start, request.tuning, certify);
  if (request.on_tuned) request.on_tuned(r);
  return r;
}

namespace {

TuneRun tune_on_sampled_loop(const TuneRequest& q) {
  digital::check_sampled_spec(q.spec);
  TuneRun run;
  run.on_sampled_loop = true;
  TuneRequest tuner = q;
  tuner.robust.options = {};  // no robust goal on the sampled loop (check_sampled_spec)
  run.continuous = run_tuner(tuner);
  if (!run.continuous.has_design) return run;
  if (!q.auto_rate) {
    run.sampled = digital::tune_sampled(q.loop, q.disturbances, q.spec, *q.sampled, run.continuous, q.tuning);
    return run;
  }
  run.search = digital::minimum_tuned_sampling_frequency(q.loop, q.disturbances, q.spec, *q.sampled, run.continuous,
                                                         q.tuning);
  run.sampled = run.search->best;
  return run;
}

}  // namespace

TuneRun run_tune(TuneRequest request) {
  const auto t0 = std::chrono::steady_clock::now();
  if (request.sampled) return tune_on_sampled_loop(request);
  TuneRun run;
  TuneRequest tuner = request;
  const double budget = request.tuning.max_seconds;
  if (request.loop.observer == ObserverType::rgeso) tuner.tuning.max_seconds = kTunerShare * budget;
  run.continuous = run_tuner(tuner);
  if (!run.continuous.has_design) return run;
  robust::RobustOptions check = request.robust.options;
  check.deadline =
      t0 + std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(budget));
  const ClosedLoop loop(request.loop, run.continuous.design);
  if (loop.has_resonance() && run.continuous.analysis->poles.stable)
    // With a robust goal the check is over the goal's box.
    run.robust = check_tuned_design(loop, &request.spec, request.disturbances, request.robust.variation, check);
  return run;
}

bool TuneRun::ok() const {
  if (on_sampled_loop) return sampled && sampled->verified() && (!search || search->found);
  const tuning::Result& r = continuous;
  if (!r.has_design) return false;
  const bool verified = r.status == tuning::Status::optimal || r.status == tuning::Status::feasible ||
                        r.status == tuning::Status::budget_ended;
  const bool robust_ok = !robust || robust->verdict == robust::Verdict::robustly_stable;
  return verified && r.analysis->poles.stable && all_satisfied(r.constraints) && robust_ok;
}

ExportRun export_view(const digital::SampledResult& r, implementation::ImplementationOptions opt) {
  ExportRun run;
  opt.sampling_frequency_hz = r.sampling_frequency_hz;
  run.options = opt;
  run.continuous = r.continuous;
  run.continuous_constraints = r.continuous_constraints;
  run.controller = r.controller;
  run.sampled = r.sampled;
  run.degradation = implementation::compare(r.continuous, r.continuous_constraints, r.sampled);
  run.section_form = implementation::resolve_section_form(run.controller, opt.precision, opt.section_form);
  return run;
}

}  // namespace rgeso::workflow
