#include "digital/sampled_tune.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "algebra/errors.h"
#include "digital/sampled_problem.h"
#include "tuning/local_solver.h"

namespace rgeso::digital {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// The violation of one re-checked constraint on a common scale: dB over 20 (decades),
// others relative to their limit (rad/s for stability).
double relative_violation(const ConstraintValue& c) {
  if (c.satisfied) return 0.0;
  if (c.in_db) return c.violation / 20.0;
  if (c.kind == ConstraintKind::stability) return c.violation;
  return c.violation / std::max(std::abs(c.limit), 1e-300);
}

double total_violation(const implementation::SampledAnalysis& a) {
  double v = a.stable ? 0.0 : 1.0;
  for (const ConstraintValue& c : a.constraints) v += relative_violation(c);
  return v;
}

std::optional<ConstraintValue> most_violated(const implementation::SampledAnalysis& a) {
  std::optional<ConstraintValue> best;
  for (const ConstraintValue& c : a.constraints)
    if (!c.satisfied && (!best || relative_violation(c) > relative_violation(*best))) best = c;
  return best;
}

// The highest frequency the sampled loop must resolve: resonances, disturbance ranges and
// the spec's point constraints (rad/s).
double highest_required(const std::vector<double>& omegas, const std::vector<Disturbance>& d, const Spec& s) {
  double w = 0.0;
  for (double o : omegas) w = std::max(w, o);
  for (const Disturbance& x : d) w = std::max({w, x.frequency, x.max});
  for (std::size_t i = 0; i < s.band_fraction.size() && i < omegas.size(); ++i)
    w = std::max(w, omegas[i] * (1.0 + s.band_fraction[i]));
  return w;
}

struct Context {
  const tuning::Problem& problem;
  const Spec& spec;
  const implementation::ImplementationOptions& options;
  double sample_time;
  std::vector<double> omegas;
  std::vector<double> lower, upper;
  tuning::TuningOptions local;  // L-BFGS, the config's iteration limit
  Clock::time_point deadline;
};

struct Recheck {
  std::unique_ptr<SampledPoint> point;
  LoopAnalysis continuous;
  implementation::SampledAnalysis sampled;
};

Recheck recheck(const Context& cx, const SampledProblem& sp, const std::vector<double>& x) {
  Recheck r;
  r.point = sp.at(x);
  r.continuous = analyse(r.point->loop);
  r.sampled = implementation::analyse_sampled(r.point->loop, r.continuous, r.point->controller, &cx.spec, cx.omegas);
  return r;
}

bool verified(const implementation::SampledAnalysis& a) { return a.stable && all_satisfied(a.constraints); }

// Adds a tracked row for every violated peak constraint and refreshes the crossings;
// true when a row was added.
bool exchange(SampledProblem& sp, const implementation::SampledAnalysis& a) {
  bool added = false;
  const Spec& s = sp.problem().spec();
  for (const ConstraintValue& c : a.constraints) {
    if (c.satisfied) continue;
    const bool peak = c.kind == ConstraintKind::hinf || c.kind == ConstraintKind::modulus_margin ||
                      c.kind == ConstraintKind::disk_margin;
    if (!peak || !(c.frequency > 0.0 && std::isfinite(c.frequency))) continue;
    sp.gains.push_back({c.kind, -1, std::min(c.frequency, sp.nyquist()), goal_limit_db(c.kind, s), 0.05});
    added = true;
  }
  const std::size_t before = sp.crossings.size();
  sp.set_crossings(a.analysis.margins);
  return added || sp.crossings.size() > before;
}

// The box of the gain variables ln k_j: within e^6 of the structure's gains.
constexpr double kGainBox = 6.0;

SampledAttempt solve_from(const Context& cx, const std::string& origin, const ObserverDesign& start,
                          const std::vector<double>& start_gains, std::vector<double>* x_out, SampledProblem* last) {
  SampledAttempt at;
  at.origin = origin;
  at.start_omega_o = start.omega_o;
  SampledProblem sp(cx.problem, cx.options, cx.sample_time);
  sp.backoff_db = cx.local.backoff_db;
  sp.stability_target = -(cx.spec.stability_margin + cx.local.stability_backoff);
  std::vector<double> x = cx.problem.variables(start);
  std::vector<double> lower = cx.lower, upper = cx.upper;
  const std::vector<double>& k0 = cx.problem.structure().k;
  for (std::size_t j = 0; j < start_gains.size(); ++j) {  // gain variables: ln k_j
    x.push_back(std::log(start_gains[j]));
    lower.push_back(std::log(k0[j]) - kGainBox);
    upper.push_back(std::log(k0[j]) + kGainBox);
  }
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = std::clamp(x[i], lower[i], upper[i]);
  sp.add_spec_points();
  const double w_lo = 0.01 * *std::min_element(cx.omegas.begin(), cx.omegas.end());
  sp.add_peak_rows(x, std::min(w_lo, 0.01 * start.omega_o), std::max(4, cx.local.global_points_per_decade / 2), 10.0);
  Recheck rc = recheck(cx, sp, x);
  sp.set_crossings(rc.sampled.analysis.margins);
  // Trust-region rounds: each solve stays within kTrust (ln units) of where it starts, so
  // the crossings and peaks the rows follow stay the loop's; the re-check then refreshes
  // them. A verified design strictly inside its box (or one whose w_o stopped falling)
  // ends the rounds.
  constexpr double kTrust = 0.5;
  std::vector<double> x_ok;
  double last_violation = HUGE_VAL;
  for (int round = 0; round < cx.local.exchange_rounds; ++round) {
    const double left = std::chrono::duration<double>(cx.deadline - Clock::now()).count();
    if (left <= 0.0 || cx.local.stop_requested()) break;
    tuning::FiniteProblem fp;
    fp.external = [&sp](const std::vector<double>& xv, std::vector<double>& g, std::vector<double>* jac) {
      sp.evaluate(xv, g, jac);
    };
    fp.external_rows = sp.rows();
    fp.lower = lower;
    fp.upper = upper;
    for (std::size_t i = 0; i < x.size(); ++i) {
      fp.lower[i] = std::max(lower[i], x[i] - kTrust);
      fp.upper[i] = std::min(upper[i], x[i] + kTrust);
    }
    const tuning::LocalResult lr = tuning::solve_sqp(fp, x, cx.local, left, true);
    ++at.exchange_rounds;
    at.iterations += lr.iterations;
    at.ipopt_status = lr.status;
    at.converged = lr.converged;
    if (lr.x.empty()) break;
    const double moved = std::abs(lr.x[0] - x[0]);
    const bool at_edge = lr.x[0] <= fp.lower[0] + 1e-6 && fp.lower[0] > lower[0] + 1e-9;
    x = lr.x;
    rc = recheck(cx, sp, x);
    at.has_design = true;
    if (verified(rc.sampled)) {
      x_ok = x;
      if (!at_edge || moved < 1e-4) break;
      sp.set_crossings(rc.sampled.analysis.margins);
      continue;
    }
    // Stalled: no longer moving and the violation not falling by 1 %.
    const double v = total_violation(rc.sampled);
    const bool stalled = v > 0.99 * last_violation;
    last_violation = std::min(last_violation, v);
    if (!exchange(sp, rc.sampled) && stalled) break;
    if (stalled && moved < 1e-3) break;
  }
  if (!x_ok.empty() && !verified(rc.sampled)) {
    x = x_ok;
    rc = recheck(cx, sp, x);
  }
  at.rows = static_cast<int>(sp.rows());
  if (at.has_design) {
    at.design = sp.design(x);
    if (!start_gains.empty()) at.controller_gains = sp.controller_gains(x);
    at.verified = verified(rc.sampled);
    at.violation = total_violation(rc.sampled);
  }
  if (x_out) *x_out = x;
  if (last) *last = sp;
  return at;
}

// The starts: extra designs, the continuous optimum, it with w_o scaled, the other
// continuous attempts' designs (distinct w_o).
std::vector<std::pair<std::string, ObserverDesign>> starts_of(const tuning::Result& c,
                                                              const std::vector<ObserverDesign>& extra) {
  std::vector<std::pair<std::string, ObserverDesign>> s;
  s.reserve(extra.size());
  for (const ObserverDesign& d : extra) s.emplace_back("previous", d);
  if (c.has_design) {
    s.emplace_back("continuous", c.design);
    for (double f : {0.6, 1.6}) {
      ObserverDesign d = c.design;
      d.omega_o *= f;
      s.emplace_back("scaled", d);
    }
  }
  for (const tuning::Attempt& a : c.attempts) {
    if (!a.has_design) continue;
    bool distinct = true;
    for (const auto& [o, d] : s) distinct = distinct && std::abs(std::log(d.omega_o / a.design.omega_o)) > 0.05;
    if (distinct && s.size() < extra.size() + 5) s.emplace_back("attempt", a.design);
  }
  return s;
}

}  // namespace

