// Report of `rgeso-tune tradeoff` (docs/tuning.md, "Trade-off curves"): report key
// `tradeoff`, its Markdown table, tradeoff.csv and the one-line summary. The curve
// (tradeoff.svg) is drawn by io/plots.h. Units: w_o and the zetas in rad/s; the limit
// in the goal's unit.
#pragma once

#include <string>

#include "io/json_reader.h"
#include "tuning/tradeoff.h"

namespace rgeso::io {

// {goal, unit, points [{limit, status, omega_o, zeta_n, zeta_d, feasible, origin,
// message, iterations, seconds}], consistency_solves, budget_ended, seconds}; omega_o
// and the zetas are null for a point without a design.
json tradeoff_json(const tuning::TradeoffResult& r, const std::string& unit);

// "## Trade-off" with the table of the points (infeasible ones marked).
std::string tradeoff_markdown(const tuning::TradeoffResult& r, const std::string& unit);

// Header: limit, status, feasible, omega_o, zeta_n_1.., zeta_d_1.. (empty cells for a
// point without a design); one row per point, in sweep order.
std::string tradeoff_csv(const tuning::TradeoffResult& r);

// "tradeoff <goal>: k of n points feasible, omega_o from .. to .." for stdout.
std::string tradeoff_summary(const tuning::TradeoffResult& r);

}  // namespace rgeso::io
