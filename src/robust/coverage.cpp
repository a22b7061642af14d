#include "robust/coverage.h"

#include <algorithm>
#include <atomic>
#include <cmath>

#include "robust/hull.h"
#include "robust/joint_bound.h"
#include "lti/log_grid.h"
#include "observer/analysis.h"
#include "algebra/parallel.h"
#include "robust/witness.h"

namespace rgeso::robust {

namespace {

// One test: the frequency interval [a, b] and one t-interval per resonance. `unsplit`:
// the t-box is the whole family's over [a, b] (the hull test may use the box's vertices).
struct Task {
  double a = 0.0, b = 0.0;
  std::vector<Range> t;
  std::vector<int> depth;  // bisections of t along each resonance
  bool unsplit = true;
};

struct Caps {
  std::size_t tests = 0;
  int splits = 0;
};

// The result of one grid interval's tree.
struct Piece {
  std::size_t tests = 0, intervals = 0, factor_intervals = 0, joint_intervals = 0;
  int splits = 0, max_depth = 0;
  std::vector<PlainSample> plain;
  std::vector<Gap> gaps;
  std::optional<std::vector<double>> witness;
  int searches = 0;
  std::size_t members_evaluated = 0;
};

// The exact t-box of the family over [a, b] (intersected with `within` when given).
std::vector<Range> family_t(const FrequencyBox& box, double a, double b, const std::vector<Range>* within = nullptr) {
  std::vector<Range> t(box.size());
  for (std::size_t i = 0; i < box.size(); ++i) {
    t[i] = t_range(box.lo[i] * box.lo[i], box.hi[i] * box.hi[i], a, b);
    if (within) t[i] = {std::max(t[i].lo, (*within)[i].lo), std::min(t[i].hi, (*within)[i].hi)};
  }
  return t;
}

// A box of w that holds every member of the task: w^2 = v (t + v) over the corners
// (and the turning point v = -t/2 of that convex function of v), clipped to the family.
FrequencyBox members_box(const FrequencyBox& box, const Task& k) {
  FrequencyBox out = box;
  for (std::size_t i = 0; i < box.size(); ++i) {
    double lo = INFINITY, hi = -INFINITY;
    for (double v : {k.a, k.b})
      for (double t : {k.t[i].lo, k.t[i].hi}) {
        lo = std::min(lo, v * (t + v));
        hi = std::max(hi, v * (t + v));
      }
    if (-0.5 * k.t[i].hi <= k.b && -0.5 * k.t[i].lo >= k.a) lo = -INFINITY;
    out.lo[i] = std::clamp(std::sqrt(std::max(lo, 0.0)), box.lo[i], box.hi[i]);
    out.hi[i] = std::clamp(std::sqrt(std::max(hi, 0.0)), box.lo[i], box.hi[i]);
  }
  return out;
}

class Tree {
 public:
  explicit Tree(const CoverInputs& in) : in_(in), opt_(in.options), joint_(in.loop) {}

  Piece run(double a, double b, Caps caps) const {
    Piece p;
    std::vector<Task> stack;
    stack.push_back({a, b, family_t(in_.box, a, b), std::vector<int>(in_.box.size(), 0), true});
    while (!stack.empty()) {
      Task k = std::move(stack.back());
      stack.pop_back();
      if (p.tests >= caps.tests) {
        gap(p, k, GapCause::test_budget);
        continue;
      }
      if (expired(opt_.deadline)) {
        gap(p, k, GapCause::time_budget);
        continue;
      }
      ++p.tests;
      // A tree that runs long is deep in trouble (depth first): look for an unstable
      // member around the piece at hand.
      if (p.tests == 1000 || p.tests == 10000) {
        search(p, members_box(in_.box, k), 0.5 * (k.a + k.b));
        if (p.witness) stack.push_back(std::move(k));
      }
      if (!p.witness) test(p, std::move(k), caps, stack);
      if (p.witness) {
        // The family is not robust: the rest of this tree is not examined.
        for (const Task& rest : stack) gap(p, rest, GapCause::unstable_member);
        break;
      }
    }
    return p;
  }

