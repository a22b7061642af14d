#include "tuning/tune.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>

#include "algebra/errors.h"
#include "tuning/global_phase.h"
#include "tuning/tune_steps.h"

namespace rgeso::tuning {

namespace detail {

// Appends an attempt to the result with where its start came from and its effort.
void record(const Context& cx, Result& res, Attempt at, int candidate, std::string origin,
            const std::vector<double>& x0) {
  at.candidate = candidate;
  at.origin = std::move(origin);
  at.start_merit = (*cx.merit)(x0).merit;
  res.iterations += at.iterations;
  res.evaluations += at.evaluations;
  res.attempts.push_back(std::move(at));
}

}  // namespace detail

Result tune(const LoopStructure& structure, const std::vector<Disturbance>& disturbances, const Spec& spec,
            const std::optional<ObserverDesign>& start, const TuningOptions& options, const Certifier& certify) {
  using namespace detail;
  const Clock::time_point t0 = Clock::now();
  options.validate();
  if (spec.has_robust_goal() && !certify)
    throw InvalidArgument("spec.robust_variation", "the robust goal needs a certifier (the robust check of the design)");
  const std::vector<double> omegas = design_frequencies(disturbances, spec.design_frequencies);
  const Problem pb(structure, omegas, spec);
  Result res;
  res.omega_o_max = omega_o_box(structure, spec, omegas, options);

  Context cx;  // not const: the robust goal adds members
  cx.problem = &pb;
  cx.opt = &options;
  cx.lower = pb.lower();
  cx.upper = pb.upper(res.omega_o_max);
  cx.stability_target = -(spec.stability_margin + options.stability_backoff);
  cx.t0 = t0;
  cx.exchange_grid = fixed_hinf_frequencies(spec, omegas, res.omega_o_max, options.global_points_per_decade);
  const Merit merit(pb, cx.exchange_grid, cx.stability_target, options.penalty_per_db);
  cx.merit = &merit;

  // The config's design (when given), then the structured starts (independent of the
  // seed), then the random search's candidates.
  const auto structured = structured_starts(cx, res);
  const auto starts = global_starts(cx, start, res);
  double incumbent = INFINITY;
  auto attempt = [&](const std::vector<double>& x, int k, const char* origin) {
    Attempt at = solve_from(cx, x, incumbent);
    if (at.converged && at.verified) incumbent = std::min(incumbent, at.design.omega_o);
    record(cx, res, std::move(at), k, origin, x);
  };
  if (start && !out_of_time(cx)) attempt(starts.front().first, -1, "config");
  for (std::size_t k = 0; k < structured.size(); ++k)
    if (!out_of_time(cx)) attempt(structured[k], static_cast<int>(k), "structured");
  // With margin goals, when no structured start reached a verified optimum: the best one
  // once more by continuation in the goals' limits.
  if (pb.spec().has_margin_goal() && !structured.empty() && options.goal_steps > 0 && !std::isfinite(incumbent) &&
      !out_of_time(cx))
    if (auto at = goal_continuation(cx, structured.front(), options.goal_steps)) {
      if (at->converged && at->verified) incumbent = std::min(incumbent, at->design.omega_o);
      record(cx, res, std::move(*at), 0, "continuation", structured.front());
    }
  for (const auto& [x, k] : starts)
    if (k >= 0 && !out_of_time(cx)) attempt(x, k, "global");
  // Second pass when no start ended with a verdict: from the same starts, minimise the
  // largest violation (then solve from a feasible minimiser, persisting).
  if (std::none_of(res.attempts.begin(), res.attempts.end(),
                   [](const Attempt& a) { return verdict_code(a.ipopt_code) && a.has_design; })) {
    for (const auto& [x, k] : starts) {
      if (out_of_time(cx)) break;
      record(cx, res, feasibility_attempt(cx, x), k, std::string(k >= 0 ? "global" : "config") + "+feasibility", x);
    }
  }
  role_moves(cx, res);
  // Verified designs but no solve converged at one (all stopped at max_iterations, say):
  // one more solve from the lowest of them, persisting past max_iterations.
  if (lowest_verified(res.attempts) < 0 && !out_of_time(cx)) {
    const int v = lowest_verified(res.attempts, {}, false);
    if (v >= 0) {
      const Attempt& base = res.attempts[static_cast<std::size_t>(v)];
      const std::vector<double> x = pb.variables(base.design);
      const int candidate = base.candidate;
      record(cx, res, solve_from(cx, x, INFINITY, true), candidate, "verified+persist", x);
    }
  }
  res.starts_tried = static_cast<int>(res.attempts.size());
  const bool budget_ended = out_of_time(cx);

  const bool unconverged = choose_design(res, structure, spec, omegas);
  robust_goal(cx, res, certify, structure, spec, omegas);
  res.message = outcome_message(res, unconverged);
  if (budget_ended) mark_budget_ended(res, options);
  res.seconds = seconds_since(t0);
  return res;
}

}  // namespace rgeso::tuning
