// Redesign cost of the BSF controller when one disturbance frequency moves (docs/bsf.md,
// docs/performance.md): the direct design solves (18), of dimension (19) + 1; the
// Youla-Kucera design solves (27), of dimension (28) + 1, on the central controller
// computed once. Plants: the VCM at 1 kHz (n_A = 2) and a random stable plant of order
// 14 at 800 Hz as in Section VII (n_A = n_B = 14, H_R1 = 1 - z^-2, 15 poles at 0.42).
//   build/tests/bench_bsf --benchmark_min_time=0.2
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>

#include "bsf/design.h"

namespace {

using namespace rgeso;
using namespace rgeso::bsf;

constexpr double kPi = 3.14159265358979323846;

struct Case {
  DiscretePlant plant;
  BsfOptions options;
  CentralController central;
};

Case vcm() {
  Case c;
  c.plant = discretise(Polynomial({22390.0}), Polynomial({84.9, 131.5, 1.0}), 1e-3, 0);
  c.options.sampling_frequency_hz = 1000;
  c.options.frequencies = {200, 400, 600};
  c.options.attenuation_db = {98, 86, 78};
  c.options.zeta_d = 0.05;
  c.options.extra_poles = {2, 0.5};
  c.options.hr1 = {1.0, 1.0};
  c.central = central_controller(c.plant, Polynomial(c.options.hr1), Polynomial(c.options.hs1),
                                 central_poles(c.plant, c.options.extra_poles));
  return c;
}

Case order14() {
  std::mt19937_64 gen(14);
  std::uniform_real_distribution<double> mod(0.2, 0.97), ang(0.05, 3.0), coef(-1.0, 1.0);
  std::vector<cplx> xr;
  for (int k = 0; k < 7; ++k) {
    const cplx p = std::polar(mod(gen), ang(gen));
    xr.push_back(1.0 / p);
    xr.push_back(1.0 / std::conj(p));
  }
  std::vector<double> a = (Polynomial::from_roots(xr) * (1.0 / Polynomial::from_roots(xr)[0])).coefficients();
  a[0] = 1.0;
  std::vector<double> b(15, 0.0);
  for (int k = 1; k <= 14; ++k) b[static_cast<std::size_t>(k)] = coef(gen);
  Case c;
  c.plant = discrete_plant(Polynomial(a), Polynomial(b), 0, 1.0 / 800.0);
  c.options.sampling_frequency_hz = 800;
  c.options.frequencies = {2 * kPi * 60, 2 * kPi * 75, 2 * kPi * 95};
  c.options.attenuation_db = {60, 60, 60};
  c.options.zeta_d = 0.04;
  c.options.extra_poles = {15, 0.42};
  c.options.hr1 = {1.0, 0.0, -1.0};
  c.central = central_controller(c.plant, Polynomial(c.options.hr1), Polynomial(c.options.hs1),
                                 central_poles(c.plant, c.options.extra_poles));
  return c;
}

// One redesign: the moved frequency's BSFs rebuilt, then the controller.
template <bool kYk>
void redesign(benchmark::State& state, const Case& c) {
  BsfOptions o = c.options;
  double shift = 0.0;
  for (auto _ : state) {
    shift = shift > 0.05 ? 0.0 : shift + 0.001;
    o.frequencies[0] = c.options.frequencies[0] * (1.0 + shift);  // the ANF moved w_1
    const std::vector<BandStopFilter> f = band_stop_filters(o, c.plant.sample_time);
    RstController k = kYk ? yk_design(c.plant, c.central, f) : direct_design(c.plant, c.central, f);
    benchmark::DoNotOptimize(k);
  }
}

void BM_VcmDirect(benchmark::State& s) {
  static const Case c = vcm();
  redesign<false>(s, c);
}
void BM_VcmYk(benchmark::State& s) {
  static const Case c = vcm();
  redesign<true>(s, c);
}
void BM_Order14Direct(benchmark::State& s) {
  static const Case c = order14();
  redesign<false>(s, c);
}
void BM_Order14Yk(benchmark::State& s) {
  static const Case c = order14();
  redesign<true>(s, c);
}

BENCHMARK(BM_VcmDirect);
BENCHMARK(BM_VcmYk);
BENCHMARK(BM_Order14Direct);
BENCHMARK(BM_Order14Yk);

}  // namespace

BENCHMARK_MAIN();
