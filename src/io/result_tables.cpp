#include "io/result_tables.h"

#include "io/analysis_result.h"
#include "io/implementation_report.h"
#include "io/robust_report.h"
#include "io/simulation_report.h"

namespace rgeso::io {

std::vector<ResultTable> result_tables() {
  return {
      {"docs/report.md", "analysis", result_keys<AnalysisResult>("")},
      {"docs/report.md", "robust", result_keys<RobustSummaryResult>("robust")},
      {"docs/implementation.md", "implementation", result_keys<ImplementationResult>("implementation")},
      {"docs/implementation.md", "simulation", result_keys<SimulationResult>("simulation")},
      {"docs/implementation.md", "bsf_simulation", result_keys<BsfSimulationResult>("simulation")},
  };
}

}  // namespace rgeso::io
