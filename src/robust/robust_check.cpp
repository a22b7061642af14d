#include "robust/robust_check.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <random>
#include <sstream>

#include "algebra/errors.h"
#include "algebra/scalar_solvers.h"
#include "lti/log_grid.h"

namespace rgeso::robust {

std::string to_string(Verdict v) {
  switch (v) {
    case Verdict::robustly_stable: return "robustly_stable";
    case Verdict::not_robust: return "not_robust";
    case Verdict::inconclusive: break;
  }
  return "inconclusive";
}

namespace {


struct Member {
  std::vector<cplx> poles;
  double abscissa = 0.0;
  bool stable = false;
};

struct Task {
  double a, b;
  FrequencyBox box;
  int depth;
};

struct PlainSample {
  double v, margin, tolerance, gap;
};

class Checker {
 public:
  Checker(const ClosedLoop& loop, std::vector<double> nominal, const RobustOptions& opt)
      : loop_(loop), ev_(loop, std::move(nominal)), opt_(opt) {}

  const ValueSetEvaluator& evaluator() const { return ev_; }
  std::size_t members_checked() const { return members_.size(); }
  const std::optional<CounterExample>& counter_example() const { return cex_; }

  // Poles of one member (cached by its frequencies); records the first unstable one.
  const Member& member(const std::vector<double>& w, const char* source) {
    auto it = members_.find(w);
    if (it != members_.end()) return it->second;
    ObserverDesign d = loop_.design();
    for (std::size_t i = 0; i < w.size(); ++i) d.resonances[i].omega = w[i];
    const ClosedLoopPoles p = closed_loop_poles(ClosedLoop(loop_.structure(), d), opt_.poles);
    Member m{p.poles, p.spectral_abscissa, p.stable};
    if (!m.stable && !cex_) cex_ = CounterExample{w, p.poles, p.spectral_abscissa, source};
    return members_.emplace(w, std::move(m)).first->second;
  }

