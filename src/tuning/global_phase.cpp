#include "tuning/global_phase.h"

#include <nlopt.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <queue>
#include <random>
#include <set>

#include "algebra/errors.h"
#include "tuning/nlopt_status.h"

namespace rgeso::tuning {

namespace {
// Brent's tolerance for the merit's pole peaks (values only: their error is O(tol^2) dB).
constexpr double kMeritPeakTolerance = 1e-7;
}  // namespace

Merit::Merit(const Problem& problem, std::vector<double> hinf, double stability_target, double penalty)
    : problem_(problem), hinf_(std::move(hinf)), stability_target_(stability_target), penalty_(penalty) {}

Merit::Value Merit::operator()(const std::vector<double>& x, double bound) const {
  Value v;
  try {
    v.violation = violation(x, bound);
  } catch (const std::exception&) {
    v.violation = 1e6;
  }
  if (!std::isfinite(v.violation)) v.violation = 1e6;
  v.merit = x[0] + penalty_ * v.violation;
  return v;
}

double Merit::violation(const std::vector<double>& x, double bound) const {
  // The merit is at least bound already (a partial sum of violations is a lower bound).
  const auto reached = [&](double violation) { return violation > 0.0 && x[0] + penalty_ * violation >= bound; };
  const ClosedLoop loop = problem_.loop(x);
  double v = 0.0;
  for (const GainPoint& p : problem_.point_constraints())
    v += std::max(0.0, Problem::gain_db(loop, p.frequency, nullptr) - p.limit_db);
  if (reached(v)) return v;
  if (!problem_.has_hinf()) return v + std::max(0.0, problem_.abscissa(loop, false).value - stability_target_);
  double peak = -INFINITY;
  for (double w : hinf_) {
    peak = std::max(peak, Problem::gain_db(loop, w, nullptr));
    if (reached(v + peak - problem_.hinf_db())) return v + peak - problem_.hinf_db();
  }
  const std::vector<cplx> roots = Problem::closed_loop_roots(loop);
  peak = std::max(peak, problem_.pole_peak_db(loop, roots, nullptr, nullptr, kMeritPeakTolerance));
  v += std::max(0.0, peak - problem_.hinf_db());
  return v + std::max(0.0, problem_.abscissa(loop, roots, false).value - stability_target_);
}

namespace {

struct Context {
  const Merit* merit;
  const TuningOptions* opt;
  std::size_t N = 0;               // resonances
  std::vector<double> xlo, xhi;    // box of x
  std::vector<Candidate> visited;
  Candidate best;
  int evaluations = 0;
  int run = 0;
  std::vector<int> run_of;         // run index of each visited point
  std::chrono::steady_clock::time_point t0;  // start of the global phase (tuning.max_seconds)
};

Context make_context(const Problem& problem, const Merit& merit, const std::vector<double>& lower,
                     const std::vector<double>& upper, const TuningOptions& opt, std::chrono::steady_clock::time_point t0) {
  Context ctx;
  ctx.merit = &merit;
  ctx.opt = &opt;
  ctx.N = problem.resonances();
  ctx.xlo = lower;
  ctx.xhi = upper;
  ctx.t0 = t0;
  return ctx;
}

// Search variables y = (ln w_o, ln zeta_n, ln k) with k = zeta_n / zeta_d >= 1 (the
// resonant peak (8), which the paper requires to be large): half of the (zeta_n, zeta_d)
// square is never a useful design. x = (ln w_o, ln zeta_n, ln zeta_n - ln k) clamped.
std::vector<double> to_x(const Context& c, const double* y, unsigned n) {
  std::vector<double> x(y, y + n);
  for (std::size_t i = 0; i < c.N; ++i) {
    const std::size_t j = 1 + c.N + i;
    x[j] = std::min(std::max(y[1 + i] - y[j], c.xlo[j]), c.xhi[j]);
  }
  return x;
}

// One merit evaluation, kept (with its run) as a candidate for polishing; reports progress.
// `bound`: as Merit's (only the structured ladders pass one).
double evaluate(Context* c, std::vector<double> xv, double bound = INFINITY) {
  const Merit::Value v = (*c->merit)(xv, bound);
  c->visited.push_back({std::move(xv), v.merit, v.violation});
  c->run_of.push_back(c->run);
  if (c->evaluations == 0 || v.merit < c->best.merit) c->best = c->visited.back();
  ++c->evaluations;
  if (c->opt->progress && c->evaluations % 100 == 0)
    c->opt->progress({c->evaluations, c->opt->global_evaluations, std::exp(c->best.x[0]), c->best.violation});
  return v.merit;
}

// NLopt objective of the search: the merit at x(y).
double objective(unsigned n, const double* y, double* grad, void* data) {
  (void)grad;  // derivative-free algorithms only
  auto* c = static_cast<Context*>(data);
  if (c->opt->stop_requested()) throw nlopt::forced_stop();  // the caller's stop (TuningOptions::stop)
  return evaluate(c, to_x(*c, y, n));
}

// tuning.global_algorithm as NLopt's algorithm.
nlopt::algorithm algorithm_of(GlobalAlgorithm a) {
  switch (a) {
    case GlobalAlgorithm::crs2_lm: return nlopt::GN_CRS2_LM;
    case GlobalAlgorithm::isres: return nlopt::GN_ISRES;
    case GlobalAlgorithm::direct_l: return nlopt::GN_DIRECT_L;
    case GlobalAlgorithm::esch: return nlopt::GN_ESCH;
    case GlobalAlgorithm::mlsl_lds: return nlopt::G_MLSL_LDS;
  }
  return nlopt::GN_CRS2_LM;
}

// max_i |a_i - b_i| (ln units).
double inf_distance(const std::vector<double>& a, const std::vector<double>& b) {
  double d = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) d = std::max(d, std::abs(a[i] - b[i]));
  return d;
}

// Adds c to `set` unless the set holds `most` points already or one within `separation`
// (inf-norm, ln units) of c: the starts must lie in different basins.
void add_if_distinct(std::vector<Candidate>& set, const Candidate& c, int most, double separation) {
  if (static_cast<int>(set.size()) >= most) return;
  for (const Candidate& k : set)
    if (inf_distance(k.x, c.x) < separation) return;
  set.push_back(c);
}

// Wall time since t0 (s), against tuning.max_seconds.
double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// o.optimize(x) with NLopt's exceptions mapped back to its result codes (an abnormal end
// is reported, not thrown; x keeps NLopt's last point).
nlopt::result optimise(nlopt::opt& o, std::vector<double>& x) {
  double f = 0.0;
  try {
    return o.optimize(x, f);
  } catch (const nlopt::roundoff_limited&) {
    return nlopt::ROUNDOFF_LIMITED;
  } catch (const nlopt::forced_stop&) {
    return nlopt::FORCED_STOP;
  } catch (const std::invalid_argument&) {
    return nlopt::INVALID_ARGS;
  } catch (const std::bad_alloc&) {
    return nlopt::OUT_OF_MEMORY;
  } catch (const std::exception&) {
    return nlopt::FAILURE;
  }
}

struct PolishContext {
  const FiniteProblem* fp;
  int evaluations = 0;
};

// SLSQP objective: x_0 = ln w_o, as in (52).
double polish_objective(unsigned n, const double* x, double* grad, void*) {
  if (grad)
    for (unsigned i = 0; i < n; ++i) grad[i] = i == 0 ? 1.0 : 0.0;
  return x[0];
}

// SLSQP constraints g(x) <= 0 of the finite problem with their exact Jacobian; an
// evaluation error stops the polish (forced_stop), non-finite values count as violated.
void polish_constraints(unsigned m, double* result, unsigned n, const double* x, double* grad, void* data) {
  auto* c = static_cast<PolishContext*>(data);
  std::vector<double> g, jac;
  try {
    c->fp->evaluate(std::vector<double>(x, x + n), g, grad ? &jac : nullptr);
  } catch (const std::exception&) {
    throw nlopt::forced_stop();
  }
  ++c->evaluations;
  for (unsigned j = 0; j < m; ++j) result[j] = std::isfinite(g[j]) ? g[j] : 1e6;
  if (grad)
    for (std::size_t k = 0; k < jac.size(); ++k) grad[k] = std::isfinite(jac[k]) ? jac[k] : 0.0;
}

// The box of the search variables y = (ln w_o, ln zeta_n, ln k) (see to_x): ln k in
// [0, ln zeta_max - ln zeta_min].
void search_box(const Context& ctx, const std::vector<double>& lower, const std::vector<double>& upper,
                std::vector<double>& ylo, std::vector<double>& yhi) {
  ylo = lower;
  yhi = upper;
  for (std::size_t i = 0; i < ctx.N; ++i) {
    ylo[1 + ctx.N + i] = 0.0;
    yhi[1 + ctx.N + i] = upper[1 + i] - lower[1 + i];
  }
}

// One derivative-free NLopt run of `budget` merit evaluations from the centre of the
// search box; its seed is seed + 7919 run, so runs are independent and reproducible.
nlopt::result search_run(Context& ctx, const std::vector<double>& ylo, const std::vector<double>& yhi, int run,
                         int budget, double seconds) {
  const TuningOptions& opt = *ctx.opt;
  const unsigned n = static_cast<unsigned>(ylo.size());
  nlopt::srand(opt.seed + 7919u * static_cast<unsigned>(run));
  nlopt::opt o(algorithm_of(opt.global_algorithm), n);
  if (opt.global_algorithm == GlobalAlgorithm::mlsl_lds) {
    nlopt::opt local(nlopt::LN_BOBYQA, n);
    local.set_xtol_rel(1e-4);
    local.set_maxeval(std::max(50, budget / 20));
    o.set_local_optimizer(local);
  }
  o.set_lower_bounds(ylo);
  o.set_upper_bounds(yhi);
  o.set_min_objective(objective, &ctx);
  o.set_maxeval(budget);
  o.set_maxtime(std::max(1e-3, seconds));
  std::vector<double> y(n);
  for (unsigned i = 0; i < n; ++i) y[i] = 0.5 * (ylo[i] + yhi[i]);
  return optimise(o, y);
}

// The global_runs runs sharing the global_evaluations budget; r gets the first abnormal
// end, else the last run's code ("skipped" without a global phase). Returns the number
// of runs.
int search(Context& ctx, const std::vector<double>& lower, const std::vector<double>& upper,
            std::chrono::steady_clock::time_point t0, GlobalResult& r) {
  const TuningOptions& opt = *ctx.opt;
  std::vector<double> ylo, yhi;
  search_box(ctx, lower, upper, ylo, yhi);
  r.code = 0;
  r.status = "skipped";
  const int runs = opt.global_evaluations > 0 ? opt.global_runs : 0;
  for (int run = 0; run < runs; ++run) {
    ctx.run = run;
    const int budget = opt.global_evaluations / runs + (run < opt.global_evaluations % runs ? 1 : 0);
    if (budget <= 0 || opt.stop_requested()) continue;
    const nlopt::result res = search_run(ctx, ylo, yhi, run, budget, opt.max_seconds - seconds_since(t0));
    if (r.status == "skipped" || res < 0 || r.code >= 0) {
      r.code = static_cast<int>(res);
      r.status = nlopt_status(res);
    }
  }
  return runs;
}

// ---- Structured starts: the role families of the resonances --------------------------
//
// Each resonance R_i = (s^2 + zeta_n s + w_i^2) / (s^2 + zeta_d s + w_i^2) plays one of
// a few structural roles in the optima of (52) (docs/tuning.md, "Role moves"): a
// broadband gain (zeta_n at zeta_max), an element centred on its disturbance
// (zeta_n ~ 3 w_i) or a narrow deep one (zeta_n ~ 1e-3 w_i), each with a resonant peak
// k = zeta_n / zeta_d of about 30 dB, 60 dB or the deepest the box allows (zeta_d =
// zeta_min). A structured start is one role per resonance and the lowest w_o of a ladder
// over the w_o box at which the merit has no violation (else the ladder's best merit).
// Every point is deterministic: it does not depend on tuning.seed.

// (ln zeta_n, ln zeta_d) of the roles of a resonance at w (rad/s) in the box [zlo, zhi]
// (ln units), duplicates (after clamping) removed.
std::vector<std::pair<double, double>> role_family(double w, double zlo, double zhi) {
  std::vector<std::pair<double, double>> roles;
  const double lw = std::log(w);
  for (double zn : {zhi, lw + std::log(3.0), lw - std::log(1e3)}) {
    zn = std::min(std::max(zn, zlo), zhi);
    for (double lk : {std::log(30.0), std::log(1e3), static_cast<double>(INFINITY)}) {
      const double zd = std::min(std::max(zn - lk, zlo), zhi);
      bool seen = false;
      for (const auto& r : roles) seen = seen || (std::abs(r.first - zn) < 1e-9 && std::abs(r.second - zd) < 1e-9);
      if (!seen) roles.emplace_back(zn, zd);
    }
  }
  return roles;
}

// ln w_o of rung k of a `rungs`-rung ladder over the w_o box (low to high).
double rung(const Context& ctx, int k, int rungs) { return ctx.xlo[0] + (ctx.xhi[0] - ctx.xlo[0]) * k / (rungs - 1); }

// The structured start of one role assignment: the first rung of the w_o ladder (low to
// high) with no violation, else the rung of least merit. Every evaluation is counted.
// A rung with ln w_o >= `cutoff` is not evaluated: its merit (ln w_o + penalty) and every
// higher rung's would be at least the cutoff, the merit the ranking already holds enough
// starts below (so the ladder's start could not be ranked among them).
Candidate ladder_start(Context& ctx, const std::vector<std::vector<std::pair<double, double>>>& roles,
                       const std::vector<std::size_t>& pick, int rungs, double cutoff) {
  std::vector<double> x(ctx.xlo.size());
  for (std::size_t i = 0; i < ctx.N; ++i) {
    x[1 + i] = roles[i][pick[i]].first;
    x[1 + ctx.N + i] = roles[i][pick[i]].second;
  }
  Candidate best;
  best.merit = INFINITY;
  for (int k = 0; k < rungs; ++k) {
    x[0] = rung(ctx, k, rungs);
    if (x[0] >= cutoff && k > 0) break;
    const double m = evaluate(&ctx, x, cutoff);
    if (m < best.merit) best = ctx.visited.back();
    if (ctx.visited.back().violation <= 0.0) break;  // higher rungs only raise ln w_o
  }
  return best;
}

// The points to polish: the best point of every run first (independent runs settle in
// different basins, run -1 being the extra points), then the best remaining points,
// pairwise >= start_separation apart.
std::vector<Candidate> polish_seeds(const Context& ctx, int runs) {
  const TuningOptions& opt = *ctx.opt;
  std::vector<std::size_t> order(ctx.visited.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return ctx.visited[a].merit < ctx.visited[b].merit; });
  std::vector<Candidate> seeds;
  const int want = std::max(opt.starts, opt.polish_starts);
  for (int run = -1; run < runs; ++run)
    for (std::size_t i : order)
      if (ctx.run_of[i] == run) {
        add_if_distinct(seeds, ctx.visited[i], want, opt.start_separation);
        break;
      }
  for (std::size_t i : order) add_if_distinct(seeds, ctx.visited[i], want, opt.start_separation);
  return seeds;
}

