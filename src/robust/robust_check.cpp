#include "robust/robust_check.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <random>
#include <sstream>

#include "algebra/errors.h"
#include "algebra/scalar_solvers.h"
#include "robust/coverage.h"
#include "robust/factor_bound.h"
#include "algebra/parallel.h"
#include "robust/witness.h"

namespace rgeso::robust {

std::string to_string(GapCause c) {
  switch (c) {
    case GapCause::constant_term: return "constant_term";
    case GapCause::leading_terms: return "leading_terms";
    case GapCause::test_budget: return "test_budget";
    case GapCause::split_budget: return "split_budget";
    case GapCause::box_depth: return "box_depth";
    case GapCause::unstable_member: return "unstable_member";
    case GapCause::time_budget: return "time_budget";
    case GapCause::resolution: break;
  }
  return "resolution";
}

namespace {

struct Member {
  std::vector<cplx> poles;
  double abscissa = 0.0;
  bool stable = false;
};

// Pole computations of members: computed in parallel, recorded in order up to the first
// unstable one (the counter-example), so what is recorded does not depend on the
// thread count.
class Members {
 public:
  Members(const ClosedLoop& loop, const RobustOptions& opt) : loop_(loop), opt_(opt) {}

  Member compute(const std::vector<double>& w) const {
    ObserverDesign d = loop_.design();
    for (std::size_t i = 0; i < w.size(); ++i) d.resonances[i].omega = w[i];
    const ClosedLoopPoles p = closed_loop_poles(ClosedLoop(loop_.structure(), d), opt_.poles);
    return {p.poles, p.spectral_abscissa, p.stable};
  }

  // Checks `ws` (those not yet known), stopping at the first unstable one.
  void check(const std::vector<std::vector<double>>& ws, const char* source) {
    if (cex_) return;
    std::vector<std::size_t> todo;
    for (std::size_t i = 0; i < ws.size(); ++i)
      if (!known_.count(ws[i])) todo.push_back(i);
    std::vector<Member> m(todo.size());
    parallel_for(todo.size(), static_cast<std::size_t>(std::max(0, opt_.jobs)), "robust.jobs", [&](std::size_t i) { m[i] = compute(ws[todo[i]]); });
    for (std::size_t i = 0; i < todo.size() && !cex_; ++i) record(ws[todo[i]], std::move(m[i]), source);
  }

  // One member (sequential searches); returns its spectral abscissa.
  double check_one(const std::vector<double>& w, const char* source) {
    auto it = known_.find(w);
    if (it != known_.end()) return it->second.abscissa;
    Member m = compute(w);
    const double a = m.abscissa;
    record(w, std::move(m), source);
    return a;
  }

  const Member& at(const std::vector<double>& w) const { return known_.at(w); }
  std::vector<double> least_stable() const {
    auto it = std::max_element(known_.begin(), known_.end(),
                               [](const auto& x, const auto& y) { return x.second.abscissa < y.second.abscissa; });
    return it->first;
  }
  std::size_t size() const { return known_.size(); }
  const std::optional<CounterExample>& counter_example() const { return cex_; }

 private:
  void record(const std::vector<double>& w, Member m, const char* source) {
    // A witness needs a pole in the closed right half-plane; a member that is stable
    // only within the stability tolerance is not certified, but not a witness either.
    if (!m.stable && m.abscissa >= 0.0 && !cex_) cex_ = CounterExample{w, m.poles, m.abscissa, source};
    known_.emplace(w, std::move(m));
  }

