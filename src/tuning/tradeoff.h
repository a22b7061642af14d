// The price of a requirement: the optimal w_o of the tuning problem as the limit of one
// spec goal sweeps over a list of values (`rgeso-tune tradeoff`, docs/tuning.md,
// "Trade-off curves"). Each point is a full tune (global phase included) warm-started
// from the previous point's design (continuation); a consistency pass then re-solves a
// point from a neighbour's design whenever that design meets the point's spec with a
// lower w_o, so the curve never shows a point a neighbour proves suboptimal.
//
// Conventions: see tune.h (rad/s, dB); the goal is named by its config key in `spec`
// (e.g. `hinf_db`, `omega_min`), found through Spec::visit, so every scalar numeric
// spec key is a goal without a list kept here.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "algebra/fields.h"
#include "observer/loop.h"
#include "observer/spec.h"
#include "tuning/options.h"
#include "tuning/tune.h"

namespace rgeso::tuning {

// A scalar numeric field of Spec found by its key: exactly one of `value` (a double or
// integer field is read through it) and `optional` (a goal that is absent unless set)
// is set. `rule` is its declared range.
struct GoalField {
  std::string key;
  double* value = nullptr;
  std::optional<double>* optional = nullptr;
  Rule rule;
  std::string unit;
  void set(double v) const;  // writes v (for an optional: makes the goal present)
};

// The field `key` of `spec`, through Spec::visit. Throws InvalidArgument(field, rule)
// when no spec key has that name (the rule lists the scalar numeric keys) or when the
// key is not a scalar number (a per-disturbance list, an enum, a string, a bool).
GoalField find_goal(Spec& spec, const std::string& key, const std::string& field = "tradeoff.goal");

// The scalar numeric keys of Spec, in declaration order (for messages and docs).
std::vector<std::string> scalar_goal_keys();

struct TradeoffPoint {
  double limit = 0.0;           // the goal's value at this point
  Status status = Status::failed;
  std::string message;          // the tune's one-line outcome
  bool has_design = false;
  ObserverDesign design;        // the tuned (or least-violating) design
  bool feasible = false;        // a re-checked design meeting every constraint at this limit
  std::string origin;           // "cold" (first point), "continuation" (warm-started), "consistency" (re-solved from a neighbour), "neighbour" (a neighbour's design that meets this spec, when the re-solve from it ended higher)
  int iterations = 0;           // Ipopt iterations of the solves of this point
  double seconds = 0.0;

  // Its report keys, `tradeoff.points[]` (the design's, null without one, are io's).
  template <class A>
  void visit(A& a) {
    a("limit", limit, "the goal's limit at this point (in the goal's unit)");
    a("status", status, "the point's tune: optimal, feasible, infeasible, budget_ended or failed");
    a("feasible", feasible, "a re-checked design meets every constraint at this limit");
    a("origin", origin, "cold, continuation, consistency or neighbour (docs/tuning.md)");
    a("message", message, "the tune's one-line outcome");
    a("iterations", iterations, "Ipopt iterations of the solves of this point");
    a("seconds", seconds, "wall time of this point", "s");
  }
};

struct TradeoffResult {
  std::string goal;
  std::vector<TradeoffPoint> points;  // in the order of `values`
  int consistency_solves = 0;         // re-solves of the consistency pass
  bool budget_ended = false;          // tuning.max_seconds ended before the sweep did (the rest: budget_ended, no design)
  double seconds = 0.0;

  // Its report keys, `tradeoff` (the points, the unit and the domain are io's).
  template <class A>
  void visit(A& a) {
    a("goal", goal, "the spec key whose limit sweeps");
    a("consistency_solves", consistency_solves, "re-solves from a neighbour's design in the consistency pass");
    a("budget_ended", budget_ended, "tuning.max_seconds ended before the sweep did");
    a("seconds", seconds, "wall time of the sweep", "s");
  }
};

// The values A, A + (B - A)/(steps - 1), ..., B (steps >= 2; steps = 1 gives A alone),
// the inner ones rounded to 12 significant digits.
std::vector<double> sweep_values(double a, double b, int steps);

// The optimal w_o for spec with `goal` set to each of `values`. `start` (optional) is an
// extra start of the first point. options.max_seconds bounds the whole sweep. Throws
// InvalidArgument for an unknown goal (field "tradeoff.goal"), empty values
// ("tradeoff.values") or a value the goal's rule rejects ("tradeoff.values.<k>").
TradeoffResult tradeoff(const LoopStructure& structure, const std::vector<Disturbance>& disturbances, const Spec& spec,
                        const std::string& goal, const std::vector<double>& values,
                        const std::optional<ObserverDesign>& start, const TuningOptions& options = {});

// Where the points are tuned and checked: `tune` solves one point's spec from an optional
// start, `meets` re-checks a design against a point's spec. The overload above uses the
// continuous loop (tuning::tune, a fresh analysis); digital/ gives the sampled-data loop's.
struct Domain {
  std::function<Result(const Spec& spec, const std::optional<ObserverDesign>& start, const TuningOptions& o)> tune;
  std::function<bool(const ObserverDesign& d, const Spec& spec)> meets;
};
TradeoffResult tradeoff(const LoopStructure& structure, const std::vector<Disturbance>& disturbances, const Spec& spec,
                        const std::string& goal, const std::vector<double>& values,
                        const std::optional<ObserverDesign>& start, const TuningOptions& options, const Domain& domain);

}  // namespace rgeso::tuning