// SLSQP on the finite problem (min x_0, exact gradients) from x; the polished point with
// its merit, or nothing when the iterate is not finite. r gets the polish's code.
std::optional<Candidate> polish(const Merit& merit, const FiniteProblem& finite, PolishContext& pc,
                                const std::vector<double>& lower, const std::vector<double>& upper,
                                std::vector<double> x, const TuningOptions& opt, GlobalResult& r) {
  const unsigned n = static_cast<unsigned>(lower.size());
  nlopt::opt o(nlopt::LD_SLSQP, n);
  o.set_lower_bounds(lower);
  o.set_upper_bounds(upper);
  o.set_min_objective(polish_objective, nullptr);
  o.add_inequality_mconstraint(polish_constraints, &pc, std::vector<double>(finite.constraints(), 1e-6));
  o.set_maxeval(opt.polish_evaluations);
  o.set_xtol_rel(1e-7);
  for (unsigned i = 0; i < n; ++i) x[i] = std::min(std::max(x[i], lower[i]), upper[i]);
  r.polish_codes.push_back(static_cast<int>(optimise(o, x)));
  ++r.polished;
  for (double v : x)
    if (!std::isfinite(v)) return std::nullopt;
  const Merit::Value v = merit(x);
  return Candidate{x, v.merit, v.violation};
}

}  // namespace