void check_sampled_spec(const Spec& spec) {
  if (spec.has_robust_goal())
    throw InvalidArgument("spec.robust_variation",
                          "is not supported when tuning on the sampled loop (a sampling frequency is given): the "
                          "value-set certificate is of the continuous loop");
}

SampledResult tune_sampled(const LoopStructure& structure, const std::vector<Disturbance>& disturbances,
                           const Spec& spec, const implementation::ImplementationOptions& options,
                           const tuning::Result& continuous, const tuning::TuningOptions& tuning_options,
                           const std::vector<ObserverDesign>& extra) {
  const Clock::time_point t0 = Clock::now();
  check_sampled_spec(spec);
  if (!options.sampling_frequency_hz)
    throw InvalidArgument("implementation.sampling_frequency_hz", "is required to tune on the sampled loop");
  const double fs = *options.sampling_frequency_hz, T = 1.0 / fs;
  const std::vector<double> omegas = design_frequencies(disturbances, spec.design_frequencies);
  const double w_req = highest_required(omegas, disturbances, spec);
  if (!(w_req < M_PI * fs))
    throw InvalidArgument("implementation.sampling_frequency_hz",
                          "the Nyquist frequency pi f_s = " + format_value(M_PI * fs) +
                              " rad/s must lie above the highest disturbance, resonance and constraint frequency " +
                              format_value(w_req) + " rad/s");
  (void)options.delay_at(T);  // the delay's own rule (at most 100 samples)
  const tuning::Problem problem(structure, omegas, spec);
  double wmax = continuous.omega_o_max;
  if (!(wmax > 0.0)) wmax = 100.0 * std::max(spec.omega_min, w_req);
  Context cx{problem, spec, options, T, omegas, problem.lower(), problem.upper(wmax), tuning_options,
             t0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(tuning_options.max_seconds))};
  cx.local.exact_hessian = false;
  SampledResult r;
  r.sampling_frequency_hz = fs;
  std::vector<double> x_best;
  SampledProblem best_problem(problem, options, T);
  double best_violation = HUGE_VAL;
  bool stopped = false;
  auto run = [&](const std::string& origin, const ObserverDesign& d, const std::vector<double>& gains) {
    std::vector<double> x;
    SampledProblem last(problem, options, T);
    SampledAttempt at;
    try {
      at = solve_from(cx, origin, d, gains, &x, &last);
    } catch (const std::exception& e) {
      at.origin = origin;
      at.start_omega_o = d.omega_o;
      at.error = e.what();
    }
    r.iterations += at.iterations;
    r.attempts.push_back(at);
    if (!at.has_design) return;
    // Verified designs by w_o (the objective), else by violation.
    const double key = at.verified ? -1e300 + at.design.omega_o : at.violation;
    if (key < best_violation) {
      best_violation = key;
      r.best_attempt = static_cast<int>(r.attempts.size()) - 1;
      x_best = x;
      best_problem = last;
    }
  };
  auto out_of_time = [&] {
    stopped = stopped || tuning_options.stop_requested();
    return Clock::now() >= cx.deadline || stopped;
  };
  const tuning::SampledGains mode = tuning_options.sampled_gains;
  if (mode != tuning::SampledGains::tuned)
    for (const auto& [origin, d] : starts_of(continuous, extra)) {
      if (out_of_time()) break;
      run(origin, d, {});
    }
  // The gains free (tuning.sampled_gains): from the least-violating design so far (else
  // the first start), with the structure's gains and with faster closed-loop bandwidths.
  const std::vector<double>& k0 = structure.k;
  const bool positive = !k0.empty() && std::all_of(k0.begin(), k0.end(), [](double k) { return k > 0.0; });
  const bool met = r.best_attempt >= 0 && r.attempts[static_cast<std::size_t>(r.best_attempt)].verified;
  const bool gains_phase =
      positive && (mode == tuning::SampledGains::tuned || (mode == tuning::SampledGains::automatic && !met));
  if (gains_phase) {
    // The start: the least-violating attempt so far (the first of equal ones), else the
    // first of the starts.
    const SampledAttempt* least = nullptr;
    for (const SampledAttempt& a : r.attempts)
      if (a.has_design && (!least || a.violation < least->violation)) least = &a;
    std::optional<std::pair<std::string, ObserverDesign>> from;
    if (least) from.emplace("gains:" + least->origin, least->design);
    else if (const auto s = starts_of(continuous, extra); !s.empty()) from.emplace("gains:" + s.front().first, s.front().second);
    const int n = structure.n;
    const double wc0 = std::pow(k0[0], 1.0 / n);
    std::vector<std::vector<double>> gain_starts{k0};
    for (double f : {1.0, 2.0, 4.0, 8.0}) gain_starts.push_back(controller_gains_from_bandwidth(n, f * wc0, 0.7));
    // The phase ends one attempt after its first verified design (the next start may
    // lower w_o; more seldom do: docs/digital.md).
    int after_verified = -1;
    for (const std::vector<double>& k : gain_starts) {
      if (!from || out_of_time() || after_verified >= 1) break;
      bool inside = k.size() == k0.size();
      for (std::size_t j = 0; inside && j < k.size(); ++j)
        inside = k[j] > 0.0 && std::abs(std::log(k[j] / k0[j])) < kGainBox;
      if (!inside) continue;
      run(from->first, from->second, k);
      if (after_verified >= 0) ++after_verified;
      else if (r.attempts.back().verified) after_verified = 0;
    }
  }
  if (r.best_attempt < 0) {
    r.status = stopped ? tuning::Status::budget_ended : tuning::Status::failed;
    r.message = stopped ? "stopped by the caller (tuning stop) before a design on the sampled loop"
                        : "no local solve on the sampled loop returned a design";
    r.seconds = seconds_since(t0);
    return r;
  }
  const Recheck fin = recheck(cx, best_problem, x_best);
  r.has_design = true;
  r.design = best_problem.design(x_best);
  r.controller_gains = best_problem.controller_gains(x_best);
  r.gains_tuned = x_best.size() > best_problem.design_variables();
  r.controller = fin.point->controller;
  r.sampled = fin.sampled;
  r.continuous = fin.continuous;
  r.continuous_constraints = evaluate_constraints(fin.point->loop, fin.continuous, spec, omegas);
  r.seconds = seconds_since(t0);
  if (r.verified()) {
    r.status = r.attempts[static_cast<std::size_t>(r.best_attempt)].converged ? tuning::Status::optimal
                                                                              : tuning::Status::feasible;
    r.message = "w_o = " + format_value(r.design.omega_o) + " rad/s meets every requirement on the sampled loop at " +
                format_value(fs) + " Hz";
    if (r.gains_tuned) {
      r.message += " with the controller gains tuned to [";
      for (std::size_t j = 0; j < r.controller_gains.size(); ++j)
        r.message += (j ? ", " : "") + format_value(r.controller_gains[j]);
      r.message += "]";
    }
  } else {
    stopped = stopped || tuning_options.stop_requested();
    r.status = Clock::now() >= cx.deadline || stopped ? tuning::Status::budget_ended : tuning::Status::infeasible;
    r.binding = most_violated(r.sampled);
    r.message = std::string(stopped ? "stopped by the caller (tuning stop): " : "") +
                "no design found meeting the spec on the sampled loop at " + format_value(fs) + " Hz" +
                (gains_phase ? " (the controller gains tuned too)" : "");
    if (!r.sampled.stable) r.message += ": the least-violating design is unstable";
    else if (r.binding)
      r.message += ": the least-violating design misses " + to_string(r.binding->kind) +
                   (r.binding->index >= 0 ? " " + std::to_string(r.binding->index + 1) : "") + " (" +
                   format_value(r.binding->value) + " against the limit " + format_value(r.binding->limit) + ")";
  }
  return r;
}

