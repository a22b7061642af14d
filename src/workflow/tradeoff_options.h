// What a trade-off sweep (`rgeso-tune tradeoff`, docs/tuning.md "Trade-off curves")
// sweeps: one spec goal and its limits. The sweep itself is tuning::tradeoff.
#pragma once

#include <string>
#include <vector>

#include "algebra/fields.h"

namespace rgeso::workflow {

struct TradeoffOptions {
  std::string goal;            // a scalar numeric key of `spec` (hinf_db, omega_min, ...)
  std::vector<double> values;  // the goal's limits, in sweep order

  template <class Archive>
  void visit(Archive& a) {
    a("goal", goal, "the scalar numeric spec key whose limit sweeps (e.g. hinf_db, omega_min)");
    a("values", values, "the goal's limits in sweep order (at most 1000; the flag takes A:B:STEPS)", "goal's unit",
      any_value().non_empty());
  }
};

}  // namespace rgeso::workflow
