// Continuation in the margin goals' limits (docs/tuning.md, "The structured phase").
#include <cmath>
#include <optional>

#include "tuning/tune_steps.h"

namespace rgeso::tuning::detail {

namespace {

// The spec's limit of a margin goal (nullptr for a kind that is not one).
std::optional<double>* goal_limit(Spec& s, ConstraintKind k) {
  switch (k) {
    case ConstraintKind::phase_margin: return &s.phase_margin_min_deg;
    case ConstraintKind::gain_margin: return &s.gain_margin_min_db;
    case ConstraintKind::modulus_margin: return &s.modulus_margin_min;
    case ConstraintKind::delay_margin: return &s.delay_margin_min_s;
    case ConstraintKind::disk_margin: return &s.disk_margin_min;
    default: return nullptr;
  }
}

}  // namespace

// Continuation in the margin goals' limits (docs/tuning.md, "The structured phase"):
// from x0, (52) is solved without the goals; every goal its optimum misses starts at the
// margin that design has and is tightened to the spec's limit in `steps` warm-started
// solves, the last on the real problem. Returns that last attempt (the effort of all
// the solves in it), or nothing when a step ends without a converged design.
std::optional<Attempt> goal_continuation(const Context& cx, const std::vector<double>& x0, int steps) {
  const Problem& pb = *cx.problem;
  Spec bare = pb.spec();
  for (ConstraintKind k : {ConstraintKind::phase_margin, ConstraintKind::gain_margin, ConstraintKind::modulus_margin,
                           ConstraintKind::delay_margin, ConstraintKind::disk_margin})
    *goal_limit(bare, k) = std::nullopt;
  const Problem pb52(pb.structure(), pb.omegas(), bare);
  Context c52 = cx;
  c52.problem = &pb52;
  Attempt at = solve_from(c52, x0);
  if (!(at.converged && at.has_design)) return std::nullopt;
  // Where the goals start: the margins of the (52) optimum, for the goals it misses.
  const ClosedLoop loop(pb.structure(), at.design);
  std::vector<std::pair<ConstraintKind, double>> from;
  for (const ConstraintValue& c : margin_constraints(analyse(loop), pb.spec()))
    if (goal_limit(bare, c.kind) && !c.satisfied && std::isfinite(c.value) && c.value > 0.0)
      from.emplace_back(c.kind, c.value);
  int iterations = at.iterations, evaluations = at.evaluations;
  for (int step = 1; step <= steps && !out_of_time(cx); ++step) {
    Spec sk = pb.spec();
    for (const auto& [kind, v] : from) {
      const double limit = **goal_limit(sk, kind);
      *goal_limit(sk, kind) = v + (limit - v) * step / steps;
    }
    const Problem pbk(pb.structure(), pb.omegas(), sk);
    Context ck = cx;
    if (step < steps) ck.problem = &pbk;  // the last step is the real problem
    const std::vector<double> x = pb.variables(at.design);
    at = solve_from(ck, x);
    at.start_omega_o = std::exp(x0[0]);
    iterations += at.iterations;
    evaluations += at.evaluations;
    at.iterations = iterations;
    at.evaluations = evaluations;
    if (!(at.converged && at.has_design)) return step == steps ? std::optional<Attempt>(at) : std::nullopt;
  }
  return at;
}

}  // namespace rgeso::tuning::detail