tuning::Result as_result(const SampledResult& r) {
  tuning::Result t;
  t.status = r.status;
  t.message = tuning::to_string(r.status) + ": " + r.message;
  t.has_design = r.has_design;
  t.design = r.design;
  if (r.has_design) t.analysis = r.sampled.analysis;
  t.constraints = r.sampled.constraints;
  t.iterations = r.iterations;
  t.seconds = r.seconds;
  t.budget_ended = r.status == tuning::Status::budget_ended;
  return t;
}

tuning::Result tune_on_sampled_loop(const LoopStructure& structure, const std::vector<Disturbance>& disturbances,
                                    const Spec& spec, const implementation::ImplementationOptions& options,
                                    const std::optional<ObserverDesign>& start,
                                    const tuning::TuningOptions& tuning_options) {
  const Clock::time_point t0 = Clock::now();
  check_sampled_spec(spec);
  const tuning::Result c = tuning::tune(structure, disturbances, spec, start, tuning_options);
  if (!c.has_design) return c;
  tuning::TuningOptions rest = tuning_options;
  rest.max_seconds = std::max(1e-3, tuning_options.max_seconds - seconds_since(t0));
  // A tuning::Result carries no controller gains: the tradeoff's and table's points keep
  // the structure's.
  rest.sampled_gains = tuning::SampledGains::fixed;
  std::vector<ObserverDesign> extra;
  if (start) extra.push_back(*start);
  tuning::Result r = as_result(tune_sampled(structure, disturbances, spec, options, c, rest, extra));
  r.seconds = seconds_since(t0);
  r.iterations += c.iterations;
  return r;
}

