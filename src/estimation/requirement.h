// The requirement `rgeso-tune anf` checks (exit 1 when it fails): every run of every
// supervised Table 2 case converges. The paper claims the supervision (46) makes every
// run converge; unsupervised cases and the tracking study (Table 3) are reported, not
// required.
#pragma once

#include <vector>

#include "estimation/monte_carlo.h"

namespace rgeso::estimation {

// The supervised Table 2 cases with a run that did not converge, in result order.
std::vector<const ConvergenceResult*> unconverged_supervised_cases(const CampaignResult& result);

// True when unconverged_supervised_cases(result) is empty.
bool anf_requirement_met(const CampaignResult& result);

}  // namespace rgeso::estimation
