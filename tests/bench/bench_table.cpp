// Benchmarks of gain tables (docs/performance.md, "Gain tables"): the 15 points of
// configs/vcm_table.json in margins mode (the Table 4 design of configs/vcm_paper.json
// analysed at every point: the per-point cost without the tuner), and the table files
// with the midpoint validation of its 8 cells built from those point reports (what
// `merge` does after the shards). The tuned table itself (about a second of CPU per
// point) is timed through the CLI with --jobs 1 and 2; the command is in the doc.
#include <benchmark/benchmark.h>

#include <fstream>
#include <sstream>

#include "io/table_config.h"
#include "io/table_report.h"

namespace {

using namespace rgeso;

// vcm_table.json with the published design and margins mode.
io::TablePlan margins_plan() {
  auto read = [](const char* rel) {
    std::ifstream f(std::string(RGESO_SOURCE_DIR) + "/" + rel);
    std::ostringstream s;
    s << f.rdbuf();
    return io::json::parse(s.str());
  };
  io::json c = read("configs/vcm_table.json");
  c["design"] = read("configs/vcm_paper.json")["design"];
  c["table"]["mode"] = "margins";
  return io::plan_table(c);
}

std::vector<io::json> point_reports(const io::TablePlan& plan, const std::vector<io::PointConfig>& configs) {
  std::vector<io::json> out;
  for (std::size_t i = 0; i < plan.grid.size(); ++i)
    out.push_back(io::point_report(plan, i, "vcm_table.json", configs[i],
                                   table::evaluate_point(io::point_problem(plan, configs[i]))));
  return out;
}

void BM_TableMarginsPoints(benchmark::State& state) {
  const io::TablePlan plan = margins_plan();
  const auto configs = io::check_points(plan);
  for (auto _ : state) {
    const auto reports = point_reports(plan, configs);
    benchmark::DoNotOptimize(reports.data());
  }
  state.counters["points"] = static_cast<double>(plan.grid.size());
}
BENCHMARK(BM_TableMarginsPoints)->Unit(benchmark::kMillisecond);

void BM_TableFilesWithValidation(benchmark::State& state) {
  const io::TablePlan plan = margins_plan();
  const auto reports = point_reports(plan, io::check_points(plan));
  std::size_t cells = 0;
  for (auto _ : state) {
    const io::TableOutputs t = io::table_outputs(plan, "vcm_table.json", reports);
    cells = t.summary.value("points", std::size_t{0});
    benchmark::DoNotOptimize(t.files.size());
  }
  state.counters["cells"] = static_cast<double>(plan.grid.cells().size());
  state.counters["points"] = static_cast<double>(cells);
}
BENCHMARK(BM_TableFilesWithValidation)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