implementation::SampledAnalysis analyse_on_sampled_loop(const ClosedLoop& loop, const Spec* spec,
                                                        const std::vector<double>& design_frequencies,
                                                        const implementation::ImplementationOptions& options) {
  const implementation::DiscreteController c =
      implementation::discretise(loop, 1.0 / *options.sampling_frequency_hz, options);
  return implementation::analyse_sampled(loop, analyse(loop), c, spec, design_frequencies);
}

bool meets_on_sampled_loop(const LoopStructure& structure, const ObserverDesign& d, const Spec& spec,
                           const std::vector<double>& design_frequencies,
                           const implementation::ImplementationOptions& options) {
  return verified(analyse_on_sampled_loop(ClosedLoop(structure, d), &spec, design_frequencies, options));
}

tuning::Domain sampled_domain(const LoopStructure& structure, const std::vector<Disturbance>& disturbances,
                              const implementation::ImplementationOptions& options) {
  if (!options.sampling_frequency_hz)
    throw InvalidArgument("implementation.sampling_frequency_hz", "is required to tune on the sampled loop");
  tuning::Domain d;
  d.tune = [structure, disturbances, options](const Spec& s, const std::optional<ObserverDesign>& start,
                                              const tuning::TuningOptions& o) {
    return tune_on_sampled_loop(structure, disturbances, s, options, start, o);
  };
  d.meets = [structure, disturbances, options](const ObserverDesign& design, const Spec& s) {
    return meets_on_sampled_loop(structure, design, s, design_frequencies(disturbances, s.design_frequencies), options);
  };
  return d;
}

