#include "io/result_tables.h"

#include "io/analysis_result.h"
#include "io/anf_report.h"
#include "io/bsf_report.h"
#include "io/digital_report.h"
#include "io/dob_report.h"
#include "io/implementation_report.h"
#include "io/report.h"
#include "io/robust_report.h"
#include "io/simulation_report.h"
#include "io/table_report.h"
#include "io/tradeoff_report.h"
#include "io/tuning_report.h"

namespace rgeso::io {

std::vector<ResultTable> result_tables() {
  return {
      {"docs/report.md", "header", result_keys<ReportHeaderResult>("")},
      {"docs/report.md", "analysis", result_keys<AnalysisResult>("")},
      {"docs/report.md", "robust", result_keys<robust::RobustResult>("robust")},
      {"docs/implementation.md", "implementation", result_keys<ImplementationResult>("implementation")},
      {"docs/implementation.md", "simulation", result_keys<SimulationResult>("simulation")},
      {"docs/implementation.md", "bsf_simulation", result_keys<BsfSimulationResult>("simulation")},
      {"docs/tuning.md", "tuning", result_keys<TuningResult>("tuning")},
      {"docs/tuning.md", "realisation", result_keys<RealisationResult>("realisation")},
      {"docs/tuning.md", "tradeoff", result_keys<TradeoffReportResult>("tradeoff")},
      {"docs/tuning.md", "comparison", result_keys<ComparisonEntryResult>("comparison[i]")},
      {"docs/compare.md", "compare_methods", result_keys<comparison::Row>("comparison[i]")},
      {"docs/compare.md", "compare_names", result_keys<MethodNamesResult>("")},
      {"docs/tuning.md", "compare_point", result_keys<comparison::CompareResult>("")},
      {"docs/digital.md", "sampled_tuning", result_keys<SampledTuningResult>("tuning")},
      {"docs/digital.md", "sampled_binding", result_keys<SampledBindingResult>("tuning.sampled.binding")},
      {"docs/digital.md", "rate_search", result_keys<RateTrialResult>("tuning.sampling_frequency_search[i]")},
      {"docs/digital.md", "rate_search_minimum", result_keys<RateSearchSummaryResult>("implementation")},
      {"docs/robust.md", "robust_details", result_keys<RobustDetailsResult>("robust")},
      {"docs/robust.md", "robust_check", result_keys<RobustRunExtras>("robust")},
      {"docs/anf.md", "anf", result_keys<AnfResult>("anf")},
      {"docs/bsf.md", "bsf", result_keys<BsfResult>("bsf")},
      {"docs/dob.md", "dob", result_keys<DobResult>("dob")},
      {"docs/batch.md", "point", result_keys<PointKeyResult>("point")},
      {"docs/batch.md", "shard", result_keys<ShardManifestResult>("")},
      {"docs/batch.md", "table_summary", result_keys<TableSummaryResult>("table")},
      {"docs/batch.md", "shard_report", result_keys<ShardReportResult>("shard")},
      {"docs/batch.md", "table_json", result_keys<TableFileResult>("")},
  };
}

}  // namespace rgeso::io
