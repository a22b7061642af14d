// Export of the VCM (Table 4 RGESO design, configs/vcm_paper.json): discretisation +
// sampled-data analysis at 5 kHz (issue 11 goal: < 20 ms), and the --fs auto search
// (goal: < 1 s), with the continuous analysis done once outside the loop as the command does.
#include <benchmark/benchmark.h>

#include "implementation/export.h"
#include "vcm_fixture.h"

namespace {

using namespace rgeso;
using namespace rgeso::implementation;

void BM_VcmExportAndSampledAnalysis(benchmark::State& state) {
  const ClosedLoop loop = test::vcm_loop();
  const LoopAnalysis cont = analyse(loop);
  const Spec spec = test::vcm_spec();
  const std::vector<double> freqs{200, 400, 600};
  for (auto _ : state) {
    const DiscreteController c = discretise(loop, 1.0 / 5000, DiscretisationMethod::tustin, 1);
    SampledAnalysis s = analyse_sampled(loop, cont, c, &spec, freqs);
    benchmark::DoNotOptimize(s);
  }
}
BENCHMARK(BM_VcmExportAndSampledAnalysis)->Unit(benchmark::kMillisecond);

void BM_VcmMinimumSamplingFrequency(benchmark::State& state) {
  const ClosedLoop loop = test::vcm_loop();
  const LoopAnalysis cont = analyse(loop);
  const Spec spec = test::vcm_spec();
  Requirements req;
  req.spec = &spec;
  req.design_frequencies = {200, 400, 600};
  const std::vector<ConstraintValue> cc = evaluate_constraints(loop, cont, spec, req.design_frequencies);
  for (auto _ : state) {
    // delay 0: found at 4928 Hz; delay 1: nothing passes, the whole scan to its top.
    ImplementationOptions o;
    o.delay_samples = static_cast<int>(state.range(0));
    o.compensation = Compensation::none;
    SearchResult r = minimum_sampling_frequency(loop, cont, cc, test::vcm_disturbances(), o, req);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_VcmMinimumSamplingFrequency)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
BENCHMARK_MAIN();
