#include "tuning/tradeoff.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <type_traits>

#include "algebra/errors.h"
#include "observer/analysis.h"

namespace rgeso::tuning {

namespace {

using Clock = std::chrono::steady_clock;

template <class T> struct is_optional : std::false_type {};
template <class T> struct is_optional<std::optional<T>> : std::true_type {};

// The archive that finds one key of Spec::visit (or, with an empty key, lists every
// scalar numeric key). Nested sections and groups name their members "section.key".
class GoalFinder {
 public:
  explicit GoalFinder(std::string key, std::string prefix = "") : key_(std::move(key)), prefix_(std::move(prefix)) {}

  template <class T>
  void operator()(const char* key, T& v, const char* /*doc*/, const char* unit = "", const Rule& rule = {}) {
    const std::string name = prefix_ + key;
    constexpr bool scalar = std::is_same_v<T, double> || std::is_same_v<T, std::optional<double>>;
    if (scalar) scalars_.push_back(name);
    if (name != key_) return;
    found_ = true;
    if constexpr (std::is_same_v<T, double>) {
      field_.value = &v;
    } else if constexpr (std::is_same_v<T, std::optional<double>>) {
      field_.optional = &v;
    } else {
      not_scalar_ = true;
    }
    field_.key = name;
    field_.rule = rule;
    field_.unit = unit;
  }
  template <class T>
  void per_disturbance(const char* key, T& v, const char* doc, const char* unit = "", const Rule& rule = {}) {
    const std::string name = prefix_ + key;
    if (name == key_) {
      found_ = true;
      not_scalar_ = true;
      list_ = true;
    }
    (void)v, (void)doc, (void)unit, (void)rule;
  }
  template <class T>
  void section(const char* key, T& sub, const char* /*doc*/, const Rule& = {}) {
    if constexpr (is_optional<T>::value) {
      if (!sub) return;  // an absent section has no fields to set
      nested(key, *sub);
    } else {
      nested(key, sub);
    }
  }
  template <class F>
  void group(const char* key, const char* /*doc*/, F&& body) {
    GoalFinder inner(key_, prefix_ + key + ".");
    body(inner);
    absorb(inner);
  }
  template <class T>
  void flatten(T& sub) { sub.visit(*this); }
  template <class T>
  void list(const char* key, std::vector<T>& /*items*/, const char* /*doc*/, const Rule& = {}) {
    if (prefix_ + key == key_) {
      found_ = true;
      not_scalar_ = true;
      list_ = true;
    }
  }

  bool found() const { return found_; }
  bool not_scalar() const { return not_scalar_; }
  bool is_list() const { return list_; }
  const GoalField& field() const { return field_; }
  const std::vector<std::string>& scalars() const { return scalars_; }

 private:
  template <class T>
  void nested(const char* key, T& sub) {
    GoalFinder inner(key_, prefix_ + key + ".");
    sub.visit(inner);
    absorb(inner);
  }
  void absorb(const GoalFinder& inner) {
    scalars_.insert(scalars_.end(), inner.scalars_.begin(), inner.scalars_.end());
    if (inner.found_) {
      found_ = true;
      not_scalar_ = inner.not_scalar_;
      list_ = inner.list_;
      field_ = inner.field_;
    }
  }