void add_distinct(std::vector<Candidate>& set, const Candidate& c, int most, double separation) {
  add_if_distinct(set, c, most, separation);
}

std::vector<Candidate> role_family_starts(const Problem& problem, const Merit& merit, const std::vector<double>& lower,
                                          const std::vector<double>& upper, const TuningOptions& opt,
                                          std::chrono::steady_clock::time_point t0, int& evaluations) {
  constexpr int kRungs = 12;
  Context ctx = make_context(problem, merit, lower, upper, opt, t0);
  std::vector<Candidate> out;
  if (ctx.N == 0) {
    // A GESO has w_o alone: every rung of the ladder is a start (the ranking's short
    // solves, with the goals, tell them apart: a margin goal can hold only well above
    // where (52) alone would put w_o, past a dip of the margin).
    std::vector<double> x(ctx.xlo.size());
    for (int k = 0; k < kRungs && seconds_since(t0) < opt.max_seconds && !opt.stop_requested(); ++k) {
      x[0] = rung(ctx, k, kRungs);
      evaluate(&ctx, x);
      out.push_back(ctx.visited.back());
    }
    evaluations = ctx.evaluations;
    return out;
  }
  std::vector<std::vector<std::pair<double, double>>> roles;
  for (std::size_t i = 0; i < ctx.N; ++i) roles.push_back(role_family(problem.omegas()[i], lower[1 + i], upper[1 + i]));
  // Every assignment in mixed-radix order while R^N ladders fit in the budget (about
  // kRungs evaluations each at most); beyond, distinct assignments drawn from a fixed
  // stream (the same for every tuning.seed) until the budget ends.
  double combos = 1.0;
  for (const auto& r : roles) combos *= static_cast<double>(r.size());
  const bool all = combos * kRungs <= opt.role_evaluations;
  std::mt19937_64 draw(0x9e3779b97f4a7c15ull);
  std::set<std::vector<std::size_t>> seen;
  std::vector<std::size_t> pick(ctx.N, 0);
  // The role_rank least merits so far (a max-heap): once it is full, its top is the cutoff
  // of the next ladders (ladder_start); with role_rank 0 every start is ranked, no cutoff.
  std::priority_queue<double> kept;
  for (double tried = 0; tried < combos;) {
    if (ctx.evaluations >= opt.role_evaluations || seconds_since(t0) >= opt.max_seconds || opt.stop_requested()) break;
    if (!all)
      for (std::size_t i = 0; i < ctx.N; ++i) pick[i] = static_cast<std::size_t>(draw() % roles[i].size());
    if (all || seen.insert(pick).second) {
      const bool full = opt.role_rank > 0 && static_cast<int>(kept.size()) >= opt.role_rank;
      out.push_back(ladder_start(ctx, roles, pick, kRungs, full ? kept.top() : INFINITY));
      if (opt.role_rank > 0) {
        kept.push(out.back().merit);
        if (static_cast<int>(kept.size()) > opt.role_rank) kept.pop();
      }
      ++tried;
    }
    if (all) {
      std::size_t i = 0;
      while (i < ctx.N && ++pick[i] == roles[i].size()) pick[i++] = 0;
      if (i == ctx.N) break;
    }
  }
  evaluations = ctx.evaluations;
  return out;
}