  const ClosedLoop& loop_;
  const RobustOptions& opt_;
  std::map<std::vector<double>, Member> known_;
  std::optional<CounterExample> cex_;
};

FrequencyBox box_of(const std::vector<Disturbance>& d) {
  FrequencyBox b;
  for (const auto& x : d) {
    b.lo.push_back(x.min);
    b.hi.push_back(x.max);
  }
  return b;
}

std::vector<double> nominal_of(const std::vector<Disturbance>& d) {
  std::vector<double> w;
  w.reserve(d.size());
  for (const auto& x : d) w.push_back(x.frequency);
  return w;
}

void check_ranges(const ClosedLoop& loop, const std::vector<Disturbance>& d) {
  const std::size_t N = loop.has_resonance() ? loop.design().resonances.size() : 0;
  if (d.size() != N)
    throw InvalidArgument("disturbances", "the family needs one range per resonance of the loop (" + std::to_string(N) +
                                              "), got " + std::to_string(d.size()));
  for (std::size_t i = 0; i < d.size(); ++i)
    if (!(d[i].min <= d[i].frequency && d[i].frequency <= d[i].max))
      throw InvalidArgument(field_path("disturbances", i), "needs min <= frequency <= max, got [" + format_value(d[i].min) +
                                                                      ", " + format_value(d[i].frequency) + ", " + format_value(d[i].max) + "]");
  box_of(d).validate();
}

// Refines the minimum of a sampled function of v by Brent's method between the
// neighbours of the smallest sample.
template <class F>
std::pair<double, double> refine_min(const std::vector<double>& v, const std::vector<double>& y, F f) {
  const std::size_t i = static_cast<std::size_t>(std::min_element(y.begin(), y.end()) - y.begin());
  double best_v = v[i], best = y[i];
  const double a = i > 0 ? v[i - 1] : v[i], b = i + 1 < v.size() ? v[i + 1] : v[i];
  if (b > a) {
    double fmax = 0.0;
    const double x = brent_maximise([&](double t) { return -f(t); }, a, b, &fmax, 1e-10);
    if (-fmax < best) {
      best = -fmax;
      best_v = x;
    }
  }
  return {best_v, best};
}

std::vector<std::vector<double>> vertices_of(const FrequencyBox& box) {
  std::vector<std::vector<double>> out;
  for (std::size_t k = 0; k < box.vertex_count(); ++k) out.push_back(box.vertex(k));
  return out;
}

// The seeded uniformly random members of the counter-example search.
std::vector<std::vector<double>> random_members(const FrequencyBox& box, const RobustOptions& opt) {
  std::mt19937_64 rng(opt.seed);
  std::vector<std::vector<double>> out;
  for (int s = 0; s < opt.random_members; ++s) {
    std::vector<double> w(box.size());
    for (std::size_t i = 0; i < box.size(); ++i) w[i] = std::uniform_real_distribution<double>(box.lo[i], box.hi[i])(rng);
    out.push_back(std::move(w));
  }
  return out;
}

// Invariant degree (56): Rd, Rn are monic, so every member's leading coefficient is that
// of Cd (+ Cn when of equal degree); checked on the vertices.
bool invariant_degree(const ValueSetEvaluator& ev, const FrequencyBox& box) {
  const Polynomial g0 = ev.polynomial(ev.nominal());
  bool same = g0.degree() >= 0;
  for (std::size_t k = 0; k < box.vertex_count(); ++k) {
    const Polynomial p = ev.polynomial(box.vertex(k));
    if (p.degree() != g0.degree() || std::abs(p.leading() - g0.leading()) > 1e-12 * std::abs(g0.leading())) same = false;
  }
  return same;
}

// The plain single-hull diagnostics over the sampled frequencies, refined by Brent.
void plain_diagnostics(RobustResult& r, const std::vector<PlainSample>& plain, const ValueSetEvaluator& ev,
                       const FrequencyBox& box, const RobustOptions& opt) {
  std::vector<double> v, m, g;
  for (const auto& p : plain) {
    v.push_back(p.v);
    m.push_back(p.margin);
    g.push_back(p.gap);
  }
  auto margin_at = [&](double x) { return origin_margin(convex_hull(ev.vertex_values(x, box).value)).margin; };
  auto gap_at = [&](double x) { return largest_angular_gap(ev.vertex_values(x, box).value); };
  std::tie(r.critical_frequency, r.min_margin) = refine_min(v, m, margin_at);
  std::tie(r.angular_gap_frequency, r.min_angular_gap) = refine_min(v, g, gap_at);
  const VertexValues at = ev.vertex_values(r.critical_frequency, box);
  r.tolerance = opt.error_safety * *std::max_element(at.error.begin(), at.error.end());
  r.plain_hull_sufficient = std::all_of(plain.begin(), plain.end(), [](const PlainSample& p) { return p.margin > p.tolerance; });
}

// Up to four uncovered pieces to search, the most localised first: pieces where the
// refinement itself stopped (depth or resolution) before those a budget cut off, then
// the narrowest boxes; at most one per 1 % of frequency.
std::vector<Gap> search_targets(std::vector<Gap> gaps) {
  auto volume = [](const Gap& g) {
    double vol = 1.0;
    for (std::size_t i = 0; i < g.box.size(); ++i) vol *= (g.box.hi[i] - g.box.lo[i]) / g.box.hi[i];
    return vol;
  };
  auto budget = [](const Gap& g) {
    return g.cause == GapCause::test_budget || g.cause == GapCause::split_budget || g.cause == GapCause::time_budget;
  };
  std::stable_sort(gaps.begin(), gaps.end(), [&](const Gap& x, const Gap& y) {
    if (budget(x) != budget(y)) return !budget(x);
    return volume(x) < volume(y);
  });
  std::vector<Gap> out;
  for (const Gap& g : gaps) {
    if (out.size() >= 4) break;
    if (g.box.size() == 0 || !std::isfinite(g.b)) continue;
    bool near = false;
    for (const Gap& o : out) near = near || std::abs(0.5 * (g.a + g.b) - 0.5 * (o.a + o.b)) <= 0.01 * g.b;
    if (!near) out.push_back(g);
  }
  return out;
}

std::string omega_text(const std::vector<double>& w) {
  std::string s = "(";
  for (std::size_t i = 0; i < w.size(); ++i) s += (i ? ", " : "") + format_value(w[i]);
  return s + ")";
}

std::string cause_text(GapCause c, const RobustOptions& opt) {
  switch (c) {
    case GapCause::constant_term: return "the constant terms of the vertices do not share a sign";
    case GapCause::leading_terms: return "the leading-term bound does not close";
    case GapCause::test_budget: return "the test budget (max_tests " + std::to_string(opt.max_tests) + ") ran out";
    case GapCause::split_budget:
      return opt.max_box_splits == 0 ? "the plain hull holds the origin and box splitting is off (max_box_splits 0)"
                                     : "the box-split budget (max_box_splits " + std::to_string(opt.max_box_splits) + ") ran out";
    case GapCause::box_depth: return "boxes reached max_box_depth " + std::to_string(opt.max_box_depth);
    case GapCause::unstable_member: return "an unstable member was found there first";
    case GapCause::time_budget: return "the time budget ended before it was examined";
    case GapCause::resolution: break;
  }
  return "intervals reached the resolution min_interval_rel " + format_value(opt.min_interval_rel);
}

void decide(RobustResult& r, const RobustOptions& opt) {
  if (r.counter_example) {
    r.verdict = Verdict::not_robust;
    r.reason = "the " + r.counter_example->source + " member with w = " + omega_text(r.counter_example->omega) +
               " rad/s has a closed-loop pole with Re = " + format_value(r.counter_example->spectral_abscissa);
  } else if (!r.nominal_stable) {
    r.verdict = Verdict::inconclusive;
    r.reason = "the nominal member is stable only within the stability tolerance (max Re p = " +
               format_value(r.nominal_spectral_abscissa) + "), so (56) has no stable member to start from";
  } else if (!r.invariant_degree) {
    r.verdict = Verdict::inconclusive;
    r.reason = "the degree of Gc(s, w) is not invariant over the box, so zero exclusion (56) does not apply";
  } else if (!r.coverage.certified) {
    r.verdict = Verdict::inconclusive;
    std::ostringstream o;
    if (r.budget_ended) o << "the time budget ended before the cover was complete: ";
    o << "zero exclusion could not be certified on " << r.coverage.uncovered.size() << " frequency band(s)";
    if (!r.coverage.uncovered.empty()) {
      const UncoveredBand& b = r.coverage.uncovered.front();
      o << ", first [" << format_value(b.from) << ", " << format_value(b.to) << "] rad/s, where ";
      for (std::size_t i = 0; i < b.causes.size(); ++i) o << (i ? "; " : "") << cause_text(b.causes[i], opt);
    }
    o << " (box splits " << r.coverage.box_splits << " of " << opt.max_box_splits << ", tests " << r.coverage.tests << " of "
      << opt.max_tests << "); no unstable member was found";
    r.reason = o.str();
  } else {
    r.verdict = Verdict::robustly_stable;
    r.reason = r.plain_hull_sufficient
                   ? "the origin is outside every value-set hull (57) on a certified cover of [0, inf)"
                   : "zero exclusion is certified on a cover of [0, inf) by the factor bound and the refined value-set hulls (" +
                         std::to_string(r.coverage.box_splits) + " box splits; the single hull fails near " +
                         format_value(r.critical_frequency) + " rad/s)";
  }
}

// The counter-example, or the vertex whose value is nearest the origin (in the
// separating direction of the plain hull) at the critical frequency.
std::optional<WorstCaseMember> worst_case(const RobustResult& r, const Members& mem, const ValueSetEvaluator& ev,
                                          const FrequencyBox& box) {
  if (r.counter_example) {
    const CounterExample& c = *r.counter_example;
    WorstCaseMember w{c.omega, 0.0, c.spectral_abscissa, "counter_example"};
    double re = -INFINITY;
    for (const cplx& p : c.poles)
      if (p.real() > re) {
        re = p.real();
        w.frequency = std::abs(p.imag());
      }
    return w;
  }
  if (box.size() == 0 || !(r.critical_frequency > 0.0)) return std::nullopt;
  const VertexValues vals = ev.vertex_values(r.critical_frequency, box);
  const OriginMargin om = origin_margin(convex_hull(vals.value));
  const cplx u = std::abs(om.nearest) > 0.0 ? om.nearest / std::abs(om.nearest) : cplx(1.0);
  std::size_t k = 0;
  for (std::size_t i = 1; i < vals.value.size(); ++i)
    if ((std::conj(u) * vals.value[i]).real() < (std::conj(u) * vals.value[k]).real()) k = i;
  const std::vector<double> w = box.vertex(k);
  return WorstCaseMember{w, r.critical_frequency, mem.at(w).abscissa, "critical_vertex"};
}

}  // namespace

void RobustOptions::validate() const {
  check_fields(*this, "robust");
  if (!(min_interval_rel > 0.0 && min_interval_rel < 1.0))
    throw InvalidArgument("robust.min_interval_rel", "must be in (0, 1), got " + format_value(min_interval_rel));
  if (!(poles.stability_tolerance >= 0.0))
    throw InvalidArgument("robust.poles.stability_tolerance", "must be >= 0, got " + format_value(poles.stability_tolerance));
  if (jobs < 0 || jobs > 1024) throw InvalidArgument("robust.jobs", "must be in [0, 1024] (0: the cores present), got " + std::to_string(jobs));
}

std::vector<Disturbance> with_variation(const std::vector<Disturbance>& d, double F) {
  if (!(F >= 0.0 && F < 1.0)) throw InvalidArgument("robust.variation", "must be in [0, 1), got " + format_value(F));
  std::vector<Disturbance> out = d;
  for (auto& x : out) {
    x.min = x.frequency * (1.0 - F);
    x.max = x.frequency * (1.0 + F);
  }
  return out;
}

namespace {

// certified_variation with the bracket this check already gives: a certified symmetric
// box is a known lower end, a counter-example's relative distance from nominal a known
// upper end.
VariationResult bracketed_variation(const ClosedLoop& loop, const std::vector<Disturbance>& disturbances, const RobustResult& r,
                                    const RobustOptions& opt) {
  if (!r.nominal_stable) return {};
  double good = 0.0, bad = -1.0;
  bool symmetric = true;
  for (const auto& d : disturbances)
    symmetric = symmetric && std::abs((d.frequency - d.min) - (d.max - d.frequency)) <= 1e-12 * d.frequency;
  if (r.verdict == Verdict::robustly_stable) good = symmetric ? r.variation : 0.0;
  if (r.counter_example) {
    bad = 0.0;
    for (std::size_t i = 0; i < disturbances.size(); ++i)
      bad = std::max(bad, std::abs(r.counter_example->omega[i] / disturbances[i].frequency - 1.0));
  }
  return certified_variation(loop, nominal_of(disturbances), opt, std::min(good, opt.variation_max), bad);
}

}  // namespace

std::optional<std::chrono::steady_clock::time_point> check_deadline(const RobustOptions& opt,
                                                                    std::chrono::steady_clock::time_point t0) {
  std::optional<std::chrono::steady_clock::time_point> d = opt.deadline;
  if (opt.max_seconds > 0.0) {
    const auto end = t0 + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                              std::chrono::duration<double>(opt.max_seconds));
    if (!d || end < *d) d = end;
  }
  return d;
}