 private:
  // The resonance along which the vertex values spread most (largest |F_k - F_k'| over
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

  void gap(Piece& p, const Task& k, GapCause cause) const {
    p.gaps.push_back({k.a, k.b, cause, members_box(in_.box, k)});
    // Where refinement itself stopped the piece is small and near trouble: look there
    // for an unstable member (twice per tree at most).
    if (!opt_.witness_search || p.witness || p.searches >= 2 || (cause != GapCause::box_depth && cause != GapCause::resolution))
      return;
    ++p.searches;
    search(p, p.gaps.back().box, 0.5 * (k.a + k.b));
  }

  // The witness search in `box` around frequency v (pole computations of its own, so
  // the threads share nothing).
  void search(Piece& p, const FrequencyBox& box, double v) const {
    if (!opt_.witness_search || p.witness) return;
    const Abscissa abscissa = [&](const std::vector<double>& w) {
      ++p.members_evaluated;
      ObserverDesign d = in_.loop.design();
      for (std::size_t i = 0; i < w.size(); ++i) d.resonances[i].omega = w[i];
      return closed_loop_poles(ClosedLoop(in_.loop.structure(), d), opt_.poles).spectral_abscissa;
    };
    std::vector<double> w = search_unstable(in_.loop, box, v, box.centre(), abscissa);
    if (abscissa(w) >= 0.0) p.witness = std::move(w);
  }

  void test(Piece& p, Task k, const Caps& caps, std::vector<Task>& stack) const {
    bool hull_excludes = false;
    if (certifies(p, k, hull_excludes)) {
      ++p.intervals;
      return;
    }
    const bool v_split = k.b - k.a > opt_.min_interval_rel * 0.5 * (k.a + k.b);
    if (opt_.max_box_splits == 0 || !in_.factor.usable()) {
      // The paper's single hull per frequency: a hull that holds the origin is a gap, a
      // continuity bound that fails halves the interval.
      if (!hull_excludes) {
        gap(p, k, GapCause::split_budget);
      } else if (v_split) {
        push_v_split(k, stack);
      } else {
        gap(p, k, GapCause::resolution);
      }
      return;
    }
    GapCause cause = GapCause::resolution;
    const int best = choose_split(p, k, caps, v_split, cause);
    if (best == kNoSplit) {
      gap(p, k, cause);
    } else if (best == kIntervalSplit) {
      push_v_split(k, stack);
    } else {
      std::size_t i = static_cast<std::size_t>(best);
      // Which resonance: the one along which the joint bound's t-vertex values spread
      // most (where several resonant factors vary at once, the factor bound's widths
      // cannot tell which one keeps the hull around the origin).
      const std::vector<cplx> vals = joint_.evaluate(k.a, k.b, k.t).vertex_values;
      if (vals.size() == (std::size_t{1} << k.t.size())) {
        const std::size_t j = split_dimension(vals, k.t.size());
        if (k.depth[j] < opt_.max_box_depth && k.t[j].width() > 0.0) i = j;
      }
      ++p.splits;
      Task lo = k, hi = std::move(k);
      lo.t[i].hi = hi.t[i].lo = lo.t[i].mid();
      lo.unsplit = hi.unsplit = false;
      ++lo.depth[i];
      ++hi.depth[i];
      p.max_depth = std::max(p.max_depth, lo.depth[i]);
      stack.push_back(std::move(hi));
      stack.push_back(std::move(lo));
    }
  }

