#include "io/result_tables.h"

#include "io/analysis_result.h"
#include "io/robust_report.h"

namespace rgeso::io {

std::vector<ResultTable> result_tables() {
  return {
      {"docs/report.md", "analysis", result_keys<AnalysisResult>("")},
      {"docs/report.md", "robust", result_keys<RobustSummaryResult>("robust")},
  };
}

}  // namespace rgeso::io
