// Benchmarks of the tuner (docs/performance.md, "Tuning"): the VCM spec of Sec. 6 (docs/paper-notes.md section 3)
// with and without the band constraints P_i (wall time, closed-loop evaluations, Ipopt
// iterations, the w_o reached), the global phase alone, one Ipopt solve from a polished
// start, and `compare` (GESO bandwidths from (66) and five analyses).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "vcm_fixture.h"

#include "comparison/geso.h"
#include "digital/sampled_tune.h"
#include "io/config.h"
#include "io/tuning_config.h"
#include "tuning/tune.h"
#include "workflow/robust_goal.h"

namespace {

using namespace rgeso;

using test::vcm_disturbances;
using test::vcm_spec;
using test::vcm_structure;

// DoNotOptimize on a non-const double lets GCC route it through a general register and
// read back garbage (benchmark 1.7's "+m,r" constraint): keep a const copy instead.
void keep(const tuning::Result& r) {
  const double w = r.design.omega_o;
  benchmark::DoNotOptimize(w);
}

void report(benchmark::State& state, const tuning::Result& r) {
  state.counters["omega_o"] = r.design.omega_o;
  state.counters["evaluations"] = r.evaluations;
  state.counters["global_evaluations"] = r.global_evaluations;
  state.counters["ipopt_iterations"] = r.iterations;
  state.counters["starts"] = r.starts_tried;
  state.counters["global_s"] = r.global_seconds;
  state.counters["optimal"] = r.status == tuning::Status::optimal ? 1 : 0;
}

// Arg: 1 = full spec (with P_i), 0 = without band constraints.
void BM_TuneVcm(benchmark::State& state) {
  const bool band = state.range(0) != 0;
  tuning::Result r;
  for (auto _ : state) {
    r = tuning::tune(vcm_structure(), vcm_disturbances(), vcm_spec(band), std::nullopt);
    keep(r);
  }
  report(state, r);
}
BENCHMARK(BM_TuneVcm)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)->Iterations(3);

// The spec of configs/vcm_tune_margins.json (full (52) + PM >= 30 deg, |GM| >= 6 dB,
// modulus margin >= 0.5); Arg 1 adds robust_variation 0.1 (configs/vcm_tune_robust.json)
// with the certificate of robust-check's default options; tuning.max_iterations 400 as in
// those configs.
void BM_TuneVcmGoals(benchmark::State& state) {
  Spec sp = vcm_spec(true);
  sp.phase_margin_min_deg = 30;
  sp.gain_margin_min_db = 6;
  sp.modulus_margin_min = 0.5;
  if (state.range(0) != 0) sp.robust_variation = 0.1;
  const tuning::Certifier certify =
      workflow::certifier_of(sp, vcm_disturbances(), {});
  tuning::TuningOptions opt;
  opt.max_iterations = 400;  // as the shipped configs
  tuning::Result r;
  for (auto _ : state) {
    r = tuning::tune(vcm_structure(), vcm_disturbances(), sp, std::nullopt, opt, certify);
    keep(r);
  }
  report(state, r);
  state.counters["robust_rounds"] = r.robust_rounds;
}
BENCHMARK(BM_TuneVcmGoals)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(1);

// Tuning on the sampled-data loop (docs/digital.md): the spec of vcm_tune_margins.json,
// Tustin, K = 1, predictor, at Arg kHz (20: configs/vcm_tune_20khz.json, met with the
// controller gains tuned too; 50: vcm_tune_50khz.json), the continuous tune included.
// Target: 20 kHz under 5 s on one core.
void BM_TuneVcmSampled(benchmark::State& state) {
  Spec sp = vcm_spec(true);
  sp.phase_margin_min_deg = 30;
  sp.gain_margin_min_db = 6;
  sp.modulus_margin_min = 0.5;
  tuning::TuningOptions opt;
  opt.max_iterations = 400;
  implementation::ImplementationOptions io;
  io.sampling_frequency_hz = 1000.0 * static_cast<double>(state.range(0));
  io.delay_samples = 1;
  digital::SampledResult r;
  for (auto _ : state) {
    const tuning::Result c = tuning::tune(vcm_structure(), vcm_disturbances(), sp, std::nullopt, opt);
    r = digital::tune_sampled(vcm_structure(), vcm_disturbances(), sp, io, c, opt);
    benchmark::DoNotOptimize(r);
  }
  state.counters["omega_o"] = r.has_design ? r.design.omega_o : 0.0;
  state.counters["verified"] = r.verified() ? 1 : 0;
  state.counters["row_evaluations"] = r.iterations;
}
BENCHMARK(BM_TuneVcmSampled)->Arg(20)->Arg(50)->Unit(benchmark::kMillisecond)->Iterations(1);