  // Certifies [0, inf) for `box`; fills coverage and the plain-hull samples.
  void cover(const FrequencyBox& box, Coverage& cov, std::vector<PlainSample>& plain) {
    const std::size_t K = box.vertex_count();
    std::vector<Polynomial> polys;
    polys.reserve(K + 1);
    for (std::size_t k = 0; k < K; ++k) polys.push_back(ev_.polynomial(box.vertex(k)));
    const Polynomial g0 = ev_.polynomial(ev_.nominal());
    polys.push_back(g0);
    cov.low_end = constant_term_bound(polys);
    double start = 1.0;
    for (const cplx& p : nominal().poles) start = std::max(start, std::abs(p));
    for (double h : box.hi) start = std::max(start, h);
    cov.high_start = leading_term_bound(g0, polys, start);
    if (!(cov.low_end > 0.0)) cov.gaps.push_back({0.0, 0.0});
    if (!std::isfinite(cov.high_start)) cov.gaps.push_back({start, INFINITY});
    const double lo = cov.low_end > 0.0 ? cov.low_end : 1e-6 * start;
    const double hi = std::isfinite(cov.high_start) ? cov.high_start : start;
    std::vector<double> grid = log_grid(lo, hi, opt_.points_per_decade);
    auto add = [&](double v) {
      if (v > lo && v < hi) grid.push_back(v);
    };
    for (std::size_t i = 0; i < box.size(); ++i) {
      add(box.lo[i]);
      add(box.hi[i]);
      add(ev_.nominal()[i]);
    }
    for (const cplx& p : nominal().poles) add(std::abs(p.imag()));
    std::sort(grid.begin(), grid.end());
    grid.erase(std::unique(grid.begin(), grid.end()), grid.end());

    std::vector<Task> stack;
    for (std::size_t i = grid.size() - 1; i > 0; --i) stack.push_back({grid[i - 1], grid[i], box, 0});
    while (!stack.empty()) {
      if (cex_) return;  // a counter-example ends the certification attempt
      Task t = std::move(stack.back());
      stack.pop_back();
      if (cov.tests >= static_cast<std::size_t>(opt_.max_tests)) {
        cov.gaps.push_back({t.a, t.b});
        continue;
      }
      ++cov.tests;
      const double c = 0.5 * (t.a + t.b), h = 0.5 * (t.b - t.a);
      const VertexValues vals = ev_.vertex_values(c, t.box);
      const Hull hull = convex_hull(vals.value);
      const OriginMargin om = origin_margin(hull);
      double tol = 0.0;
      for (double e : vals.error) tol = std::max(tol, e);
      tol *= opt_.error_safety;
      if (t.depth == 0) plain.push_back({c, om.margin, tol, largest_angular_gap(vals.value)});
      if (!(om.margin > tol)) {
        // The hull at c contains (or touches) the origin: only a smaller box can help.
        if (cov.box_splits < opt_.max_box_splits && t.depth < opt_.max_box_depth) {
          const std::size_t dim = split_dimension(vals.value, t.box.size());
          auto halves = t.box.split(dim);
          ++cov.box_splits;
          cov.max_depth = std::max(cov.max_depth, t.depth + 1);
          stack.push_back({t.a, t.b, std::move(halves.second), t.depth + 1});
          stack.push_back({t.a, t.b, std::move(halves.first), t.depth + 1});
        } else {
          if (t.depth > 0) (void)member(t.box.centre(), "refinement");
          cov.gaps.push_back({t.a, t.b});
        }
        continue;
      }
      // Continuity bound on [a, b], for the direction u that separates the hull at c by
      // om.margin: for each v, min over the box of Re(conj(u) F(v, .)) is attained at a
      // vertex (multilinear), so it suffices that every vertex keeps Re(conj(u) F_k) > 0.
      // Two bounds per vertex, the better one counts (l = log F_k, |l'| <= L1, |l''| <= L2
      // from the poles of the vertex and the nominal member):
      //  first order:  |F_k(v) - F_k(c)| <= |F_k(c)| (exp(L1 h) - 1);
      //  second order: the chord through a and b, with |F_k''| <= |F_k(c)| e^(L1 h) (L1^2 + L2)
      //                and the interpolation error h^2/2 max|g''|.
      bool pass = true;
      if (h > 0.0) {
        const cplx u = om.nearest / std::abs(om.nearest);
        const double rt = opt_.poles.cross_check_tolerance;  // the poles are trusted to this (relative)
        const double s1 = log_derivative_bound(nominal().poles, t.a, t.b, rt);
        const double s2 = second_log_derivative_bound(nominal().poles, t.a, t.b, rt);
        VertexValues va, vb;
        bool ends = false;
        for (std::size_t k = 0; k < vals.value.size() && pass; ++k) {
          const Member& m = member(t.box.vertex(k), t.depth == 0 ? "vertex" : "refinement");
          if (cex_) return;
          const double l1 = s1 + log_derivative_bound(m.poles, t.a, t.b, rt);
          const double fc = std::abs(vals.value[k]);
          const double e = opt_.error_safety * vals.error[k];
          const double first = (std::conj(u) * vals.value[k]).real() - fc * std::expm1(l1 * h) - e;
          if (first > 0.0) continue;
          if (!ends) {
            va = ev_.vertex_values(t.a, t.box);
            vb = ev_.vertex_values(t.b, t.box);
            ends = true;
          }
          const double l2 = s2 + second_log_derivative_bound(m.poles, t.a, t.b, rt);
          const double ga = (std::conj(u) * va.value[k]).real() - opt_.error_safety * va.error[k];
          const double gb = (std::conj(u) * vb.value[k]).real() - opt_.error_safety * vb.error[k];
          const double second = std::min(ga, gb) - 0.5 * h * h * fc * std::exp(l1 * h) * (l1 * l1 + l2);
          if (!(second > 0.0)) pass = false;
        }
      }
      if (pass) {
        ++cov.intervals;
        continue;
      }
      if (t.b - t.a > opt_.min_interval_rel * c) {
        stack.push_back({c, t.b, t.box, t.depth});
        stack.push_back({t.a, c, std::move(t.box), t.depth});
      } else {
        cov.gaps.push_back({t.a, t.b});
      }
    }
    cov.certified = cov.gaps.empty();
  }

  const Member& nominal() { return member(ev_.nominal(), "nominal"); }

 private:
  // The dimension along which the vertex values spread most (largest |F_k - F_k'| over
  // vertex pairs that differ in that bit).
  static std::size_t split_dimension(const std::vector<cplx>& f, std::size_t N) {
    std::size_t best = 0;
    double spread = -1.0;
    for (std::size_t i = 0; i < N; ++i) {
      double s = 0.0;
      for (std::size_t k = 0; k < f.size(); ++k)
        if (!((k >> i) & 1u)) s = std::max(s, std::abs(f[k] - f[k | (std::size_t{1} << i)]));
      if (s > spread) {
        spread = s;
        best = i;
      }
    }
    return best;
  }

