#include "tuning/options.h"

#include "algebra/enum_names.h"
#include "algebra/errors.h"

namespace rgeso::tuning {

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
