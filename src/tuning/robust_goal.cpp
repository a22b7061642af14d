// The robust goal (spec.robust_variation, docs/tuning.md "Goals beyond (52)"): certify
// and re-solve.
#include <algorithm>

#include "tuning/tune_steps.h"

namespace rgeso::tuning::detail {

// Robust goal (spec.robust_variation), as MATLAB's robust systune does it: certify the
// chosen design; while the certificate fails, add its critical member of the box as a
// constraint (an unstable member: Re p <= the stability target; a stable member the
// certificate could not clear: its abscissa pushed to 1.5 times further left, tightened
// again if it comes back) and re-solve from the chosen design. Ends certified, or with
// the status infeasible (the robust goal is not met) after robust_rounds certificates or
// when a re-solve finds no design meeting the rest.
void robust_goal(Context& cx, Result& res, const Certifier& certify, const LoopStructure& structure, const Spec& spec,
                 const std::vector<double>& omegas) {
  if (!spec.has_robust_goal() || !(res.status == Status::optimal || res.status == Status::feasible)) return;
  for (int round = 1; round <= cx.opt->robust_rounds; ++round) {
    const ClosedLoop loop(structure, res.design);
    res.certificate = certify(loop);
    res.robust_rounds = round;
    const Certificate& c = *res.certificate;
    if (c.certified || round == cx.opt->robust_rounds || c.member.empty() || out_of_time(cx)) break;
    FiniteProblem::Member m{c.member, c.member_abscissa >= 0.0 ? cx.stability_target
                                                               : std::min(cx.stability_target, 1.5 * c.member_abscissa)};
    bool known = false;
    for (auto& k : cx.members)
      if (k.omega == m.omega) {
        k.target = std::min(k.target, m.target);
        known = true;
      }
    if (!known) cx.members.push_back(m);
    ++res.robust_members;
    const std::vector<double> x = cx.problem->variables(res.design);
    Attempt at = solve_from(cx, x);
    const bool ok = at.converged && at.verified;
    record(cx, res, std::move(at), res.best_attempt, "robust", x);
    if (!ok) break;
    res.best_attempt = static_cast<int>(res.attempts.size() - 1);
    res.design = res.attempts.back().design;
    const ClosedLoop now(structure, res.design);
    res.analysis = analyse(now);
    res.constraints = evaluate_constraints(now, *res.analysis, spec, omegas);
  }
  const Certificate& c = *res.certificate;
  res.constraints.push_back(robust_constraint(c.certified, c.critical_frequency));
  if (!c.certified) res.status = Status::infeasible;
}

}  // namespace rgeso::tuning::detail