GlobalResult global_phase(const Problem& problem, const Merit& merit, const FiniteProblem& finite,
                          const std::vector<double>& lower, const std::vector<double>& upper,
                          const std::vector<std::vector<double>>& extra, const TuningOptions& opt) {
  const auto t0 = std::chrono::steady_clock::now();
  GlobalResult r;
  Context ctx = make_context(problem, merit, lower, upper, opt, t0);
  ctx.run = -1;
  for (const auto& x : extra) evaluate(&ctx, x);
  const int runs = search(ctx, lower, upper, t0, r);
  // Every seed and its SLSQP polish (the first polish_starts seeds, while time is left)
  // compete; the best by merit, pairwise >= start_separation apart, are the starts.
  const std::vector<Candidate> seeds = polish_seeds(ctx, runs);
  std::vector<Candidate> pool;
  PolishContext pc{&finite, 0};
  for (std::size_t k = 0; k < seeds.size(); ++k) {
    pool.push_back(seeds[k]);
    if (opt.polish_evaluations > 0 && static_cast<int>(k) < opt.polish_starts && seconds_since(t0) <= opt.max_seconds &&
        !opt.stop_requested())
      if (auto c = polish(merit, finite, pc, lower, upper, seeds[k].x, opt, r)) {
        ++ctx.evaluations;
        pool.push_back(*c);
      }
  }
  r.evaluations = ctx.evaluations + pc.evaluations;
  std::stable_sort(pool.begin(), pool.end(), [](const Candidate& a, const Candidate& b) { return a.merit < b.merit; });
  for (const Candidate& c : pool) add_if_distinct(r.candidates, c, opt.starts, opt.start_separation);
  r.seconds = seconds_since(t0);
  return r;
}

}  // namespace rgeso::tuning
