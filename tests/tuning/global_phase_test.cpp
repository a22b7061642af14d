// The global phase against references computed another way (docs/tuning.md, "Seed
// independence and the test set"):
// - a varied test set of random plants (second order, random poles and gain), N = 1..4
//   resonances, RGESO and GESO, q = n and q = 1, with specs feasible by construction and
//   the H-inf limit binding: a random design d0 at a chosen w_o* gives the spec (its own
//   S_i and P_i gains plus 3 dB, its H-inf peak plus 0.3 dB for M) and the zeta box is
//   [1e-3, 3 max w_i], so no resonance acts as a broadband gain that buys any
//   attenuation and the optimum stays near w_o* instead of falling to omega_min. The
//   reference optimum is min(w_o*, a differential evolution written here: penalty on the
//   re-checked violations, its own random stream); a case whose reference is within
//   5 % of omega_min (omega_min, not M, binds) is not counted. `tune` must reach or beat
//   the reference within 0.1 % on every case. ctest runs 4 cases; RGESO_TEST_COUNT
//   raises the count (and the differential evolution's size), RGESO_TEST_SEED changes the set;
// - the seed test, opt-in (RGESO_SEED_TEST=1: twenty VCM tunes): tuning.seed = 1..10 on
//   the full spec and on the spec with margin goals, at least 9 of 10 within 0.1 % of
//   the lowest w_o of each.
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
  double omega_star = 0.0;  // w_o of the design d0 the spec was built from (feasible by construction)
  bool stable = false;      // d0's loop is stable with abscissa < -0.1 rad/s (else d0 is no feasible point of the tuner's problem)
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
      if (k.violation > 0.0) v += k.violation + 1e-3;  // strict: no re-check tolerance for the reference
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
  Spec& sp = c.spec;
  sp.zeta_max = 3.0 * c.disturbances.back().frequency;
  ObserverDesign d0;
  d0.omega_o = logu(3 * w1, 30 * w1);
  if (type == ObserverType::rgeso)
    for (const auto& d : c.disturbances)
      d0.resonances.push_back({d.frequency, logu(0.1, sp.zeta_max), logu(1e-2, 1.0)});
  const ClosedLoop loop(s, d0);
  const LoopAnalysis a = analyse(loop);
  c.omega_star = d0.omega_o;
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
  c.stable = a.poles.stable && a.poles.spectral_abscissa < -0.1;  // clear of the stability backoff (1e-3 rad/s)
  return c;
}

TEST(GlobalPhaseSet, TuneReachesOrBeatsDifferentialEvolution) {
  const std::uint64_t seed = test::test_seed(20261215);
  const bool measuring = std::getenv("RGESO_TEST_COUNT") != nullptr;
  const int count = test::test_count(4);
  std::mt19937_64 rng(seed);
  int tried = 0, met = 0;
  for (int k = 0; tried < count && k < 20 * count; ++k) {
    const std::size_t N = 1 + static_cast<std::size_t>(k % 4);
    const ObserverType type = k % 3 == 2 ? ObserverType::geso : ObserverType::rgeso;
    const int q = (k / 2) % 2 == 0 ? 2 : 1;
    const Case c = random_case(rng, N, type, q);
    if (!c.stable) continue;  // d0 is not a feasible point: no reference by construction
    Options o;
    o.omega_o_max = 1000 * c.disturbances.back().max;
    const double de = de_reference(c, o.omega_o_max, seed + static_cast<std::uint64_t>(k), measuring ? 24 : 12,
                                   measuring ? 80 : 25);
    const double ref = std::min(c.omega_star, de);
    if (ref < 1.05 * c.spec.omega_min) continue;  // omega_min binds, not M: not a case of this set
    ++tried;
    const Result r = tune(c.structure, c.disturbances, c.spec, std::nullopt, o);
    const bool ok = r.status == Status::optimal && r.design.omega_o <= ref * (1 + 1e-3);
    met += ok ? 1 : 0;
    if (measuring)
      std::printf("case %d %s: tune %.6g, reference %.6g (w_o* %.6g, DE %.6g)%s\n", k, c.text.c_str(),
                  r.has_design ? r.design.omega_o : NAN, ref, c.omega_star, de, ok ? "" : "  MISSED");
    EXPECT_EQ(r.status, Status::optimal) << c.text << ": " << r.message;
    EXPECT_LE(r.design.omega_o, ref * (1 + 1e-3)) << c.text << ": reference " << ref << " (w_o* " << c.omega_star
                                                  << ", DE " << de << ")";
    EXPECT_GE(r.design.omega_o, c.spec.omega_min * (1 - 1e-9)) << c.text;
  }
  if (measuring) std::printf("tune reached the reference on %d of %d cases\n", met, tried);
  EXPECT_EQ(tried, count) << "too few cases with a binding H-inf limit";
}

// tuning.seed = 1..10 on one spec: at least 9 of the 10 w_o within 0.1 % of the lowest.
void expect_seed_independent(const Spec& spec, const char* name) {
  std::vector<double> wo;
  for (unsigned seed = 1; seed <= 10; ++seed) {
    Options o;
    o.seed = seed;
    if (spec.has_margin_goal()) o.max_iterations = 400;  // as configs/vcm_tune_margins.json
    const Result r = tune(test::vcm_structure(), test::vcm_disturbances(), spec, std::nullopt, o);
    ASSERT_EQ(r.status, Status::optimal) << name << " seed " << seed << ": " << r.message;
    wo.push_back(r.design.omega_o);
    std::printf("%s seed %u: omega_o %.6g\n", name, seed, r.design.omega_o);
  }
  const double lowest = *std::min_element(wo.begin(), wo.end());
  EXPECT_GE(std::count_if(wo.begin(), wo.end(), [&](double w) { return w <= lowest * 1.001; }), 9) << name;
}

TEST(GlobalPhaseSeeds, AtLeastNineOfTenSeedsAgreeOnTheFullVcmSpec) {
  if (!std::getenv("RGESO_SEED_TEST")) GTEST_SKIP() << "opt-in: RGESO_SEED_TEST=1 (ten full VCM tunes)";
  expect_seed_independent(test::vcm_spec(true), "full (52)");
}

TEST(GlobalPhaseSeeds, AtLeastNineOfTenSeedsAgreeWithTheMarginGoals) {
  if (!std::getenv("RGESO_SEED_TEST")) GTEST_SKIP() << "opt-in: RGESO_SEED_TEST=1 (ten VCM tunes with margin goals)";
  Spec spec = test::vcm_spec(true);  // configs/vcm_tune_margins.json: (52) plus the three goals
  spec.phase_margin_min_deg = 30.0;
  spec.gain_margin_min_db = 6.0;
  spec.modulus_margin_min = 0.5;
  expect_seed_independent(spec, "margin goals");
}

}  // namespace
}  // namespace rgeso::tuning