// The global phase alone (NLopt search + SLSQP polish), no Ipopt: `starts` = 0 is not
// allowed, so the budget of the local phase is cut to one start without role moves.
void BM_TuneVcmGlobalOnly(benchmark::State& state) {
  tuning::TuningOptions o;
  o.starts = 1;
  o.role_moves = 0;
  tuning::Result r;
  for (auto _ : state) {
    r = tuning::tune(vcm_structure(), vcm_disturbances(), vcm_spec(true), std::nullopt, o);
    keep(r);
  }
  report(state, r);
}
BENCHMARK(BM_TuneVcmGlobalOnly)->Unit(benchmark::kMillisecond)->Iterations(3);

// One start: the published Table 4 design as the config's start, no global phase.
void BM_TuneVcmFromTable4(benchmark::State& state) {
  const ObserverDesign d = test::table4_design();
  tuning::TuningOptions o;
  o.global_evaluations = 0;
  o.role_moves = 0;
  tuning::Result r;
  for (auto _ : state) {
    r = tuning::tune(vcm_structure(), vcm_disturbances(), vcm_spec(false), d, o);
    keep(r);
  }
  report(state, r);
}
BENCHMARK(BM_TuneVcmFromTable4)->Unit(benchmark::kMillisecond)->Iterations(5);

// The seed test (docs/tuning.md, "Seed independence"): the full VCM spec tuned with
// tuning.seed = 1..10; `agree` counts the seeds whose w_o is within 0.1 % of the lowest,
// `lowest` is that w_o, `cpu_s_per_seed` the mean CPU time of a tune. Not run by ctest
// (ten tunes); `tuning_tests` has the same check opt-in (RGESO_SEED_TEST=1).
void BM_TuneVcmSeeds(benchmark::State& state) {
  std::vector<double> wo;
  for (auto _ : state) {
    wo.clear();
    for (unsigned seed = 1; seed <= 10; ++seed) {
      tuning::TuningOptions o;
      o.seed = seed;
      const tuning::Result r = tuning::tune(vcm_structure(), vcm_disturbances(), vcm_spec(true), std::nullopt, o);
      wo.push_back(r.status == tuning::Status::optimal ? r.design.omega_o : INFINITY);
    }
  }
  const double lowest = *std::min_element(wo.begin(), wo.end());
  state.counters["lowest"] = lowest;
  state.counters["agree"] = static_cast<double>(std::count_if(wo.begin(), wo.end(), [&](double w) { return w <= lowest * 1.001; }));
}
BENCHMARK(BM_TuneVcmSeeds)->Unit(benchmark::kMillisecond)->Iterations(1);

// The tune of the shipped configs as `rgeso-tune tune` runs it (parse_config, its tuning
// options, the robust goal's certifier with robust-check's default options), without the
// report and plots: Arg 0 configs/vcm_tune.json, 1 vcm_tune_margins.json, 2
// vcm_tune_robust.json (docs/performance.md, issue 10 targets 1 s, 2 s, 5 s for the
// whole command).
void BM_TuneShippedConfig(benchmark::State& state) {
  static const char* const names[] = {"vcm_tune.json", "vcm_tune_margins.json", "vcm_tune_robust.json"};
  std::ifstream f(std::string(RGESO_SOURCE_DIR) + "/configs/" + names[state.range(0)]);
  std::stringstream text;
  text << f.rdbuf();
  const io::Config cfg = io::parse_config(text.str());
  const Spec& sp = *cfg.spec;
  const tuning::TuningOptions& opt = cfg.tuning;
  const tuning::Certifier certify =
      workflow::certifier_of(sp, cfg.disturbances, {});
  tuning::Result r;
  for (auto _ : state) {
    r = tuning::tune(cfg.loop, cfg.disturbances, sp, std::nullopt, opt, certify);
    keep(r);
  }
  report(state, r);
  state.counters["robust_rounds"] = r.robust_rounds;
}
BENCHMARK(BM_TuneShippedConfig)->DenseRange(0, 2)->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_CompareTable4(benchmark::State& state) {
  const ClosedLoop loop = test::vcm_loop();
  for (auto _ : state) {
    const comparison::CompareResult c = comparison::compare_observers(loop, vcm_disturbances(), vcm_spec(true));
    benchmark::DoNotOptimize(c.entries.size());
  }
}
BENCHMARK(BM_CompareTable4)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
