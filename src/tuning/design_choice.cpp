// The choice of the reported design among the attempts, and the one-line outcome
// (docs/tuning.md, "Statuses and exit codes").
#include <algorithm>
#include <sstream>

#include "tuning/tune_steps.h"

namespace rgeso::tuning::detail {

namespace {

// Least re-checked violation among the attempts with a design (and, with `verdict_only`,
// that Ipopt ended with a verdict); -1 if none.
int least_violating(const std::vector<Attempt>& attempts, bool verdict_only) {
  int best = -1;
  for (std::size_t i = 0; i < attempts.size(); ++i) {
    const Attempt& a = attempts[i];
    if (!a.has_design || (verdict_only && !verdict_code(a.ipopt_code))) continue;
    if (best < 0 || a.violation < attempts[static_cast<std::size_t>(best)].violation) best = static_cast<int>(i);
  }
  return best;
}

// Every constraint but the robust goal holds.
bool all_satisfied_but_robust(const std::vector<ConstraintValue>& cs) {
  for (const auto& c : cs)
    if (!c.satisfied && c.kind != ConstraintKind::robust) return false;
  return true;
}

// The goals beyond (52) among `cs`, comma-separated; with `binding_only`, those violated
// or active.
std::string goal_names(const std::vector<ConstraintValue>& cs, bool binding_only) {
  std::string out;
  for (const auto& c : cs) {
    const bool goal = c.kind == ConstraintKind::phase_margin || c.kind == ConstraintKind::gain_margin ||
                      c.kind == ConstraintKind::modulus_margin || c.kind == ConstraintKind::delay_margin ||
                      c.kind == ConstraintKind::disk_margin || c.kind == ConstraintKind::robust;
    if (!goal || (binding_only && c.satisfied && !c.active)) continue;
    out += (out.empty() ? "" : ", ") + to_string(c.kind);
  }
  return out;
}

}  // namespace

// Lowest w_o among the converged (with `converged_only`) and verified attempts not in
// `skip`; -1 if none.
int lowest_verified(const std::vector<Attempt>& attempts, const std::vector<std::size_t>& skip, bool converged_only) {
  int best = -1;
  for (std::size_t i = 0; i < attempts.size(); ++i) {
    const Attempt& a = attempts[i];
    if (!(a.verified && a.has_design && (a.converged || !converged_only)) ||
        std::find(skip.begin(), skip.end(), i) != skip.end())
      continue;
    if (best < 0 || a.design.omega_o < attempts[static_cast<std::size_t>(best)].design.omega_o)
      best = static_cast<int>(i);
  }
  return best;
}

// Best verified optimum; otherwise the lowest verified design of an attempt that did not
// converge (feasible); otherwise the least-violating design among the attempts Ipopt
// ended with a verdict (converged or locally infeasible); otherwise the least-violating
// re-checked design at all: the spec was not met by any, which is an answer
// (infeasible, with a note that no solve converged), not a numerical failure; otherwise
// failure. Returns true in that no-verdict case.
bool choose_design(Result& res, const LoopStructure& structure, const Spec& spec, const std::vector<double>& omegas) {
  int best = lowest_verified(res.attempts);
  bool unconverged = false;
  if (best >= 0) {
    res.status = Status::optimal;
  } else if ((best = lowest_verified(res.attempts, {}, false)) >= 0) {
    res.status = Status::feasible;  // verified, but no solve converged: not a proven local optimum
  } else {
    best = least_violating(res.attempts, true);
    if (best < 0) {
      best = least_violating(res.attempts, false);
      unconverged = best >= 0;
    }
    res.status = best >= 0 ? Status::infeasible : Status::failed;
  }
  res.best_attempt = best;
  if (best >= 0) {
    const Attempt& a = res.attempts[static_cast<std::size_t>(best)];
    res.has_design = true;
    res.design = a.design;
    const ClosedLoop loop(structure, a.design);
    res.analysis = analyse(loop);
    res.constraints = evaluate_constraints(loop, *res.analysis, spec, omegas);
  }
  return unconverged;
}

// The one-line outcome: the optimum, every violation of the least-violating design, or
// the codes of the failed solves.
std::string outcome_message(const Result& res, bool unconverged) {
  std::ostringstream m;
  if (res.status == Status::optimal) {
    m << "optimal: omega_o = " << fmt(res.design.omega_o) << " rad/s, every constraint of (52)"
      << (goal_names(res.constraints, false).empty() ? "" : " and every goal (" + goal_names(res.constraints, false) + ")")
      << " re-checked";
    if (res.certificate) m << "; certified robustly_stable after " << res.robust_rounds << " robust round(s)";
  } else if (res.status == Status::feasible) {
    m << "feasible: omega_o = " << fmt(res.design.omega_o) << " rad/s meets every constraint of (52)"
      << (goal_names(res.constraints, false).empty() ? "" : " and every goal (" + goal_names(res.constraints, false) + ")")
      << " re-checked, but no local solve converged (last codes:";
    for (const auto& a : res.attempts)
      if (a.verified) m << " " << a.ipopt_status;
    m << "): a verified design, not a proven local optimum";
    if (res.certificate) m << "; certified robustly_stable after " << res.robust_rounds << " robust round(s)";
  } else if (res.status == Status::infeasible && res.certificate && all_satisfied_but_robust(res.constraints)) {
    m << "infeasible: omega_o = " << fmt(res.design.omega_o) << " rad/s meets (52) and the margin goals but is not certified robustly_stable ("
      << res.certificate->verdict << ") after " << res.robust_rounds << " robust round(s) adding " << res.robust_members
      << " critical member(s); binding goals: robust";
  } else if (res.status == Status::infeasible) {
    m << "infeasible: no start reached a design meeting (52) with omega_o <= " << fmt(res.omega_o_max)
      << " rad/s (tuning.omega_o_max); least-violating design violates";
    for (const auto& c : res.constraints)
      if (!c.satisfied) {
        m << " " << to_string(c.kind);
        if (c.index >= 0) m << "[" << c.index << "]";
        m << " by " << fmt(c.kind == ConstraintKind::stability ? c.value - c.limit : c.violation)
          << (c.in_db ? " dB" : "");
      }
    if (!goal_names(res.constraints, true).empty()) m << "; binding goals: " << goal_names(res.constraints, true);
    if (unconverged) m << " (no solve converged: this is the least violation found, not a proven minimum)";
  } else {
    m << "failed: no local solve ended with a verdict (codes:";
    for (const auto& a : res.attempts) m << " " << (a.ipopt_status.empty() ? std::string("exception") : a.ipopt_status);
    m << "; global phase " << res.global_status << ")";
  }
  return m.str();
}

// When tuning.max_seconds ended before the search did: status budget_ended, and the
// message says what the design is (the best verified so far, or the least-violating
// one, or none), followed by the outcome the search had reached.
void mark_budget_ended(Result& res, const TuningOptions& opt) {
  res.budget_ended = true;
  const std::string reached = res.message;
  std::ostringstream m;
  if (opt.stop_requested())
    m << "budget_ended: stopped by the caller (tuning stop) after " << res.attempts.size() << " local solve(s); ";
  else
    m << "budget_ended: the time budget (tuning.max_seconds) ended after " << fmt(opt.max_seconds) << " s and "
      << res.attempts.size() << " local solve(s); ";
  if (res.status == Status::optimal || res.status == Status::feasible)
    m << "best verified design so far (omega_o = " << fmt(res.design.omega_o)
      << " rad/s, every constraint re-checked), not proven the lowest";
  else if (res.status == Status::infeasible)
    m << "no verified design yet; the least-violating design so far is reported";
  else
    m << "no design yet";
  m << " (search so far: " << reached << ")";
  res.status = Status::budget_ended;
  res.message = m.str();
}

}  // namespace rgeso::tuning::detail