  const ClosedLoop& loop_;
  ValueSetEvaluator ev_;
  RobustOptions opt_;
  std::map<std::vector<double>, Member> members_;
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
      throw InvalidArgument("disturbances/" + std::to_string(i), "needs min <= frequency <= max, got [" + format_value(d[i].min) +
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

}  // namespace

void RobustOptions::validate() const {
  if (points_per_decade < 1) throw InvalidArgument("points_per_decade", "must be at least 1, got " + std::to_string(points_per_decade));
  if (max_box_splits < 0) throw InvalidArgument("max_box_splits", "must be non-negative, got " + std::to_string(max_box_splits));
  if (max_tests < 1) throw InvalidArgument("max_tests", "must be at least 1, got " + std::to_string(max_tests));
  if (max_box_depth < 0 || max_box_depth > 60)
    throw InvalidArgument("max_box_depth", "must be in [0, 60], got " + std::to_string(max_box_depth));
  if (!(min_interval_rel > 0.0 && min_interval_rel < 1.0))
    throw InvalidArgument("min_interval_rel", "must be in (0, 1), got " + format_value(min_interval_rel));
  if (!(error_safety >= 1.0) || !std::isfinite(error_safety))
    throw InvalidArgument("error_safety", "must be finite and at least 1, got " + format_value(error_safety));
  if (random_members < 0) throw InvalidArgument("random_members", "must be non-negative, got " + std::to_string(random_members));
  if (!(variation_resolution > 0.0 && variation_resolution <= 0.5))
    throw InvalidArgument("variation_resolution", "must be in (0, 0.5], got " + format_value(variation_resolution));
  if (!(variation_max > 0.0 && variation_max < 1.0))
    throw InvalidArgument("variation_max", "must be in (0, 1), got " + format_value(variation_max));
  if (!(poles.stability_tolerance >= 0.0)) throw InvalidArgument("poles/stability_tolerance", "must be non-negative");
}

std::vector<Disturbance> with_variation(const std::vector<Disturbance>& d, double F) {
  if (!(F >= 0.0 && F < 1.0)) throw InvalidArgument("variation", "must be in [0, 1), got " + format_value(F));
  std::vector<Disturbance> out = d;
  for (auto& x : out) {
    x.min = x.frequency * (1.0 - F);
    x.max = x.frequency * (1.0 + F);
  }
  return out;
}

RobustResult check_family(const ClosedLoop& loop, const std::vector<Disturbance>& disturbances, const RobustOptions& opt) {
  const auto t0 = std::chrono::steady_clock::now();
  opt.validate();
  check_ranges(loop, disturbances);
  RobustResult r;
  r.ranges = disturbances;
  for (const auto& d : disturbances)
    r.variation = std::max({r.variation, (d.frequency - d.min) / d.frequency, (d.max - d.frequency) / d.frequency});
  r.variation = std::round(r.variation * 1e12) / 1e12;  // f (1 -+ F) round trip: report F, not its rounding
  const FrequencyBox box = box_of(disturbances);
  Checker ck(loop, nominal_of(disturbances), opt);

  // A stable member (56): the nominal one.
  const Member& nom = ck.nominal();
  r.nominal_stable = nom.stable;
  r.nominal_spectral_abscissa = nom.abscissa;
  // Invariant degree (56): Rd, Rn are monic, so every member's leading coefficient is
  // that of Cd (+ Cn when of equal degree); checked on the vertices.
  const Polynomial g0 = ck.evaluator().polynomial(ck.evaluator().nominal());
  r.invariant_degree = g0.degree() >= 0;
  for (std::size_t k = 0; k < box.vertex_count(); ++k) {
    const Polynomial p = ck.evaluator().polynomial(box.vertex(k));
    if (p.degree() != g0.degree() || std::abs(p.leading() - g0.leading()) > 1e-12 * std::abs(g0.leading()))
      r.invariant_degree = false;
  }
  // Counter-example search: every vertex, then seeded random members.
  if (!ck.counter_example())
    for (std::size_t k = 0; k < box.vertex_count() && !ck.counter_example(); ++k) (void)ck.member(box.vertex(k), "vertex");
  std::mt19937_64 rng(opt.seed);
  for (int s = 0; s < opt.random_members && !ck.counter_example(); ++s) {
    std::vector<double> w(box.size());
    for (std::size_t i = 0; i < box.size(); ++i) w[i] = std::uniform_real_distribution<double>(box.lo[i], box.hi[i])(rng);
    (void)ck.member(w, "random");
  }

  std::vector<PlainSample> plain;
  if (!ck.counter_example()) {
    if (box.size() == 0) {
      // GESO or no resonance: the family is the nominal member alone.
      r.coverage.low_end = INFINITY;
      r.coverage.high_start = 0.0;
      r.coverage.certified = true;
    } else {
      ck.cover(box, r.coverage, plain);
    }
  }
  if (!plain.empty()) {
    std::sort(plain.begin(), plain.end(), [](const PlainSample& a, const PlainSample& b) { return a.v < b.v; });
    std::vector<double> v, m, g;
    for (const auto& p : plain) {
      v.push_back(p.v);
      m.push_back(p.margin);
      g.push_back(p.gap);
    }
    const ValueSetEvaluator& ev = ck.evaluator();
    auto margin_at = [&](double x) { return origin_margin(convex_hull(ev.vertex_values(x, box).value)).margin; };
    auto gap_at = [&](double x) { return largest_angular_gap(ev.vertex_values(x, box).value); };
    std::tie(r.critical_frequency, r.min_margin) = refine_min(v, m, margin_at);
    std::tie(r.angular_gap_frequency, r.min_angular_gap) = refine_min(v, g, gap_at);
    const VertexValues at = ev.vertex_values(r.critical_frequency, box);
    r.tolerance = opt.error_safety * *std::max_element(at.error.begin(), at.error.end());
    r.plain_hull_sufficient = std::all_of(plain.begin(), plain.end(), [](const PlainSample& p) { return p.margin > p.tolerance; });
  } else if (box.size() == 0) {
    r.min_margin = INFINITY;
    r.min_angular_gap = 2.0 * M_PI;
    r.plain_hull_sufficient = true;
  }
  r.members_checked = ck.members_checked();
  r.counter_example = ck.counter_example();

  if (r.counter_example) {
    r.verdict = Verdict::not_robust;
    r.reason = "the " + r.counter_example->source + " member with w = (";
    for (std::size_t i = 0; i < r.counter_example->omega.size(); ++i)
      r.reason += (i ? ", " : "") + format_value(r.counter_example->omega[i]);
    r.reason += ") rad/s has a closed-loop pole with Re = " + format_value(r.counter_example->spectral_abscissa);
  } else if (!r.invariant_degree) {
    r.verdict = Verdict::inconclusive;
    r.reason = "the degree of Gc(s, w) is not invariant over the box, so zero exclusion (56) does not apply";
  } else if (!r.coverage.certified) {
    r.verdict = Verdict::inconclusive;
    std::ostringstream o;
    o << "zero exclusion could not be certified on " << r.coverage.gaps.size() << " frequency interval(s)";
    if (!r.coverage.gaps.empty())
      o << ", first [" << format_value(r.coverage.gaps.front().first) << ", " << format_value(r.coverage.gaps.front().second) << "] rad/s";
    o << " (box splits " << r.coverage.box_splits << " of " << opt.max_box_splits << ", tests " << r.coverage.tests << ")";
    r.reason = o.str();
  } else {
    r.verdict = Verdict::robustly_stable;
    r.reason = r.plain_hull_sufficient
                   ? "the origin is outside every value-set hull (57) on a certified cover of [0, inf)"
                   : "the origin is outside the union of the refined value-set hulls on a certified cover of [0, inf) (" +
                         std::to_string(r.coverage.box_splits) + " box splits; the single hull fails near " +
                         format_value(r.critical_frequency) + " rad/s)";
  }

  if (opt.certify_variation && box.size() > 0) {
    // A certified symmetric box is a known lower end; a counter-example's relative
    // distance from nominal is a known upper end.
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
    if (!r.nominal_stable) {
      r.certified_variation = 0.0;
    } else {
      const VariationResult cv = certified_variation(loop, nominal_of(disturbances), opt, std::min(good, opt.variation_max), bad);
      r.certified_variation = cv.value;
      r.certified_variation_probes = cv.probes;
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
  std::vector<Disturbance> base;
  for (double w : nominal) base.push_back({w, w, w});
  VariationResult out;
  auto certified = [&](double F) {
    ++out.probes;
    try {
      return check_family(loop, with_variation(base, F), probe).verdict == Verdict::robustly_stable;
    } catch (const NumericalError&) {
      return false;  // a member whose poles cannot be trusted: not certified at this F
    }
  };
  double lo = std::max(0.0, known_good);
  double hi = known_bad >= 0.0 ? std::min(known_bad, opt.variation_max) : opt.variation_max;
  if (known_bad < 0.0 && certified(hi)) {
    out.value = hi;
    return out;
  }
  if (hi <= lo) {
    out.value = hi;
    return out;
  }
  while (hi - lo > opt.variation_resolution) {
    const double mid = 0.5 * (lo + hi);
    (certified(mid) ? lo : hi) = mid;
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