bool expired(const std::optional<std::chrono::steady_clock::time_point>& deadline) {
  return deadline && std::chrono::steady_clock::now() >= *deadline;
}

RobustResult check_family(const ClosedLoop& loop, const std::vector<Disturbance>& disturbances,
                          const RobustOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  options.validate();
  // One wall-clock end for every part of the check (cover, searches, certified variation).
  RobustOptions opt = options;
  opt.deadline = check_deadline(options, t0);
  opt.max_seconds = 0.0;
  check_ranges(loop, disturbances);
  RobustResult r;
  r.ranges = disturbances;
  for (const auto& d : disturbances)
    r.variation = std::max({r.variation, (d.frequency - d.min) / d.frequency, (d.max - d.frequency) / d.frequency});
  r.variation = std::round(r.variation * 1e12) / 1e12;  // f (1 -+ F) round trip: report F, not its rounding
  const FrequencyBox box = box_of(disturbances);
  const ValueSetEvaluator ev(loop, nominal_of(disturbances));
  Members mem(loop, opt);

  // The hypotheses of (56): a stable member (the nominal one) and invariant degree.
  mem.check({ev.nominal()}, "nominal");
  r.nominal_stable = mem.at(ev.nominal()).stable;
  r.nominal_spectral_abscissa = mem.at(ev.nominal()).abscissa;
  r.invariant_degree = invariant_degree(ev, box);
  // Counter-example search: every vertex, then seeded random members.
  const std::vector<std::vector<double>> vertices = vertices_of(box);
  mem.check(vertices, "vertex");
  mem.check(random_members(box, opt), "random");

  std::size_t in_cover = 0;  // members of the searches inside the cover
  if (!mem.counter_example()) {
    if (box.size() == 0) {
      // GESO or no resonance: the family is the nominal member alone.
      r.coverage.low_end = INFINITY;
      r.coverage.high_start = 0.0;
      r.coverage.certified = true;
      r.min_margin = INFINITY;
      r.min_angular_gap = 2.0 * M_PI;
      r.plain_hull_sufficient = true;
    } else {
      const FactorBound factor(loop);
      std::vector<std::vector<cplx>> vertex_poles;
      vertex_poles.reserve(vertices.size());
      for (const auto& w : vertices) vertex_poles.push_back(mem.at(w).poles);
      const CoverResult c = cover({loop, ev, factor, box, mem.at(ev.nominal()).poles, vertex_poles, opt});
      r.coverage = c.coverage;
      if (!c.plain.empty()) plain_diagnostics(r, c.plain, ev, box, opt);
      in_cover = c.members_evaluated;
      if (c.witness) (void)mem.check_one(*c.witness, "search");
      const Abscissa by_members = [&](const std::vector<double>& w) { return mem.check_one(w, "search"); };
      if (opt.witness_search && !r.coverage.certified && !mem.counter_example() && !expired(opt.deadline)) {
        for (const Gap& g : search_targets(c.gaps)) {
          if (mem.counter_example() || expired(opt.deadline)) break;
          (void)search_unstable(loop, g.box, 0.5 * (g.a + g.b), g.box.centre(), by_members);
        }
        // Then over the whole box from the least stable member met so far.
        if (!mem.counter_example() && !expired(opt.deadline)) {
          const std::vector<double> start = mem.least_stable();
          (void)search_unstable(loop, box, r.coverage.low_end, start, by_members);
        }
      }
    }
  }
  r.members_checked = mem.size() + in_cover;
  r.counter_example = mem.counter_example();
  r.budget_ended = std::find(r.coverage.gap_causes.begin(), r.coverage.gap_causes.end(), GapCause::time_budget) !=
                   r.coverage.gap_causes.end();
  decide(r, opt);
  r.worst_case = worst_case(r, mem, ev, box);
  if (opt.certify_variation && box.size() > 0) {
    const VariationResult cv = bracketed_variation(loop, disturbances, r, opt);
    r.certified_variation = cv.value;
    r.certified_variation_probes = cv.probes;
    if (cv.budget_ended) {
      r.budget_ended = true;
      r.reason += "; the time budget ended during the certified variation (a certified lower bound, coarser than "
                  "variation_resolution)";
    }
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

VariationResult certified_variation(const ClosedLoop& loop, const std::vector<double>& nominal, const RobustOptions& opt,
                                    double known_good, double known_bad) {
  opt.validate();
  RobustOptions probe = opt;
  probe.certify_variation = false;
  probe.random_members = 0;  // certification is a proof; sampling adds nothing to it
  probe.witness_search = false;
  // Each probe gets a hundredth of the check's budgets: a family that needs more counts
  // as not certified at that F, which keeps the result a certified lower bound.
  probe.max_tests = std::max(1000, opt.max_tests / 100);
  probe.max_box_splits = opt.max_box_splits == 0 ? 0 : std::max(100, opt.max_box_splits / 100);
  std::vector<Disturbance> base;
  base.reserve(nominal.size());
  for (double w : nominal) base.push_back({w, w, w});
  VariationResult out;
  // Every probe shares the caller's wall-clock end; a probe the budget cut short is no
  // answer at its F, and the bisection stops with the last certified F.
  probe.deadline = check_deadline(opt, std::chrono::steady_clock::now());
  probe.max_seconds = 0.0;
  auto certified = [&](double F) {
    ++out.probes;
    try {
      const RobustResult pr = check_family(loop, with_variation(base, F), probe);
      if (pr.budget_ended) out.budget_ended = true;
      return pr.verdict == Verdict::robustly_stable;
    } catch (const NumericalError&) {
      return false;  // a member whose poles cannot be trusted: not certified at this F
    }
  };
  double lo = std::max(0.0, known_good);
  double hi = known_bad >= 0.0 ? std::min(known_bad, opt.variation_max) : opt.variation_max;
  if (expired(probe.deadline)) {
    out.budget_ended = true;
    out.value = std::min(lo, hi);
    return out;
  }
  if (known_bad < 0.0 && certified(hi)) {
    out.value = hi;
    return out;
  }
  if (hi <= lo) {
    out.value = hi;
    return out;
  }
  while (hi - lo > opt.variation_resolution && !out.budget_ended) {
    const double mid = 0.5 * (lo + hi);
    const bool ok = certified(mid);
    if (out.budget_ended && !ok) break;  // cut short: no verdict at mid
    (ok ? lo : hi) = mid;
  }
  out.value = lo;
  return out;
}

std::vector<ValueSetSample> value_set_samples(const ClosedLoop& loop, const std::vector<Disturbance>& disturbances,
                                              const std::vector<double>& frequencies, double error_safety) {
  check_ranges(loop, disturbances);
  const ValueSetEvaluator ev(loop, nominal_of(disturbances));
  const FrequencyBox box = box_of(disturbances);
  std::vector<ValueSetSample> out;
  for (double v : frequencies) {
    ValueSetSample s;
    s.v = v;
    const VertexValues vals = ev.vertex_values(v, box);
    s.values = vals.value;
    s.hull = convex_hull(vals.value);
    s.margin = origin_margin(s.hull).margin;
    s.tolerance = error_safety * *std::max_element(vals.error.begin(), vals.error.end());
    s.angular_gap = largest_angular_gap(vals.value);
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace rgeso::robust
