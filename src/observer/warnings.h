// Loop-shaping rules of thumb a design breaks: phase margin below 30 deg (a negative
// phase margin included) and modulus margin min|1 + L| below 0.5 (||S||_inf above
// 6 dB). Informative: they are not requirements of the spec (52) and do not change an
// exit code; they appear as the report key `warnings` and in report.md and stdout.
#pragma once

#include <string>
#include <vector>

#include "observer/analysis.h"

namespace rgeso {

constexpr double kWarnPhaseMarginDeg = 30.0;  // deg
constexpr double kWarnModulusMargin = 0.5;    // min|1 + L|

// One sentence per broken rule, in the order above.
std::vector<std::string> robustness_warnings(const LoopAnalysis& a);

}  // namespace rgeso
