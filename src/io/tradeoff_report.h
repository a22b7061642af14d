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

// One limit of the sweep, `tradeoff.points[]`: tuning::TradeoffPoint's keys with its
// design's (null without one).
struct TradeoffPointResult {
  tuning::TradeoffPoint point;
  std::optional<double> omega_o;
  std::optional<std::vector<double>> zeta_n, zeta_d;
  TradeoffPointResult() = default;
  explicit TradeoffPointResult(const tuning::TradeoffPoint& p);

  template <class A>
  void visit(A& a) {
    a.flatten(point);
    a("omega_o", omega_o, "w_o of the tuned (or least-violating) design (null: no design)", "rad/s");
    a("zeta_n", zeta_n, "its zeta_n of (7), one per resonance (null: no design)", "rad/s");
    a("zeta_d", zeta_d, "its zeta_d of (7) (null: no design)", "rad/s");
  }
};

// Report key `tradeoff`: tuning::TradeoffResult's keys with the goal's unit, the points
// and the domain.
struct TradeoffReportResult {
  tuning::TradeoffResult result;
  std::string unit, domain = "continuous";
  std::vector<TradeoffPointResult> points;
  TradeoffReportResult() = default;
  TradeoffReportResult(const tuning::TradeoffResult& r, std::string unit, std::string domain);

  template <class A>
  void visit(A& a) {
    a.flatten(result);
    a("unit", unit, "the goal's unit");
    a.list("points", points, "one per limit, in sweep order");
    a("domain", domain, "continuous, or sampled when the implementation section gives a rate (docs/digital.md)");
  }
};

// TradeoffReportResult through its declaration.
json tradeoff_json(const tuning::TradeoffResult& r, const std::string& unit, const std::string& domain = "continuous");

// "## Trade-off" with the table of the points (infeasible ones marked).
std::string tradeoff_markdown(const tuning::TradeoffResult& r, const std::string& unit);

// Header: limit, status, feasible, omega_o, zeta_n_1.., zeta_d_1.. (empty cells for a
// point without a design); one row per point, in sweep order.
std::string tradeoff_csv(const tuning::TradeoffResult& r);

// "tradeoff <goal>: k of n points feasible, omega_o from .. to .." for stdout.
std::string tradeoff_summary(const tuning::TradeoffResult& r);

}  // namespace rgeso::io
