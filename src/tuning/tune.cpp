#include "tuning/tune.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <sstream>

#include "algebra/errors.h"
#include "algebra/scalar_solvers.h"
#include "lti/frequency_response.h"
#include "lti/log_grid.h"
#include "tuning/global_phase.h"
#include "tuning/local_solver.h"
#include "tuning/problem.h"

namespace rgeso::tuning {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

std::string fmt(double x) {
  std::ostringstream o;
  o.precision(6);
  o << x;
  return o.str();
}

// Ipopt codes that are a verdict on the problem (converged, or local infeasibility).
bool verdict_code(int code) { return code == 0 || code == 1 || code == 2; }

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
bool out_of_time(const Context& cx) { return seconds_since(cx.t0) >= cx.opt->max_seconds; }

// Summed re-checked violation (dB; rad/s for stability); each violated constraint adds at
// least 1e-9, so a design missing a constraint never ties one that meets them all.
double violation_sum(const std::vector<ConstraintValue>& cs) {
  double v = 0.0;
  for (const auto& c : cs)
    if (!c.satisfied) v += c.violation + 1e-9;
  return v;
}

// The independent re-check of an attempt's design: a fresh analysis and every
// constraint of (52) evaluated on it.
void recheck(const Problem& pb, Attempt& at) {
  const ClosedLoop loop(pb.structure(), at.design);
  const LoopAnalysis a = analyse(loop);
  const auto cs = evaluate_constraints(loop, a, pb.spec(), pb.omegas());
  at.verified = all_satisfied(cs);
  at.violation = violation_sum(cs);
}

// M of (52) at one frequency; track > 0 makes it a tracked peak (problem.h).
GainPoint hinf_point(const Problem& pb, double w, double track) {
  return {ConstraintKind::hinf, -1, w, pb.hinf_db(), track};
}

// The parts of the finite problem every local solve shares: S_i, P_i and M on the fixed
// frequency set, the pole peaks, stability, the box.
FiniteProblem finite_problem(const Context& cx) {
  const Problem& pb = *cx.problem;
  FiniteProblem fp;
  fp.problem = &pb;
  fp.gains = pb.point_constraints();
  if (pb.has_hinf())
    for (double w : cx.exchange_grid) fp.gains.push_back(hinf_point(pb, w, 0.0));
  fp.backoff_db = cx.opt->backoff_db;
  fp.stability = true;
  fp.pole_peaks = pb.has_hinf();
  fp.stability_target = cx.stability_target;
  fp.lower = cx.lower;
  fp.upper = cx.upper;
  fp.members = cx.members;
  return fp;
}

// Adds the effort and the verdict of one local solve to an attempt.
void add_solve(Attempt& at, const LocalResult& lr) {
  at.iterations += lr.iterations;
  at.evaluations += lr.evaluations;
  at.ipopt_code = lr.code;
  at.ipopt_status = lr.status;
  at.converged = lr.converged;
}

// Exchange method: a verified peak within 0.2 bracket half-widths of a tracked point
// re-centres it (widening its bracket if needed); any other becomes a new tracked point.
void track(const Problem& pb, std::vector<GainPoint>& tracked, const GainPeak& pk) {
  for (GainPoint& t : tracked)
    if (std::abs(std::log(pk.frequency / t.frequency)) < 0.2 * t.track) {
      t.frequency = pk.frequency;
      t.track = std::max(t.track, pk.halfwidth);
      return;
    }
  tracked.push_back(hinf_point(pb, pk.frequency, pk.halfwidth));
}

// A solve that ended at a solution of its finite problem (converged), or was stopped on
// purpose (abandoned above the incumbent, or a feasible point asked for): not a
// failure to fall back from.
bool lr_solved(const LocalResult& lr) {
  return lr.converged || lr.status == "User_Requested_Stop" || lr.status == "Feasible_Point_Found";
}

// One Ipopt solve of fp from x within `seconds`. With `persist` (the second pass, when no start gave a
// verdict) it keeps going from the last iterate while Ipopt stops at max_iterations:
// its restoration phase needs more iterations to prove local infeasibility than a
// warm-started solve needs to converge.
LocalResult solve_persisting(const Context& cx, const FiniteProblem& fp, const std::vector<double>& x, double seconds,
                             bool persist) {
  const TuningOptions& opt = *cx.opt;
  LocalResult lr = solve_local(fp, x, opt, seconds);
  for (int more = 0; persist && more < opt.persist_solves && lr.code == -1 && !lr.x.empty(); ++more) {
    const int it = lr.iterations, ev = lr.evaluations;
    lr = solve_local(fp, lr.x, opt, opt.max_seconds - seconds_since(cx.t0));
    lr.iterations += it;
    lr.evaluations += ev;
  }
  return lr;
}

// The margin goals' part of the exchange (docs/tuning.md, "Goals"): tracked points of
// |S| (modulus margin) and |S - 1/2| (disk margin), like M's peaks, and the PM/GM/DM
// goals at the crossings of the real margins, found again at every round.
struct GoalExchange {
  const Problem* pb;
  std::vector<GainPoint> tracked;       // modulus_margin / disk_margin points
  std::vector<CrossingGoal> crossings;  // at the crossings of the last analysis

