// The local phase of one start (docs/tuning.md, "The method", step 2): the finite problem
// every solve shares, the exchange rounds of the semi-infinite M and margin goals, the
// independent re-check, the feasibility pass, and the verified peak search.
#include <algorithm>
#include <cmath>
#include <optional>

#include "algebra/scalar_solvers.h"
#include "lti/frequency_response.h"
#include "tuning/tune_steps.h"

namespace rgeso::tuning {

namespace detail {

namespace {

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

}  // namespace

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

// One start: Ipopt with exchange rounds until the verified peak of |G_d^y| is within the
// internal limit, then the independent re-check. A start still 10 % above `incumbent`
// (the best verified w_o) after 15 iterations is abandoned.
Attempt solve_from(const Context& cx, const std::vector<double>& x0, double incumbent, bool persist) {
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

}  // namespace detail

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

}  // namespace rgeso::tuning
