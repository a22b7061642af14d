// Report of `rgeso-tune tradeoff` (docs/tuning.md, "Trade-off curves"): report key
// `tradeoff`, its Markdown table, tradeoff.csv and the one-line summary. The curve
// (tradeoff.svg) is drawn by io/plots.h. Units: w_o and the zetas in rad/s; the limit
// in the goal's unit.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "io/json_reader.h"
#include "tuning/tradeoff.h"

namespace rgeso::io {

// One limit of the sweep, `tradeoff.points[]`.
struct TradeoffPointResult {
  double limit = 0.0;
  tuning::Status status = tuning::Status::failed;
  std::optional<double> omega_o;
  std::optional<std::vector<double>> zeta_n, zeta_d;
  bool feasible = false;
  std::string origin, message;
  int iterations = 0;
  double seconds = 0.0;

  template <class A>
  void visit(A& a) {
    a("limit", limit, "the goal's limit at this point (in the goal's unit)");
    a("status", status, "the point's tune: optimal, feasible, infeasible, budget_ended or failed");
    a("omega_o", omega_o, "w_o of the tuned (or least-violating) design (null: no design)", "rad/s");
    a("zeta_n", zeta_n, "its zeta_n of (7), one per resonance (null: no design)", "rad/s");
    a("zeta_d", zeta_d, "its zeta_d of (7) (null: no design)", "rad/s");
    a("feasible", feasible, "a re-checked design meets every constraint at this limit");
    a("origin", origin, "cold, continuation, consistency or neighbour (docs/tuning.md)");
    a("message", message, "the tune's one-line outcome");
    a("iterations", iterations, "Ipopt iterations of the solves of this point");
    a("seconds", seconds, "wall time of this point", "s");
  }
};

// Report key `tradeoff`.
struct TradeoffReportResult {
  std::string goal, unit, domain = "continuous";
  std::vector<TradeoffPointResult> points;
  int consistency_solves = 0;
  bool budget_ended = false;
  double seconds = 0.0;

  template <class A>
  void visit(A& a) {
    a("goal", goal, "the spec key whose limit sweeps");
    a("unit", unit, "the goal's unit");
    a.list("points", points, "one per limit, in sweep order");
    a("consistency_solves", consistency_solves, "re-solves from a neighbour's design in the consistency pass");
    a("budget_ended", budget_ended, "tuning.max_seconds ended before the sweep did");
    a("seconds", seconds, "wall time of the sweep", "s");
    a("domain", domain, "continuous, or sampled when the implementation section gives a rate (docs/digital.md)");
  }
};
TradeoffReportResult tradeoff_result(const tuning::TradeoffResult& r, const std::string& unit,
                                     const std::string& domain = "continuous");

// tradeoff_result through its declaration.
json tradeoff_json(const tuning::TradeoffResult& r, const std::string& unit, const std::string& domain = "continuous");

// "## Trade-off" with the table of the points (infeasible ones marked).
std::string tradeoff_markdown(const tuning::TradeoffResult& r, const std::string& unit);

// Header: limit, status, feasible, omega_o, zeta_n_1.., zeta_d_1.. (empty cells for a
// point without a design); one row per point, in sweep order.
std::string tradeoff_csv(const tuning::TradeoffResult& r);

// "tradeoff <goal>: k of n points feasible, omega_o from .. to .." for stdout.
std::string tradeoff_summary(const tuning::TradeoffResult& r);

}  // namespace rgeso::io