RateSearch minimum_tuned_sampling_frequency(const LoopStructure& structure,
                                            const std::vector<Disturbance>& disturbances, const Spec& spec,
                                            implementation::ImplementationOptions options,
                                            const tuning::Result& continuous,
                                            const tuning::TuningOptions& tuning_options, int max_scan,
                                            double rel_tol, double first_hz) {
  RateSearch s;
  const std::vector<double> omegas = design_frequencies(disturbances, spec.design_frequencies);
  s.lower_bound_hz = highest_required(omegas, disturbances, spec) / M_PI;
  std::vector<ObserverDesign> passing;
  auto trial = [&](double fs) {
    options.sampling_frequency_hz = fs;
    SampledResult r = tune_sampled(structure, disturbances, spec, options, continuous, tuning_options, passing);
    RateTrial t;
    t.sampling_frequency_hz = fs;
    t.status = r.status;
    t.passed = r.verified();
    t.omega_o = r.has_design ? r.design.omega_o : 0.0;
    if (!t.passed && r.binding) t.binding = to_string(r.binding->kind);
    if (!t.passed && r.has_design && !r.sampled.stable) t.binding = "stability";
    s.trials.push_back(t);
    if (t.passed) passing.assign(1, r.design);
    return r;
  };
  double fs = std::max(1.05 * s.lower_bound_hz, first_hz), fail = 0.0;
  for (int k = 0; k < max_scan && !tuning_options.stop_requested(); ++k, fs *= 1.5) {
    SampledResult r = trial(fs);
    if (r.verified()) {
      s.found = true;
      s.best = std::move(r);
      break;
    }
    fail = fs;
    s.best = std::move(r);
  }
  if (!s.found) return s;
  double pass = fs;
  while (fail > 0.0 && pass / fail > 1.0 + rel_tol && !tuning_options.stop_requested()) {
    const double mid = std::sqrt(pass * fail);
    SampledResult r = trial(mid);
    if (r.verified()) {
      pass = mid;
      s.best = std::move(r);
    } else {
      fail = mid;
    }
  }
  s.minimum_sampling_frequency_hz = pass;
  return s;
}

}  // namespace rgeso::digital
