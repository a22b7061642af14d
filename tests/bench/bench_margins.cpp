// Margins of the VCM loop (Table 4 RGESO design): the goal is < 0.1 ms per design
// on one core (Octave's control package: 0.7-0.8 ms for the same margins).
#include <benchmark/benchmark.h>

#include "observer/analysis.h"
#include "vcm_fixture.h"

namespace {

using namespace rgeso;

void BM_VcmMargins(benchmark::State& state) {
  const auto st = test::vcm_structure();
  const auto d = test::table4_design();
  for (auto _ : state) {
    const ClosedLoop loop(st, d);
    Margins m = loop_margins(loop);
    benchmark::DoNotOptimize(m);
  }
}
BENCHMARK(BM_VcmMargins)->Unit(benchmark::kMicrosecond);

void BM_VcmFullAnalysis(benchmark::State& state) {  // poles + margins + H-inf peak
  const auto st = test::vcm_structure();
  const auto d = test::table4_design();
  for (auto _ : state) {
    const ClosedLoop loop(st, d);
    LoopAnalysis a = analyse(loop);
    benchmark::DoNotOptimize(a);
  }
}
BENCHMARK(BM_VcmFullAnalysis)->Unit(benchmark::kMicrosecond);

void BM_VcmPoles(benchmark::State& state) {
  const ClosedLoop loop(test::vcm_structure(), test::table4_design());
  for (auto _ : state) {
    ClosedLoopPoles p = closed_loop_poles(loop);
    benchmark::DoNotOptimize(p);
  }
}
BENCHMARK(BM_VcmPoles)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
