// The global phase against references computed another way (docs/tuning.md, "Seed
// independence and the test set"):
// - a varied test set of random plants (second order, random poles and gain), N = 1..4
//   resonances, RGESO and GESO, q = n and q = 1, with specs feasible by construction: a
//   random design d0's own gains plus slack give S_i and P_i, and its H-inf peak plus
//   0.3 dB gives M, so M binds near d0 (the resonances cannot buy their way below it);
//   the reference optimum is a differential evolution written here (penalty on the
//   re-checked violations, its own random stream); `tune` must reach or beat it.
//   ctest runs the first cases (RGESO_TEST_COUNT raises the count, RGESO_TEST_SEED
//   changes the set);
// - the seed test, opt-in (RGESO_SEED_TEST=1: ten full VCM tunes): tuning.seed = 1..10 on
//   the full spec, at least 9 within 0.1 % of the lowest w_o.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <random>
#include <sstream>

#include "observer/analysis.h"
#include "tuning/tune.h"
#include "vcm_fixture.h"

namespace rgeso::tuning {
namespace {

struct Case {
  LoopStructure structure;
  std::vector<Disturbance> disturbances;
  Spec spec;
  std::string text;
};

// The re-checked violation sum of design (x in ln units, problem.h order) for the case.
double violation(const Case& c, const std::vector<double>& x) {
  ObserverDesign d;
  d.omega_o = std::exp(x[0]);
  const std::size_t N = (x.size() - 1) / 2;
  for (std::size_t i = 0; i < N; ++i)
    d.resonances.push_back({c.disturbances[i].frequency, std::exp(x[1 + i]), std::exp(x[1 + N + i])});
  try {
    const ClosedLoop loop(c.structure, d);
    const LoopAnalysis a = analyse(loop);
    double v = 0.0;
    for (const auto& k : evaluate_constraints(loop, a, c.spec, design_frequencies(c.disturbances, c.spec.design_frequencies)))
      if (!k.satisfied) v += k.violation + 1e-3;
    return v;
  } catch (const std::exception&) {
    return 1e6;
  }
}

// Differential evolution (DE/rand/1/bin, F = 0.7, CR = 0.9) on ln w_o + 100 violation over
// the box of (52); returns the lowest w_o of a design with no violation (inf if none).
double de_reference(const Case& c, double omega_o_max, std::uint64_t seed, int population, int generations) {
  const std::size_t N = c.structure.observer == ObserverType::rgeso ? c.disturbances.size() : 0;
  const std::size_t n = 1 + 2 * N;
  std::vector<double> lo(n, std::log(c.spec.zeta_min)), hi(n, std::log(c.spec.zeta_max));
  lo[0] = std::log(c.spec.omega_min);
  hi[0] = std::log(omega_o_max);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<std::vector<double>> pop(population, std::vector<double>(n));
  std::vector<double> cost(population), viol(population);
  double best = INFINITY;
  auto score = [&](const std::vector<double>& x, double& v) {
    v = violation(c, x);
    if (v == 0.0) best = std::min(best, std::exp(x[0]));
    return x[0] + 100.0 * v;
  };
  for (int p = 0; p < population; ++p) {
    for (std::size_t k = 0; k < n; ++k) pop[p][k] = lo[k] + u(rng) * (hi[k] - lo[k]);
    cost[p] = score(pop[p], viol[p]);
  }
  for (int g = 0; g < generations; ++g)
    for (int p = 0; p < population; ++p) {
      int a, b, e;
      do a = static_cast<int>(u(rng) * population); while (a == p);
      do b = static_cast<int>(u(rng) * population); while (b == p || b == a);
      do e = static_cast<int>(u(rng) * population); while (e == p || e == a || e == b);
      std::vector<double> t = pop[p];
      const std::size_t jr = static_cast<std::size_t>(u(rng) * n);
      for (std::size_t k = 0; k < n; ++k)
        if (k == jr || u(rng) < 0.9) t[k] = std::clamp(pop[a][k] + 0.7 * (pop[b][k] - pop[e][k]), lo[k], hi[k]);
      double v = 0.0;
      const double f = score(t, v);
      if (f <= cost[p]) {
        pop[p] = t;
        cost[p] = f;
        viol[p] = v;
      }
    }
  return best;
}

// A random case: plant b0 / ((s + p1)(s + p2)), control law with both poles at -w_c, an
// observer of `type` with q measured derivatives, N disturbances; the spec from a random
// design d0 (see the file comment).
Case random_case(std::mt19937_64& rng, std::size_t N, ObserverType type, int q) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  auto logu = [&](double a, double b) { return a * std::pow(b / a, u(rng)); };
  Case c;
  LoopStructure& s = c.structure;
  const double p1 = logu(1, 100), p2 = logu(10, 1000), b0 = logu(1e2, 1e5);
  s.plant_num = Polynomial({b0});
  s.plant_den = Polynomial({p1 * p2, p1 + p2, 1.0});
  s.b0 = b0;
  s.n = 2;
  s.q = q;
  s.k = controller_gains_from_bandwidth(2, logu(50, 500), 1.0);
  s.observer = type;
  s.n_o = 2 - q;
  s.m = 1;
  const double w1 = logu(50, 300);
  for (std::size_t i = 0; i < N; ++i) {
    const double w = w1 * std::pow(1.7 + u(rng), static_cast<double>(i));
    c.disturbances.push_back({w, 0.95 * w, 1.05 * w});
  }
  ObserverDesign d0;
  d0.omega_o = logu(3 * w1, 30 * w1);
  if (type == ObserverType::rgeso)
    for (const auto& d : c.disturbances) d0.resonances.push_back({d.frequency, logu(0.1, 1e3), logu(1e-2, 1.0)});
  const ClosedLoop loop(s, d0);
  const LoopAnalysis a = analyse(loop);
  Spec& sp = c.spec;
  sp.omega_min = 0.5 * w1;
  for (const auto& d : c.disturbances) {
    sp.attenuation_db.push_back(20 * std::log10(std::abs(loop.gdy(d.frequency))) + 3.0);
    sp.band_db.push_back(std::max(20 * std::log10(std::abs(loop.gdy(0.98 * d.frequency))),
                                  20 * std::log10(std::abs(loop.gdy(1.02 * d.frequency)))) + 3.0);
    sp.band_fraction.push_back(0.02);
  }
  sp.hinf_db = 20 * std::log10(a.gdy_peak.gain) + 0.3;
  std::ostringstream t;
  t << (type == ObserverType::rgeso ? "rgeso" : "geso") << " N=" << N << " q=" << q << " plant " << b0 << "/((s+" << p1
    << ")(s+" << p2 << ")) w_c " << std::sqrt(s.k[0]) << " d0.omega_o " << d0.omega_o << " (stable "
    << a.poles.stable << ")";
  c.text = t.str();
  return c;
}

TEST(GlobalPhaseSet, TuneReachesOrBeatsDifferentialEvolution) {
  const std::uint64_t seed = test::test_seed(20261215);
  const int count = test::test_count(2);
  std::mt19937_64 rng(seed);
  int tried = 0;
  for (int k = 0; tried < count && k < 20 * count; ++k) {
    const std::size_t N = 1 + static_cast<std::size_t>(k % 4);
    const ObserverType type = (k / 4) % 3 == 2 ? ObserverType::geso : ObserverType::rgeso;
    const int q = k % 2 == 0 ? 2 : 1;
    const Case c = random_case(rng, N, type, q);
    Options o;
    o.omega_o_max = 1000 * c.disturbances.back().max;
    const Result r = tune(c.structure, c.disturbances, c.spec, std::nullopt, o);
    const double ref = de_reference(c, o.omega_o_max, seed + static_cast<std::uint64_t>(k), 16, 40);
    if (!std::isfinite(ref)) continue;  // d0 unstable or DE found nothing feasible: no reference
    ++tried;
    ASSERT_EQ(r.status, Status::optimal) << c.text << ": " << r.message;
    EXPECT_LE(r.design.omega_o, ref * (1 + 1e-3)) << c.text << ": DE reference " << ref;
    EXPECT_GE(r.design.omega_o, c.spec.omega_min * (1 - 1e-9)) << c.text;
  }
  EXPECT_EQ(tried, count) << "too few cases with a reference";
}

TEST(GlobalPhaseSeeds, AtLeastNineOfTenSeedsAgreeOnTheFullVcmSpec) {
  if (!std::getenv("RGESO_SEED_TEST")) GTEST_SKIP() << "opt-in: RGESO_SEED_TEST=1 (ten full VCM tunes)";
  std::vector<double> wo;
  for (unsigned seed = 1; seed <= 10; ++seed) {
    Options o;
    o.seed = seed;
    const Result r = tune(test::vcm_structure(), test::vcm_disturbances(), test::vcm_spec(true), std::nullopt, o);
    ASSERT_EQ(r.status, Status::optimal) << "seed " << seed << ": " << r.message;
    wo.push_back(r.design.omega_o);
    std::printf("seed %u: omega_o %.6g\n", seed, r.design.omega_o);
  }
  const double lowest = *std::min_element(wo.begin(), wo.end());
  EXPECT_GE(std::count_if(wo.begin(), wo.end(), [&](double w) { return w <= lowest * 1.001; }), 9);
}

}  // namespace
}  // namespace rgeso::tuning