  // The factor bound, then (for a task on the family's whole t-box) the hull of the
  // vertex values with the continuity bound; records the plain-hull sample.
  bool certifies(Piece& p, const Task& k, bool& hull_excludes) const {
    const bool factor = opt_.max_box_splits != 0 && in_.factor.usable();
    // The factor bound, then the joint bound on the same t-box.
    auto by_factor = [&] {
      if (!factor) return false;
      if (in_.factor.slack(k.a, k.b, k.t) > FactorBound::kSlackTolerance) {
        ++p.factor_intervals;
        return true;
      }
      if (!joint_.evaluate(k.a, k.b, k.t).excluded) return false;
      ++p.joint_intervals;
      return true;
    };
    if (!k.unsplit) return by_factor();
    const double c = 0.5 * (k.a + k.b);
    const VertexValues vals = in_.evaluator.vertex_values(c, in_.box);
    const OriginMargin om = origin_margin(convex_hull(vals.value));
    double tol = 0.0;
    for (double e : vals.error) tol = std::max(tol, e);
    tol *= opt_.error_safety;
    p.plain.push_back({c, om.margin, tol, largest_angular_gap(vals.value)});
    hull_excludes = om.margin > tol;
    return by_factor() || (hull_excludes && continuity_holds(k.a, k.b, vals, om));
  }

  static constexpr int kNoSplit = -2, kIntervalSplit = -1;

  // The bisection (of the interval, or of one t-interval: its index) whose wider half
  // has the narrowest factor-bound enclosure; kNoSplit with the cause when none is allowed.
  int choose_split(const Piece& p, const Task& k, const Caps& caps, bool v_split, GapCause& cause) const {
    int best = kNoSplit;
    double best_score = -INFINITY;
    if (v_split) {
      best = kIntervalSplit;
      best_score = split_score(k, -1);
    }
    bool depth_limited = false, budget_limited = false;
    for (std::size_t i = 0; i < k.t.size(); ++i) {
      if (!(k.t[i].width() > 0.0)) continue;
      if (k.depth[i] >= opt_.max_box_depth) {
        depth_limited = true;
        continue;
      }
      if (p.splits >= caps.splits) {
        budget_limited = true;
        continue;
      }
      const double s = split_score(k, static_cast<int>(i));
      if (best == kNoSplit || s > best_score) {
        best = static_cast<int>(i);
        best_score = s;
      }
    }
    cause = budget_limited ? GapCause::split_budget : depth_limited ? GapCause::box_depth : GapCause::resolution;
    return best;
  }

  std::pair<Task, Task> v_halves(const Task& k) const {
    const double c = 0.5 * (k.a + k.b);
    Task lo = k, hi = k;
    lo.b = hi.a = c;
    lo.t = family_t(in_.box, lo.a, lo.b, &k.t);
    hi.t = family_t(in_.box, hi.a, hi.b, &k.t);
    return {std::move(lo), std::move(hi)};
  }

  void push_v_split(const Task& k, std::vector<Task>& stack) const {
    auto [lo, hi] = v_halves(k);
    stack.push_back(std::move(hi));
    stack.push_back(std::move(lo));
  }

  // How much a bisection helps: minus the larger enclosure width (log-magnitude plus
  // angle) of the two halves, a half that passes counting 0; dim -1 = the interval.
  double split_score(const Task& k, int dim) const {
    auto width = [&](double a, double b, const std::vector<Range>& t) {
      for (const Range& r : t)
        if (r.empty()) return 0.0;
      const PolarRange h = in_.factor.enclose(a, b, t);
      if (exclusion_slack(h) > FactorBound::kSlackTolerance) return 0.0;
      const double w = h.log.width() + (h.arg_valid ? h.arg.width() : INFINITY);
      return std::isfinite(w) ? w : INFINITY;
    };
    if (dim < 0) {
      const auto [lo, hi] = v_halves(k);
      return -std::max(width(lo.a, lo.b, lo.t), width(hi.a, hi.b, hi.t));
    }
    std::vector<Range> t = k.t;
    const std::size_t i = static_cast<std::size_t>(dim);
    const double m = k.t[i].mid();
    t[i].hi = m;
    const double w1 = width(k.a, k.b, t);
    t[i] = {m, k.t[i].hi};
    return -std::max(w1, width(k.a, k.b, t));
  }

