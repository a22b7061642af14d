#include "tuning/options.h"

#include "algebra/enum_names.h"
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

GlobalAlgorithm global_algorithm_from_string(const std::string& name) {
  return enum_value(kGlobalAlgorithmNames, name, "tuning.global_algorithm");
}

void TuningOptions::validate() const {
  check_fields(*this, "tuning");
  if (!(acceptable_tolerance >= tolerance))
    throw InvalidArgument("tuning.acceptable_tolerance", "must be at least tolerance (" + format_value(tolerance) +
                                                             "), got " + format_value(acceptable_tolerance));
}

}  // namespace rgeso::tuning
