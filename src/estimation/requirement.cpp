#include "estimation/requirement.h"

namespace rgeso::estimation {

std::vector<const ConvergenceResult*> unconverged_supervised_cases(const CampaignResult& result) {
  std::vector<const ConvergenceResult*> failed;
  for (const auto& c : result.results)
    if (c.supervision && c.converged != c.runs) failed.push_back(&c);
  return failed;
}

bool anf_requirement_met(const CampaignResult& result) { return unconverged_supervised_cases(result).empty(); }

}  // namespace rgeso::estimation