  // Continuity bound on [a, b] for the full box, for the direction u that separates the
  // hull at the midpoint c by om.margin: for each v, min over the box of Re(conj(u)
  // F(v, .)) is attained at a vertex (multilinear), so it suffices that every vertex
  // keeps Re(conj(u) F_k) > 0. Two bounds per vertex, the better one counts (l = log
  // F_k, |l'| <= L1, |l''| <= L2 from the poles of the vertex and the nominal member):
  //  first order:  |F_k(v) - F_k(c)| <= |F_k(c)| (exp(L1 h) - 1);
  //  second order: the chord through a and b, with |F_k''| <= |F_k(c)| e^(L1 h) (L1^2 + L2)
  //                and the interpolation error h^2/2 max|g''|.
  bool continuity_holds(double a, double b, const VertexValues& vals, const OriginMargin& om) const {
    const double h = 0.5 * (b - a);
    if (!(h > 0.0)) return true;
    const cplx u = om.nearest / std::abs(om.nearest);
    const double rt = opt_.poles.cross_check_tolerance;  // the poles are trusted to this (relative)
    const double s1 = log_derivative_bound(in_.nominal_poles, a, b, rt);
    const double s2 = second_log_derivative_bound(in_.nominal_poles, a, b, rt);
    VertexValues va, vb;
    bool ends = false;
    auto clearance = [&](const VertexValues& x, std::size_t k) {
      return (std::conj(u) * x.value[k]).real() - opt_.error_safety * x.error[k];
    };
    for (std::size_t k = 0; k < vals.value.size(); ++k) {
      const std::vector<cplx>& poles = in_.vertex_poles[k];
      const double l1 = s1 + log_derivative_bound(poles, a, b, rt);
      const double fc = std::abs(vals.value[k]);
      if (clearance(vals, k) - fc * std::expm1(l1 * h) > 0.0) continue;
      if (!ends) {
        va = in_.evaluator.vertex_values(a, in_.box);
        vb = in_.evaluator.vertex_values(b, in_.box);
        ends = true;
      }
      const double l2 = s2 + second_log_derivative_bound(poles, a, b, rt);
      const double second = std::min(clearance(va, k), clearance(vb, k)) - 0.5 * h * h * fc * std::exp(l1 * h) * (l1 * l1 + l2);
      if (!(second > 0.0)) return false;
    }
    return true;
  }

