#include "tuning/options.h"

#include "algebra/errors.h"

namespace rgeso::tuning {

std::string to_string(Status s) {
  switch (s) {
    case Status::optimal: return "optimal";
    case Status::infeasible: return "infeasible";
    case Status::failed: return "failed";
    case Status::budget_ended: return "budget_ended";
    case Status::feasible: return "feasible";
  }
  return "failed";
}

std::string to_string(GlobalAlgorithm a) {
  switch (a) {
    case GlobalAlgorithm::crs2_lm: return "crs2_lm";
    case GlobalAlgorithm::isres: return "isres";
    case GlobalAlgorithm::direct_l: return "direct_l";
    case GlobalAlgorithm::esch: return "esch";
    case GlobalAlgorithm::mlsl_lds: return "mlsl_lds";
  }
  return "crs2_lm";
}

GlobalAlgorithm global_algorithm_from_string(const std::string& name) {
  for (GlobalAlgorithm a : {GlobalAlgorithm::crs2_lm, GlobalAlgorithm::isres, GlobalAlgorithm::direct_l,
                            GlobalAlgorithm::esch, GlobalAlgorithm::mlsl_lds})
    if (to_string(a) == name) return a;
  throw InvalidArgument("tuning.global_algorithm",
                        "must be one of crs2_lm, isres, direct_l, esch, mlsl_lds, got '" + name + "'");
}

void TuningOptions::validate() const {
  check_fields(*this, "tuning");
  if (!(acceptable_tolerance >= tolerance))
    throw InvalidArgument("tuning.acceptable_tolerance", "must be at least tolerance (" + format_value(tolerance) +
                                                             "), got " + format_value(acceptable_tolerance));
}

}  // namespace rgeso::tuning
