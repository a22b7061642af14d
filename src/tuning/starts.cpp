// The starting points of the local phase (docs/tuning.md, "The method", steps 1 and 3):
// the w_o box, the fixed H-inf set, the random search's starts, the structured
// (role-family) starts and the role moves.
#include <algorithm>
#include <cmath>

#include "algebra/errors.h"
#include "lti/log_grid.h"
#include "tuning/global_phase.h"
#include "tuning/tune_steps.h"

namespace rgeso::tuning::detail {

namespace {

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

}  // namespace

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

}  // namespace rgeso::tuning::detail