  const CoverInputs& in_;
  const RobustOptions& opt_;
  JointBound joint_;
};

// The initial grid on [lo, hi]: log-spaced plus the range ends, the nominal
// frequencies and the nominal pole frequencies.
std::vector<double> initial_grid(const CoverInputs& in, double lo, double hi) {
  std::vector<double> grid = log_grid(lo, hi, in.options.points_per_decade);
  auto add = [&](double v) {
    if (v > lo && v < hi) grid.push_back(v);
  };
  for (std::size_t i = 0; i < in.box.size(); ++i) {
    add(in.box.lo[i]);
    add(in.box.hi[i]);
    add(in.evaluator.nominal()[i]);
  }
  for (const cplx& p : in.nominal_poles) add(std::abs(p.imag()));
  std::sort(grid.begin(), grid.end());
  grid.erase(std::unique(grid.begin(), grid.end()), grid.end());
  return grid;
}

std::vector<UncoveredBand> bands_of(std::vector<Gap> gaps) {
  std::sort(gaps.begin(), gaps.end(), [](const Gap& x, const Gap& y) { return x.a < y.a; });
  std::vector<UncoveredBand> out;
  for (const Gap& g : gaps) {
    if (out.empty() || g.a > out.back().to) out.push_back({g.a, g.b, {}});
    UncoveredBand& band = out.back();
    band.to = std::max(band.to, g.b);
    if (std::find(band.causes.begin(), band.causes.end(), g.cause) == band.causes.end()) band.causes.push_back(g.cause);
  }
  return out;
}

}  // namespace

CoverResult cover(const CoverInputs& in) {
  CoverResult out;
  Coverage& cov = out.coverage;
  const FrequencyBox& box = in.box;
  std::vector<Polynomial> polys;
  for (std::size_t k = 0; k < box.vertex_count(); ++k) polys.push_back(in.evaluator.polynomial(box.vertex(k)));
  const Polynomial g0 = in.evaluator.polynomial(in.evaluator.nominal());
  polys.push_back(g0);
  cov.low_end = constant_term_bound(polys);
  double start = 1.0;
  for (const cplx& p : in.nominal_poles) start = std::max(start, std::abs(p));
  for (double h : box.hi) start = std::max(start, h);
  cov.high_start = leading_term_bound(g0, polys, start);
  if (!(cov.low_end > 0.0)) out.gaps.push_back({0.0, 0.0, GapCause::constant_term, box});
  if (!std::isfinite(cov.high_start)) out.gaps.push_back({start, INFINITY, GapCause::leading_terms, box});
  const double lo = cov.low_end > 0.0 ? cov.low_end : 1e-6 * start;
  const double hi = std::isfinite(cov.high_start) ? cov.high_start : start;
  const std::vector<double> grid = initial_grid(in, lo, hi);

  // Every grid interval's tree on the threads, each with the whole budget; then in
  // frequency order each gets what the earlier ones left. A tree that used no more than
  // that ran exactly as it would have with it (the caps were never reached); one that
  // used more is run again with its share. A tree is skipped when the finished trees
  // before it have used up the test budget already (it then gets none).
  const Tree tree(in);
  const RobustOptions& opt = in.options;
  const Caps full{static_cast<std::size_t>(opt.max_tests), opt.max_box_splits};
  const std::size_t n = grid.size() - 1;
  std::vector<Piece> pieces(n);
  std::vector<char> done(n, 0);
  std::vector<std::atomic<long long>> used(n);
  for (auto& u : used) u = -1;
  parallel_for(n, static_cast<std::size_t>(std::max(0, opt.jobs)), "robust.jobs", [&](std::size_t i) {
    long long before = 0;
    for (std::size_t j = 0; j < i; ++j) {
      const long long u = used[j].load();
      if (u > 0) before += u;
    }
    if (before >= static_cast<long long>(full.tests)) return;
    pieces[i] = tree.run(grid[i], grid[i + 1], full);
    done[i] = 1;
    used[i] = static_cast<long long>(pieces[i].tests);
  });
  Caps left = full;
  for (std::size_t i = 0; i < n; ++i) {
    if (!done[i] || pieces[i].tests > left.tests || pieces[i].splits > left.splits) pieces[i] = tree.run(grid[i], grid[i + 1], left);
    Piece& p = pieces[i];
    left.tests -= p.tests;
    left.splits -= p.splits;
    cov.tests += p.tests;
    cov.intervals += p.intervals;
    cov.factor_intervals += p.factor_intervals;
    cov.joint_intervals += p.joint_intervals;
    cov.box_splits += p.splits;
    cov.max_depth = std::max(cov.max_depth, p.max_depth);
    out.plain.insert(out.plain.end(), p.plain.begin(), p.plain.end());
    out.gaps.insert(out.gaps.end(), p.gaps.begin(), p.gaps.end());
    out.members_evaluated += p.members_evaluated;
    if (p.witness) {
      out.witness = p.witness;
      break;
    }
  }
  std::sort(out.plain.begin(), out.plain.end(), [](const PlainSample& x, const PlainSample& y) { return x.v < y.v; });
  std::stable_sort(out.gaps.begin(), out.gaps.end(), [](const Gap& x, const Gap& y) { return x.a < y.a; });
  for (const Gap& g : out.gaps) {
    cov.gaps.push_back({g.a, g.b});
    cov.gap_causes.push_back(g.cause);
  }
  cov.uncovered = bands_of(out.gaps);
  cov.certified = out.gaps.empty();
  return out;
}

}  // namespace rgeso::robust
