#include "io/result_tables.h"

#include "io/analysis_result.h"
#include "io/anf_report.h"
#include "io/bsf_report.h"
#include "io/dob_report.h"
#include "io/robust_report.h"
#include "io/table_report.h"

namespace rgeso::io {

std::vector<ResultTable> result_tables() {
  return {
      {"docs/report.md", "analysis", result_keys<AnalysisResult>("")},
      {"docs/report.md", "robust", result_keys<RobustSummaryResult>("robust")},
      {"docs/robust.md", "robust_details", result_keys<RobustDetailsResult>("robust")},
      {"docs/robust.md", "robust_check", result_keys<RobustRunExtras>("robust")},
      {"docs/anf.md", "anf", result_keys<AnfResult>("anf")},
      {"docs/bsf.md", "bsf", result_keys<BsfResult>("bsf")},
      {"docs/dob.md", "dob", result_keys<DobResult>("dob")},
      {"docs/batch.md", "point", result_keys<PointKeyResult>("point")},
      {"docs/batch.md", "shard", result_keys<ShardManifestResult>("")},
      {"docs/batch.md", "table_summary", result_keys<TableSummaryResult>("table")},
      {"docs/batch.md", "table_json", result_keys<TableFileResult>("")},
  };
}

}  // namespace rgeso::io
