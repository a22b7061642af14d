// Benchmarks of the robust check (docs/performance.md, "Robust stability"):
//  - the VCM published design at +-10 % (goal: under 10 ms), with and without
//    the 256 random members of the counter-example search, and with certified_variation;
//  - designs of the shape `tune` returns (zeta_d at its 1e-3 bound): the VCM without the
//    band constraints (N = 3, goal: a verdict in under 0.5 s) and N = 4, 6 on the VCM
//    (goal: a verdict that is not inconclusive within 10 s), on 1 and 2 threads;
//  - scaling with the number of resonances N = 3, 6, 8 (8 to 256 vertices);
//  - brute-force gridding of the box with a pole computation per member, which gives
//    no certificate at all: 11 points per axis (11^N members) for the comparison.
#include <benchmark/benchmark.h>

#include "robust/tuned_designs.h"
#include "vcm_fixture.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "observer/analysis.h"
#include "robust/robust_check.h"

namespace {

using namespace rgeso;

using test::vcm_structure;  // VCM (58), Section 6.2

ClosedLoop vcm_paper() { return test::vcm_loop(); }  // Table 4

// N resonances at 200, 400, ... rad/s with moderate peaks (zeta_n / zeta_d = 20): a
// stable family for the scaling runs.
ClosedLoop vcm_n(int N) {
  if (N == 3) return vcm_paper();
  ObserverDesign d;
  d.omega_o = 2000;
  for (int i = 1; i <= N; ++i) d.resonances.push_back({200.0 * i, 40.0, 2.0});
  return ClosedLoop(vcm_structure(), d);
}

using test::lightly_damped;
using test::ranges;

void BM_VcmTenPercent(benchmark::State& state) {
  const ClosedLoop loop = vcm_paper();
  robust::RobustOptions o;
  o.certify_variation = false;
  o.random_members = static_cast<int>(state.range(0));
  const auto d = ranges(loop, 0.1);
  robust::RobustResult r;
  for (auto _ : state) {
    r = robust::check_family(loop, d, o);
    benchmark::DoNotOptimize(r);
  }
  if (r.verdict != robust::Verdict::robustly_stable) state.SkipWithError("VCM +-10 % not certified");
  state.counters["tests"] = static_cast<double>(r.coverage.tests);
  state.counters["members"] = static_cast<double>(r.members_checked);
}
BENCHMARK(BM_VcmTenPercent)->Arg(256)->Arg(0)->Unit(benchmark::kMillisecond);

void BM_VcmCertifiedVariation(benchmark::State& state) {
  const ClosedLoop loop = vcm_paper();
  robust::RobustOptions o;
  const auto d = ranges(loop, 0.1);
  robust::RobustResult r;
  for (auto _ : state) {
    r = robust::check_family(loop, d, o);
    benchmark::DoNotOptimize(r);
  }
  state.counters["certified_variation"] = r.certified_variation.value_or(NAN);
  state.counters["probes"] = r.certified_variation_probes;
}
BENCHMARK(BM_VcmCertifiedVariation)->Unit(benchmark::kMillisecond);

// Args: N, threads, certified_variation (0/1).
void BM_LightlyDamped(benchmark::State& state) {
  const ClosedLoop loop = lightly_damped(static_cast<int>(state.range(0)));
  robust::RobustOptions o;
  o.jobs = static_cast<int>(state.range(1));
  o.certify_variation = state.range(2) != 0;
  const auto d = ranges(loop, 0.1);
  robust::RobustResult r;
  for (auto _ : state) {
    r = robust::check_family(loop, d, o);
    benchmark::DoNotOptimize(r);
  }
  if (r.verdict == robust::Verdict::inconclusive) state.SkipWithError("inconclusive");
  state.counters["stable"] = r.verdict == robust::Verdict::robustly_stable ? 1 : 0;
  state.counters["tests"] = static_cast<double>(r.coverage.tests);
  state.counters["factor"] = static_cast<double>(r.coverage.factor_intervals);
  state.counters["joint"] = static_cast<double>(r.coverage.joint_intervals);
  state.counters["cv"] = r.certified_variation.value_or(NAN);
}
BENCHMARK(BM_LightlyDamped)
    ->Args({3, 1, 0})->Args({3, 2, 0})->Args({3, 2, 1})
    ->Args({4, 1, 0})->Args({4, 2, 0})->Args({6, 1, 0})->Args({6, 2, 0})
    ->Unit(benchmark::kMillisecond);

// The N = 3 lightly damped design at +-F where its two lightly damped ranges overlap
// (F > 1/3), with the full default budget; arg: F in percent.
void BM_LightlyDampedOverlap(benchmark::State& state) {
  const ClosedLoop loop = lightly_damped(3);
  robust::RobustOptions o;
  o.certify_variation = false;
  o.random_members = 0;
  o.witness_search = false;
  const auto d = ranges(loop, static_cast<double>(state.range(0)) / 100.0);
  robust::RobustResult r;
  for (auto _ : state) {
    r = robust::check_family(loop, d, o);
    benchmark::DoNotOptimize(r);
  }
  if (r.verdict != robust::Verdict::robustly_stable) state.SkipWithError("not certified");
  state.counters["tests"] = static_cast<double>(r.coverage.tests);
  state.counters["splits"] = static_cast<double>(r.coverage.box_splits);
  state.counters["joint"] = static_cast<double>(r.coverage.joint_intervals);
}
BENCHMARK(BM_LightlyDampedOverlap)->Arg(35)->Arg(41)->Arg(45)->Arg(60)->Unit(benchmark::kMillisecond);

void BM_ScalingN(benchmark::State& state) {
  const int N = static_cast<int>(state.range(0));
  const ClosedLoop loop = vcm_n(N);
  if (!closed_loop_poles(loop).stable) {
    state.SkipWithError("nominal member unstable");
    return;
  }
  robust::RobustOptions o;
  o.certify_variation = false;
  o.random_members = 0;
  const auto d = ranges(loop, N == 3 ? 0.1 : 0.05);
  robust::RobustResult r;
  for (auto _ : state) {
    r = robust::check_family(loop, d, o);
    benchmark::DoNotOptimize(r);
  }
  state.counters["vertices"] = static_cast<double>(std::size_t{1} << N);
  state.counters["tests"] = static_cast<double>(r.coverage.tests);
  state.counters["certified"] = r.verdict == robust::Verdict::robustly_stable ? 1 : 0;
}
BENCHMARK(BM_ScalingN)->Arg(3)->Arg(6)->Arg(8)->Unit(benchmark::kMillisecond);

// K members per axis (11 for N = 3, 5 for N = 6; RGESO_BENCH_GRID=K overrides), each
// with a pole computation: a sample, not a proof.
void BM_BruteForceGrid(benchmark::State& state) {
  const int N = static_cast<int>(state.range(0));
  const char* env = std::getenv("RGESO_BENCH_GRID");
  const int K = env ? std::max(2, std::atoi(env)) : static_cast<int>(state.range(1));
  const ClosedLoop loop = vcm_n(N);
  const auto d = ranges(loop, N == 3 ? 0.1 : 0.05);
  std::size_t members = 1;
  for (int i = 0; i < N; ++i) members *= K;
  bool all_stable = true;
  for (auto _ : state) {
    all_stable = true;
    for (std::size_t m = 0; m < members; ++m) {
      ObserverDesign od = loop.design();
      std::size_t idx = m;
      for (int i = 0; i < N; ++i) {
        const double t = static_cast<double>(idx % K) / (K - 1);
        idx /= K;
        od.resonances[static_cast<std::size_t>(i)].omega = d[static_cast<std::size_t>(i)].min + t * (d[static_cast<std::size_t>(i)].max - d[static_cast<std::size_t>(i)].min);
      }
      all_stable = closed_loop_poles(ClosedLoop(loop.structure(), od)).stable && all_stable;
    }
    benchmark::DoNotOptimize(all_stable);
  }
  state.counters["members"] = static_cast<double>(members);
  state.counters["all_stable"] = all_stable ? 1 : 0;
}
BENCHMARK(BM_BruteForceGrid)->Args({3, 11})->Args({6, 5})->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
