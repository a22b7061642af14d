// The steps of one tuning run (docs/tuning.md, "The method"), shared by the files of
// tuning::tune: exchange.cpp (one start's local phase), starts.cpp (box, fixed set,
// global, structured and role-move starts), continuation.cpp (the margin goals' limits
// tightened in steps), design_choice.cpp (the reported design and the outcome line),
// robust_goal.cpp (certify and re-solve) and tune.cpp (the run in order). Internal to
// the tuning area: listed with its sources, not installed.
#pragma once

#include <chrono>
#include <cmath>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "tuning/global_phase.h"
#include "tuning/local_solver.h"
#include "tuning/problem.h"
#include "tuning/tune.h"

namespace rgeso::tuning::detail {

using Clock = std::chrono::steady_clock;

inline double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

inline std::string fmt(double x) {
  std::ostringstream o;
  o.precision(6);
  o << x;
  return o.str();
}

// Ipopt codes that are a verdict on the problem (converged, or local infeasibility).
inline bool verdict_code(int code) { return code == 0 || code == 1 || code == 2; }

// What every step of one tuning run shares: problem, options, merit, box, fixed H-inf set.
struct Context {
  const Problem* problem;
  const TuningOptions* opt;
  const Merit* merit = nullptr;
  std::vector<double> lower, upper, exchange_grid;
  double stability_target;
  Clock::time_point t0;
  std::vector<FiniteProblem::Member> members;  // robust goal: critical members added so far
};

// The wall-time budget of the whole run (tuning.max_seconds) is spent.
inline bool out_of_time(const Context& cx) {
  return seconds_since(cx.t0) >= cx.opt->max_seconds || cx.opt->stop_requested();
}

// exchange.cpp
// The finite problem every local solve shares (S_i, P_i, M on the fixed set, pole peaks,
// stability, box).
FiniteProblem finite_problem(const Context& cx);
// One start: exchange rounds, then the re-check; abandoned 10 % above `incumbent`.
Attempt solve_from(const Context& cx, const std::vector<double>& x0, double incumbent = INFINITY,
                   bool persist = false);
// The second pass from x0 when no start gave a verdict: the least largest violation.
Attempt feasibility_attempt(const Context& cx, const std::vector<double>& x0);

// tune.cpp
// Appends an attempt to the result with where its start came from and its effort.
void record(const Context& cx, Result& res, Attempt at, int candidate, std::string origin,
            const std::vector<double>& x0);

// starts.cpp
double omega_o_box(const LoopStructure& structure, const Spec& spec, const std::vector<double>& omegas,
                   const TuningOptions& options);
std::vector<double> fixed_hinf_frequencies(const Spec& spec, const std::vector<double>& omegas, double omega_o_max,
                                           int per_decade);
// Starting points with their candidate index (-1: the config's design).
using Starts = std::vector<std::pair<std::vector<double>, int>>;
Starts global_starts(const Context& cx, const std::optional<ObserverDesign>& start, Result& res);
std::vector<std::vector<double>> structured_starts(const Context& cx, Result& res);
void role_moves(const Context& cx, Result& res);

// continuation.cpp
std::optional<Attempt> goal_continuation(const Context& cx, const std::vector<double>& x0, int steps);

// design_choice.cpp
// Lowest w_o among the converged (with `converged_only`) and verified attempts not in
// `skip`; -1 if none.
int lowest_verified(const std::vector<Attempt>& attempts, const std::vector<std::size_t>& skip = {},
                    bool converged_only = true);
// Sets res's status, design, analysis and constraints; true when no solve ended with a verdict.
bool choose_design(Result& res, const LoopStructure& structure, const Spec& spec, const std::vector<double>& omegas);
std::string outcome_message(const Result& res, bool unconverged);
void mark_budget_ended(Result& res, const TuningOptions& opt);

// robust_goal.cpp
void robust_goal(Context& cx, Result& res, const Certifier& certify, const LoopStructure& structure, const Spec& spec,
                 const std::vector<double>& omegas);

}  // namespace rgeso::tuning::detail