  // Internal limit (dB) of a sensitivity kind: 20 log10 |S| <= -20 log10 m, |S - 1/2| <= 1/alpha.
  double limit_db(ConstraintKind k) const {
    const Spec& sp = pb->spec();
    return -20.0 * std::log10(k == ConstraintKind::modulus_margin ? *sp.modulus_margin_min : *sp.disk_margin_min);
  }
  std::vector<ConstraintKind> kinds() const {
    std::vector<ConstraintKind> k;
    if (pb->spec().modulus_margin_min) k.push_back(ConstraintKind::modulus_margin);
    if (pb->spec().disk_margin_min) k.push_back(ConstraintKind::disk_margin);
    return k;
  }
  void add(ConstraintKind k, double w, double halfwidth) {
    for (GainPoint& t : tracked)
      if (t.kind == k && std::abs(std::log(w / t.frequency)) < 0.2 * t.track) {
        t.frequency = w;
        t.track = std::max(t.track, halfwidth);
        return;
      }
    tracked.push_back({k, -1, w, limit_db(k), halfwidth, follows(k)});
  }
  // Whether a point of kind k follows its peak beyond its bracket (GainPoint::follow):
  // |S - 1/2| points always; |S| points when the spec has no crossing goal (PM, GM, DM).
  // With crossing goals the constraints at the re-found crossings hold the crossover, and
  // following |S| as well made the structured starts of vcm_tune_margins.json wander (the
  // seed test fell to 1 of 10); without them fixed |S| brackets let a solve move w_o past
  // the peak (modulus margin 0.3 on vcm_tune.json: infeasible instead of 4516 rad/s).
  bool follows(ConstraintKind k) const {
    if (k == ConstraintKind::disk_margin) return true;
    const Spec& sp = pb->spec();
    return k == ConstraintKind::modulus_margin && !sp.phase_margin_min_deg && !sp.gain_margin_min_db &&
           !sp.delay_margin_min_s;
  }
  // Peaks above the internal limit minus `below` dB become tracked points; returns how many.
  int add_peaks(const ClosedLoop& loop, double below) {
    int added = 0;
    for (ConstraintKind k : kinds())
      for (const auto& pk : response_peaks_above(loop, k, limit_db(k) - below)) {
        add(k, pk.frequency, pk.halfwidth);
        ++added;
      }
    return added;
  }
  // The real margins of x's loop (analyse, as the re-check): the crossing goals at every
  // crossing, and a violated modulus / disk margin's peak added as a point. True when every
  // margin goal holds.
  bool check(const ClosedLoop& loop) {
    for (GainPoint& t : tracked) Problem::point_gain_db(loop, t, nullptr, &t.frequency);
    if (!pb->spec().has_margin_goal()) return true;
    const LoopAnalysis a = analyse(loop);
    crossings = pb->crossing_goals(a.margins);
    bool ok = true;
    for (const ConstraintValue& c : margin_constraints(a, pb->spec())) {
      if (c.satisfied) continue;
      ok = false;
      if ((c.kind == ConstraintKind::modulus_margin || c.kind == ConstraintKind::disk_margin) && c.frequency > 0.0 &&
          std::isfinite(c.frequency))
        add(c.kind, c.frequency, 2e-3);
    }
    return ok;
  }
};

// Exchange rounds from x (semi-infinite M and margin goals): solve on the fixed set plus the tracked
// peaks, search the verified |G_d^y| for peaks above the internal limit, track them,
// check the real margins (GoalExchange), solve again, until nothing is found. Returns the
// last iterate; `at` gets the effort.
std::vector<double> exchange(const Context& cx, FiniteProblem fp, std::vector<double> x, bool persist, Attempt& at) {
  const Problem& pb = *cx.problem;
  const TuningOptions& opt = *cx.opt;
  const std::vector<GainPoint> fixed = fp.gains;
  const double internal = pb.hinf_db() - opt.backoff_db;
  std::vector<GainPoint> tracked;
  GoalExchange goals{&pb, {}, {}};
  if (pb.has_hinf()) {
    for (const auto& pk : gdy_peaks_above(pb.loop(x), internal - 6.0)) track(pb, tracked, pk);
    ++at.evaluations;
  }
  bool start_ok = true;  // the start meets the real goals (and, below, everything else)
  if (pb.spec().has_margin_goal()) {
    const ClosedLoop loop0 = pb.loop(x);
    goals.add_peaks(loop0, 6.0);
    start_ok = goals.check(loop0);
  }
  // A start that meets every constraint (the finite problem on the initial set, no
  // verified M peak above the internal limit, the real margins) is the fallback of a
  // round whose solve from the last iterate ends without a solution: the exchange's
  // points are met there, so the solve from it starts feasible (docs/tuning.md,
  // "Exchange from a feasible start").
  // The fixed points plus the tracked ones (M's and the goals') and the crossing goals.
  const auto assemble = [&] {
    fp.gains = fixed;
    fp.gains.insert(fp.gains.end(), tracked.begin(), tracked.end());
    fp.gains.insert(fp.gains.end(), goals.tracked.begin(), goals.tracked.end());
    fp.crossings = goals.crossings;
  };
  std::optional<std::vector<double>> x_ok;
  if (start_ok) {
    assemble();
    std::vector<double> g;
    fp.evaluate(x, g, nullptr);
    const bool finite_ok = std::all_of(g.begin(), g.end(), [](double v) { return v <= 1e-6; });
    if (finite_ok && (!pb.has_hinf() || gdy_peaks_above(pb.loop(x), internal + opt.exchange_tolerance_db).empty()))
      x_ok = x;
    ++at.evaluations;
  }
  for (int round = 1; round <= opt.exchange_rounds; ++round) {
    assemble();
    const double left = opt.max_seconds - seconds_since(cx.t0);
    if (left <= 0.0) {
      at.error = "time budget (max_seconds) exhausted";
      break;
    }
    LocalResult lr = solve_persisting(cx, fp, x, left, persist);
    at.exchange_rounds = round;
    if (x_ok && *x_ok != x && !lr_solved(lr) && !out_of_time(cx)) {
      LocalResult again = solve_persisting(cx, fp, *x_ok, opt.max_seconds - seconds_since(cx.t0), persist);
      again.iterations += lr.iterations;
      again.evaluations += lr.evaluations;
      if (!again.x.empty() && (lr_solved(again) || lr.x.empty())) {
        lr = std::move(again);
      } else {
        lr.iterations = again.iterations;
        lr.evaluations = again.evaluations;
      }
    }
    add_solve(at, lr);
    if (lr.x.empty()) break;
    x = lr.x;
    at.has_design = true;
    if (!(pb.has_hinf() || pb.spec().has_margin_goal()) || !verdict_code(lr.code)) break;
    const ClosedLoop loop = pb.loop(x);
    // Re-centre the tracked peaks on where they are now, then look for new ones.
    for (GainPoint& t : tracked) Problem::point_gain_db(loop, t, nullptr, &t.frequency);
    const auto peaks = pb.has_hinf() ? gdy_peaks_above(loop, internal + opt.exchange_tolerance_db) : std::vector<GainPeak>{};
    ++at.evaluations;
    const bool goals_met = goals.check(loop) && goals.add_peaks(loop, -opt.exchange_tolerance_db) == 0;
    if (peaks.empty() && goals_met) break;
    if (round == opt.exchange_rounds) {
      at.converged = false;
      at.error = goals_met ? "exchange did not settle within exchange_rounds"
                           : "the margin goals' re-check still fails after exchange_rounds";
      break;
    }
    for (const auto& pk : peaks) track(pb, tracked, pk);
  }
  at.hinf_points = pb.has_hinf() ? static_cast<int>(cx.exchange_grid.size() + tracked.size()) : 0;
  return x;
}

// One start: Ipopt with exchange rounds until the verified peak of |G_d^y| is within the
// internal limit, then the independent re-check. A start still 10 % above `incumbent`
// (the best verified w_o) after 15 iterations is abandoned.
Attempt solve_from(const Context& cx, const std::vector<double>& x0, double incumbent = INFINITY, bool persist = false) {
  const Problem& pb = *cx.problem;
  Attempt at;
  at.start_omega_o = std::exp(x0[0]);
  try {
    FiniteProblem fp = finite_problem(cx);
    if (std::isfinite(incumbent)) fp.abandon_above = std::log(incumbent) + 0.1;
    const std::vector<double> x = exchange(cx, fp, x0, persist, at);
    if (at.has_design) {
      at.design = pb.design(x);
      recheck(pb, at);
      ++at.evaluations;
    }
  } catch (const std::exception& e) {
    at.error = e.what();
    at.converged = false;
    at.verified = false;
    at.has_design = false;
  }
  return at;
}

// When no start gave a verdict: minimise the largest violation of the finite problem
// from x0. A feasible minimiser (max violation <= 1e-6) is handed to an ordinary solve;
// an infeasible one is a verdict on its own (locally infeasible) and the least-violating
// design of that start.
Attempt feasibility_attempt(const Context& cx, const std::vector<double>& x0) {
  const Problem& pb = *cx.problem;
  const TuningOptions& opt = *cx.opt;
  Attempt at;
  at.start_omega_o = std::exp(x0[0]);
  try {
    FiniteProblem fp = finite_problem(cx);
    if (pb.has_hinf())
      for (const auto& pk : gdy_peaks_above(pb.loop(x0), pb.hinf_db() - opt.backoff_db - 6.0))
        fp.gains.push_back(hinf_point(pb, pk.frequency, pk.halfwidth));
    const LocalResult lr = minimise_violation(fp, x0, opt, opt.max_seconds - seconds_since(cx.t0));
    if (!lr.x.empty() && lr.converged && lr.max_constraint <= 1e-6) {
      Attempt a = solve_from(cx, lr.x, INFINITY, true);
      a.start_omega_o = at.start_omega_o;
      a.iterations += lr.iterations;
      a.evaluations += lr.evaluations;
      return a;
    }
    add_solve(at, lr);
    at.exchange_rounds = 1;
    at.hinf_points = static_cast<int>(fp.gains.size() - pb.point_constraints().size());
    at.converged = false;  // a minimiser of the violation, not a solution of (52)
    if (lr.x.empty()) return at;
    at.has_design = true;
    at.design = pb.design(lr.x);
    at.error = "least-violating point: largest violation " + fmt(lr.max_constraint) + " (internal units)";
    recheck(pb, at);
  } catch (const std::exception& e) {
    at.error = e.what();
    at.has_design = false;
  }
  return at;
}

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

// The upper end of the w_o box. A GESO has only w_o to reject the narrow-band
// disturbances with, and needs far more bandwidth than an RGESO (Table 4: up to 1e6
// rad/s for 600 rad/s), so its default box is wider.
double omega_o_box(const LoopStructure& structure, const Spec& spec, const std::vector<double>& omegas,
                   const TuningOptions& options) {
  double wmax = spec.omega_min;
  for (double w : omegas) wmax = std::max(wmax, w);
  const double box_factor = structure.observer == ObserverType::geso ? 1e4 : 100.0;
  const double top = options.omega_o_max > 0.0 ? options.omega_o_max : box_factor * wmax;
  if (!(top > spec.omega_min))
    throw InvalidArgument("tuning.omega_o_max",
                          "must exceed spec.omega_min (" + fmt(spec.omega_min) + "), got " + fmt(top));
  return top;
}

// Fixed H-inf frequency set of the merit, SLSQP and Ipopt: a log grid over
// [w_min/10, 10 w_o,max] plus the flanks of every resonance, where the spillover peaks
// of R sit. One set for all three, so a polished start is feasible for Ipopt too.
std::vector<double> fixed_hinf_frequencies(const Spec& spec, const std::vector<double>& omegas, double omega_o_max,
                                           int per_decade) {
  double wlo = spec.omega_min;
  for (double w : omegas) wlo = std::min(wlo, w);
  std::vector<double> set = log_grid(0.1 * wlo, 10.0 * omega_o_max, per_decade);
  for (double w : omegas)
    for (double f : {0.005, 0.01, 0.02, 0.04, 0.08, 0.15, 0.3}) {
      set.push_back(w * (1.0 - f));
      set.push_back(w * (1.0 + f));
    }
  std::sort(set.begin(), set.end());
  return set;
}

// Global phase: the starting points of the local phase, each with its candidate index
// (-1: the config's design, tried first when given). Fills res's global-phase effort.
using Starts = std::vector<std::pair<std::vector<double>, int>>;
Starts global_starts(const Context& cx, const std::optional<ObserverDesign>& start, Result& res) {
  const Problem& pb = *cx.problem;
  std::vector<double> x_start;
  std::vector<std::vector<double>> extra;
  if (start) {
    x_start = pb.variables(*start);
    for (std::size_t i = 0; i < x_start.size(); ++i) x_start[i] = std::min(std::max(x_start[i], cx.lower[i]), cx.upper[i]);
    extra.push_back(x_start);
  }
  // SLSQP polishes on the same finite problem as Ipopt's first round.
  const GlobalResult gr = global_phase(pb, *cx.merit, finite_problem(cx), cx.lower, cx.upper, extra, *cx.opt);
  res.global_evaluations = gr.evaluations;
  res.global_code = gr.code;
  res.global_status = gr.status;
  res.global_seconds = gr.seconds;
  res.evaluations += gr.evaluations;
  Starts starts;
  if (start) starts.push_back({x_start, -1});
  for (std::size_t k = 0; k < gr.candidates.size(); ++k)
    if (!start || gr.candidates[k].x != x_start) starts.push_back({gr.candidates[k].x, static_cast<int>(k)});
  return starts;
}

// The structured phase (docs/tuning.md): the role-family starts, deterministic, the best
// role_rank of them by the ladder's merit each improved by a short local solve
// (role_rank_iterations Ipopt iterations on the finite problem) and ranked by the merit
// of where it got to; the best role_starts, pairwise >= start_separation apart, are the
// structured starts (each a full local solve before the random search's starts).
std::vector<std::vector<double>> structured_starts(const Context& cx, Result& res) {
  const TuningOptions& opt = *cx.opt;
  std::vector<std::vector<double>> out;
  if (opt.role_starts <= 0 || opt.global_evaluations <= 0) return out;  // no global phase: no structured starts
  int evaluations = 0;
  std::vector<Candidate> cands =
      role_family_starts(*cx.problem, *cx.merit, cx.lower, cx.upper, opt, cx.t0, evaluations);
  res.evaluations += evaluations;
  std::stable_sort(cands.begin(), cands.end(), [](const Candidate& a, const Candidate& b) { return a.merit < b.merit; });
  if (opt.role_rank > 0 && static_cast<int>(cands.size()) > opt.role_rank) cands.resize(static_cast<std::size_t>(opt.role_rank));
  TuningOptions brief = opt;
  brief.max_iterations = opt.role_rank_iterations;
  const FiniteProblem fp = finite_problem(cx);
  std::vector<Candidate> ranked;
  for (const Candidate& c : cands) {
    if (out_of_time(cx)) break;
    if (opt.role_rank_iterations <= 0) {
      ranked.push_back(c);
      continue;
    }
    if (cx.problem->spec().has_margin_goal()) {
      // With margin goals the short solve is one exchange round with them (their points
      // and crossing goals, as a full start has), and the rank is ln w_o plus the
      // re-checked violation of every constraint, goals included.
      Context cb = cx;
      cb.opt = &brief;
      const Attempt a = solve_from(cb, c.x);
      res.iterations += a.iterations;
      res.evaluations += a.evaluations;
      if (!a.has_design) continue;
      const std::vector<double> x = cx.problem->variables(a.design);
      ranked.push_back({x, x[0] + opt.penalty_per_db * a.violation, a.violation});
      continue;
    }
    const LocalResult lr = solve_local(fp, c.x, brief, opt.max_seconds - seconds_since(cx.t0));
    res.iterations += lr.iterations;
    res.evaluations += lr.evaluations;
    if (lr.x.empty()) continue;
    const Merit::Value v = (*cx.merit)(lr.x);
    ranked.push_back({lr.x, v.merit, v.violation});
  }
  std::stable_sort(ranked.begin(), ranked.end(), [](const Candidate& a, const Candidate& b) { return a.merit < b.merit; });
  std::vector<Candidate> chosen;
  for (const Candidate& c : ranked) add_distinct(chosen, c, opt.role_starts, opt.start_separation);
  for (const Candidate& c : chosen) out.push_back(c.x);
  return out;
}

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

// Lowest w_o among the converged (with `converged_only`) and verified attempts not in
// `skip`; -1 if none.
int lowest_verified(const std::vector<Attempt>& attempts, const std::vector<std::size_t>& skip = {},
                    bool converged_only = true) {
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

// The role permutations of N resonances: all N! - 1 for N <= 4, the transpositions beyond.
std::vector<std::vector<std::size_t>> role_permutations(std::size_t N) {
  std::vector<std::vector<std::size_t>> perms;
  std::vector<std::size_t> p(N);
  for (std::size_t i = 0; i < N; ++i) p[i] = i;
  if (N <= 4) {
    while (std::next_permutation(p.begin(), p.end())) perms.push_back(p);
    return perms;
  }
  for (std::size_t i = 0; i < N; ++i)
    for (std::size_t j = i + 1; j < N; ++j) {
      std::vector<std::size_t> t = p;
      std::swap(t[i], t[j]);
      perms.push_back(t);
    }
  return perms;
}

// Role moves: the resonances are interchangeable design elements (one broad with
// zeta_n at its bound, deep narrow ones, a wide low-gain one), and which disturbance
// gets which role separates the basins of (52). Each round re-solves from the best
// verified optimum not permuted yet with its (zeta_n, zeta_d) pairs permuted among the
// resonances; rounds stop when one finds nothing better.
void role_moves(const Context& cx, Result& res) {
  const std::size_t N = cx.problem->resonances();
  if (N < 2 || cx.opt->role_moves <= 0) return;
  const auto perms = role_permutations(N);
  std::vector<std::size_t> used;
  for (int round = 0; round < cx.opt->role_moves; ++round) {
    const int base = lowest_verified(res.attempts, used);
    if (base < 0) break;
    used.push_back(static_cast<std::size_t>(base));
    const double before = res.attempts[static_cast<std::size_t>(base)].design.omega_o;
    const std::vector<double> xb = cx.problem->variables(res.attempts[static_cast<std::size_t>(base)].design);
    double best_now = before;
    for (const auto& perm : perms) {
      if (out_of_time(cx)) break;
      std::vector<double> x = xb;
      for (std::size_t i = 0; i < N; ++i) {
        x[1 + i] = xb[1 + perm[i]];
        x[1 + N + i] = xb[1 + N + perm[i]];
      }
      Attempt at = solve_from(cx, x, best_now);
      if (at.converged && at.verified) best_now = std::min(best_now, at.design.omega_o);
      record(cx, res, std::move(at), base, "role", x);
    }
    if (!(best_now < before * (1.0 - 1e-6))) break;
  }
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

// When tuning.max_seconds ended before the search did: status budget_ended, and the
// message says what the design is (the best verified so far, or the least-violating
// one, or none), followed by the outcome the search had reached.
void mark_budget_ended(Result& res, const TuningOptions& opt) {
  res.budget_ended = true;
  const std::string reached = res.message;
  std::ostringstream m;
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

}  // namespace

std::vector<GainPeak> gdy_peaks_above(const ClosedLoop& loop, double threshold_db) {
  return response_peaks_above(loop, ConstraintKind::hinf, threshold_db);
}

std::vector<GainPeak> response_peaks_above(const ClosedLoop& loop, ConstraintKind kind, double threshold_db) {
  constexpr double kDb = 20.0 / 2.302585092994045684;
  const Response G = [&loop, kind](double w) {
    if (kind == ConstraintKind::modulus_margin) return loop.sensitivity(w);
    if (kind == ConstraintKind::disk_margin) return loop.sensitivity(w) - 0.5;
    return loop.gdy(w);
  };
  const std::vector<Sample> s = sample_adaptive(G, make_grid(loop.features()));
  std::vector<GainPeak> out;
  auto f = [&](double lw) { return Problem::response_db(loop, kind, std::exp(lw), nullptr); };
  for (std::size_t i = 1; i + 1 < s.size(); ++i) {
    const double a = std::abs(s[i].g);
    if (!(a >= std::abs(s[i - 1].g) && a >= std::abs(s[i + 1].g))) continue;
    if (kDb * std::log(a) < threshold_db - 3.0) continue;  // neighbours within ~1 dB: no 3 dB hidden
    double fmax = 0.0;
    const double l0 = std::log(s[i - 1].w), l1 = std::log(s[i + 1].w);
    const double lw = brent_maximise(f, l0, l1, &fmax, 1e-12);
    // Bracket for tracking: three sample spacings, within [2e-3, 0.05] in ln w (peaks
    // next to a narrow resonance move by a fraction of its width as x moves).
    const double hw = std::min(0.05, std::max(2e-3, 1.5 * (l1 - l0)));
    if (fmax > threshold_db) out.push_back({std::exp(lw), fmax, hw});
  }
  return out;
}

Result tune(const LoopStructure& structure, const std::vector<Disturbance>& disturbances, const Spec& spec,
            const std::optional<ObserverDesign>& start, const TuningOptions& options, const Certifier& certify) {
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