  std::string key_, prefix_;
  bool found_ = false, not_scalar_ = false, list_ = false;
  GoalField field_;
  std::vector<std::string> scalars_;
};

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + v[i];
  return s;
}

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// A tune's result as a point of the curve.
TradeoffPoint point_of(double limit, const Result& r, std::string origin, double seconds) {
  TradeoffPoint p;
  p.limit = limit;
  p.status = r.status;
  p.message = r.message;
  p.has_design = r.has_design;
  p.design = r.design;
  p.feasible = r.has_design &&
               (r.status == Status::optimal || r.status == Status::feasible || r.status == Status::budget_ended) &&
               all_satisfied(r.constraints);
  p.origin = std::move(origin);
  p.iterations = r.iterations;
  p.seconds = seconds;
  return p;
}

// The spec of one point: `spec` with the goal set to `limit`, validated; a limit the spec
// rejects is named as the sweep's value k.
Spec spec_at(const Spec& spec, const std::string& goal, double limit, std::size_t k, std::size_t n_disturbances) {
  Spec s = spec;
  find_goal(s, goal).set(limit);
  try {
    s.validate(n_disturbances);
  } catch (const InvalidArgument& e) {
    if (e.field() == "spec." + goal)
      throw InvalidArgument(field_path("tradeoff.values", k), e.rule());
    throw;
  }
  return s;
}

// Whether `d` meets every re-checked constraint of `spec` (a fresh analysis).
bool meets(const LoopStructure& structure, const ObserverDesign& d, const Spec& spec, const std::vector<double>& omegas) {
  const ClosedLoop loop(structure, d);
  const LoopAnalysis a = analyse(loop);
  return all_satisfied(evaluate_constraints(loop, a, spec, omegas));
}

}  // namespace

void GoalField::set(double v) const {
  if (value) *value = v;
  if (optional) *optional = v;
}

GoalField find_goal(Spec& spec, const std::string& key, const std::string& field) {
  GoalFinder f(key);
  spec.visit(f);
  if (!f.found())
    throw InvalidArgument(field, "must name a scalar numeric spec key (" + joined(f.scalars()) + "), got \"" + key + "\"");
  if (f.not_scalar())
    throw InvalidArgument(field, "\"" + key + "\" is " +
                                     (f.is_list() ? std::string("a per-disturbance list") : std::string("not a number")) +
                                     ", not a scalar numeric spec key (" + joined(f.scalars()) + ")");
  return f.field();
}

std::vector<std::string> scalar_goal_keys() {
  Spec s;
  GoalFinder f("");
  s.visit(f);
  return f.scalars();
}

std::vector<double> sweep_values(double a, double b, int steps) {
  std::vector<double> v;
  if (steps <= 1) return {a};
  // Rounded to 12 significant digits, so that 0.1:0.8:8 gives 0.3, not 0.30000000000000004
  // (the step's rounding error, ~1e-16 relative, is far below any limit's meaning).
  const auto round12 = [](double x) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.12g", x);
    return std::strtod(buf, nullptr);
  };
  v.reserve(steps);
  for (int k = 0; k < steps; ++k) v.push_back(k == steps - 1 ? b : k == 0 ? a
                                                                          : round12(a + (b - a) * k / (steps - 1)));
  return v;
}

TradeoffResult tradeoff(const LoopStructure& structure, const std::vector<Disturbance>& disturbances, const Spec& spec,
                        const std::string& goal, const std::vector<double>& values,
                        const std::optional<ObserverDesign>& start, const TuningOptions& options) {
  const std::vector<double> omegas = design_frequencies(disturbances, spec.design_frequencies);
  Domain d;
  d.tune = [&](const Spec& s, const std::optional<ObserverDesign>& from, const TuningOptions& o) {
    return tune(structure, disturbances, s, from, o);
  };
  d.meets = [&](const ObserverDesign& design, const Spec& s) { return meets(structure, design, s, omegas); };
  return tradeoff(structure, disturbances, spec, goal, values, start, options, d);
}

