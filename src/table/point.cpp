#include "table/point.h"

#include "algebra/errors.h"
#include "digital/sampled_tune.h"

namespace rgeso::table {


std::string to_string(PointStatus s) {
  switch (s) {
    case PointStatus::ok: return "ok";
    case PointStatus::failed: return "failed";
    case PointStatus::infeasible: return "infeasible";
    case PointStatus::unstable: return "unstable";
    case PointStatus::spec_violated: return "spec_violated";
    case PointStatus::not_robust: return "not_robust";
    case PointStatus::inconclusive: return "inconclusive";
  }
  return "failed";
}

PointStatus point_status(const PointResult& r) {
  if (!r.loop || !r.analysis) return PointStatus::failed;
  if (r.tuning && r.tuning->status == tuning::Status::failed) return PointStatus::failed;
  if (r.tuning && r.tuning->status == tuning::Status::infeasible) return PointStatus::infeasible;
  if (!r.analysis->poles.stable) return PointStatus::unstable;
  if (!all_satisfied(r.constraints)) return PointStatus::spec_violated;
  if (r.robust && r.robust->verdict == robust::Verdict::not_robust) return PointStatus::not_robust;
  if (r.robust && r.robust->verdict == robust::Verdict::inconclusive) return PointStatus::inconclusive;
  return PointStatus::ok;
}

PointResult evaluate_point(const PointProblem& p) {
  PointResult r;
  r.mode = p.mode;
  if (p.mode == Mode::margins) {
    if (!p.design) throw InvalidArgument("design", "table mode margins needs a design in the config");
    ObserverDesign d = *p.design;
    r.loop.emplace(p.loop, d);
    if (p.sampled) {
      const implementation::SampledAnalysis a =
          digital::analyse_on_sampled_loop(*r.loop, p.spec ? &*p.spec : nullptr, p.resonance_omegas, *p.sampled);
      r.analysis = a.analysis;
      r.constraints = a.constraints;
    } else {
      r.analysis = analyse(*r.loop);
      if (p.spec) r.constraints = evaluate_constraints(*r.loop, *r.analysis, *p.spec, p.resonance_omegas);
    }
  } else {
    if (!p.spec) throw InvalidArgument("spec", "table mode tune needs a spec (the constraints of (52))");
    r.tuning = p.sampled ? digital::tune_on_sampled_loop(p.loop, p.disturbances, *p.spec, *p.sampled, p.design, p.tuning)
                         : tuning::tune(p.loop, p.disturbances, *p.spec, p.design, p.tuning);
    if (r.tuning->has_design) {
      r.loop.emplace(p.loop, r.tuning->design);
      r.analysis = *r.tuning->analysis;
      r.constraints = r.tuning->constraints;
      // As `tune`: the robust check of a stable design with resonances (continuous loops).
      if (!p.sampled && r.loop->has_resonance() && r.analysis->poles.stable)
        r.robust = robust::check_family(*r.loop, p.robust_ranges, p.robust);
    }
  }
  r.status = point_status(r);
  return r;
}

}  // namespace rgeso::table