TradeoffResult tradeoff(const LoopStructure&, const std::vector<Disturbance>& disturbances, const Spec& spec,
                        const std::string& goal, const std::vector<double>& values,
                        const std::optional<ObserverDesign>& start, const TuningOptions& options, const Domain& domain) {
  const Clock::time_point t0 = Clock::now();
  options.validate();
  Spec probe = spec;
  const GoalField field = find_goal(probe, goal);
  if (values.empty()) throw InvalidArgument("tradeoff.values", "must hold at least one value");
  for (std::size_t k = 0; k < values.size(); ++k) field.rule.check(field_path("tradeoff.values", k), values[k]);
  std::vector<Spec> specs;
  for (std::size_t k = 0; k < values.size(); ++k) specs.push_back(spec_at(spec, goal, values[k], k, disturbances.size()));

  TradeoffResult res;
  res.goal = field.key;
  // Continuation: each point starts from the last design that met its own spec (else the
  // last design at all), beside its own global phase.
  std::optional<ObserverDesign> warm = start;
  auto left = [&] { return options.max_seconds - seconds_since(t0); };
  for (std::size_t k = 0; k < values.size(); ++k) {
    TradeoffPoint p;
    p.limit = values[k];
    if (left() <= 0.0) {
      res.budget_ended = true;
      p.status = Status::budget_ended;
      p.message = "budget_ended: the time budget (tuning.max_seconds) ended before this point";
      p.origin = "none";
      res.points.push_back(p);
      continue;
    }
    TuningOptions o = options;
    o.max_seconds = left();
    const Clock::time_point tp = Clock::now();
    const Result r = domain.tune(specs[k], warm, o);
    res.budget_ended = res.budget_ended || r.budget_ended;
    p = point_of(values[k], r, k == 0 ? "cold" : "continuation", seconds_since(tp));
    if (p.has_design && (p.feasible || !warm)) warm = p.design;
    res.points.push_back(p);
  }

  // Consistency: a neighbour's design that meets this point's spec with a lower w_o
  // proves this point's optimum is not the lowest; re-solve from it (local phase only)
  // and keep the better. Each point is re-solved at most once per neighbour design (again
  // when the neighbour itself has improved since).
  std::vector<std::vector<double>> tried(values.size(), std::vector<double>(values.size(), INFINITY));
  for (bool changed = true; changed && left() > 0.0;) {
    changed = false;
    for (std::size_t i = 0; i < res.points.size() && left() > 0.0; ++i)
      for (std::size_t j : {i - 1, i + 1}) {
        if (j >= res.points.size()) continue;
        const TradeoffPoint& nb = res.points[j];
        if (nb.feasible && !(nb.design.omega_o < tried[i][j])) continue;
        TradeoffPoint& pt = res.points[i];
        if (!nb.feasible || (pt.feasible && !(nb.design.omega_o < pt.design.omega_o * (1.0 - 1e-6)))) continue;
        if (!domain.meets(nb.design, specs[i])) continue;
        tried[i][j] = nb.design.omega_o;
        TuningOptions o = options;
        o.global_evaluations = 0;  // the neighbour's design is the start
        o.max_seconds = left();
        const Clock::time_point tp = Clock::now();
        const Result r = domain.tune(specs[i], nb.design, o);
        ++res.consistency_solves;
        TradeoffPoint q = point_of(values[i], r, "consistency", seconds_since(tp));
        q.iterations += pt.iterations;
        q.seconds += pt.seconds;
        if (!(q.feasible && q.design.omega_o <= nb.design.omega_o)) {
          // The re-solve did not reach the neighbour's own w_o: the neighbour's design,
          // re-checked against this point's spec above, is the better answer this sweep has.
          TradeoffPoint n = nb;
          n.limit = values[i];
          n.origin = "neighbour";
          n.message = "optimal: the design of the point at " + std::to_string(nb.limit) +
                      ", re-checked against this point's spec (the re-solve from it ended at " +
                      (q.has_design ? std::to_string(q.design.omega_o) + " rad/s" : std::string("no design")) + ")";
          n.iterations = q.iterations;
          n.seconds = q.seconds;
          q = n;
        }
        if (q.feasible && (!pt.feasible || q.design.omega_o < pt.design.omega_o)) {
          pt = q;
          changed = true;
        }
      }
  }
  res.seconds = seconds_since(t0);
  return res;
}

}  // namespace rgeso::tuning
