// The global phase against references computed another way (docs/tuning.md, "Seed
// independence and the test set"):
// - GlobalPhaseSet: a varied test set of random plants (second order, random poles and
//   gain), N = 1..4 resonances, RGESO and GESO, q = n and q = 1 (kKinds: the first 12
//   cases hold every N of both observers, the RGESO with both q), with specs feasible by
//   construction and the H-inf limit binding: a random design d0 at a chosen w_o* gives
//   the spec (its own S_i and P_i gains plus 3 dB, its H-inf peak plus 0.3 dB for M); d0's
//   resonances are damped (zeta_d >= 1 rad/s, so d0 is clear of the stability backoff),
//   the zeta box is [1e-3, w_1] (no resonance can act as a broadband gain) or [1e-3, 3 w_N],
//   and the optimum stays near w_o* instead of falling to omega_min (random_case explains
//   why). The reference optimum is min(w_o*, a differential evolution written here:
//   penalty on the re-checked violations, its own random stream);
//   a draw whose reference is within 5 % of omega_min (omega_min, not M, binds) or whose
//   d0 is not clear of the imaginary axis is replaced by the next draw. `tune` must reach
//   or beat the reference within 0.1 % on every case. ctest runs 4 cases (one an RGESO
//   with N = 3); RGESO_TEST_COUNT raises the count (and the differential evolution's
//   size), RGESO_TEST_SEED changes the set;
// - GoalSet: the same random cases with a margin goal (modulus margin, or the phase margin
//   where the modulus margin is 1) at d0's own value and M loose, counted when the goal
//   binds; references: the differential evolution (the goal is in the re-checked
//   violations) and a dense scan of w_o with d0's resonances fixed. ctest runs 3 cases;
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
  ObserverDesign d0;        // that design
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

// Which margin goal a case of GoalSet carries (none: GlobalPhaseSet's (52) cases).
enum class Goal { none, modulus_margin, phase_margin };

// The goal's value for a design analysed as `a` (the re-check's own evaluation,
// margin_constraints: min over w of |1 + L|, or the smallest PM over every gain crossing).
double goal_value(const LoopAnalysis& a, Goal goal) {
  Spec probe;
  if (goal == Goal::modulus_margin) probe.modulus_margin_min = 0.5;
  if (goal == Goal::phase_margin) probe.phase_margin_min_deg = 30.0;
  return margin_constraints(a, probe).at(0).value;
}

// A random case: plant b0 / ((s + p1)(s + p2)), control law with both poles at -w_c, an
// observer of `type` with q measured derivatives, N disturbances at w_1 (1.7..2.7)^i;
// the spec from a random design d0 at w_o* in [3 w_1, 30 w_1] (see the file comment).
//
// The construction of d0's resonances and of the zeta box (why M binds for N = 3, 4):
// - zeta_d of d0 in [1, 10] rad/s: the closed-loop poles that the resonances bring sit
//   near -zeta/2 (the roots of s^2 + zeta s + w_i^2), so d0's spectral abscissa is below
//   -0.5 rad/s and d0 is a feasible point of the tuner's problem (Re p <= -1e-3 rad/s
//   internally). With zeta_d in [0.01, 1] as before, d0's abscissa was -0.007..-0.07 rad/s
//   on 14 of the first 16 RGESO draws (every N = 3, 4 draw among them), the case was dropped,
//   and the set held no RGESO case with N >= 3;
// - zeta_n of d0 in [3 zeta_d, zeta_max]: |R_i(j w_i)| = zeta_n / zeta_d of 3 or more, a
//   notch at each w_i as a tuned design has;
// - the zeta box [1e-3, zeta_max]: zeta_max = w_1, the lowest disturbance frequency, with
//   `narrow` (else 3 w_N, up to 60 w_1 for N = 4, as before). In the narrow box
//   R_i = (s^2 + zeta_n s + w_i^2)/(s^2 + zeta_d s + w_i^2) differs from 1 only within
//   about zeta/2 <= w_1/2 of w_i, so no resonance can act as a broadband gain on the loop
//   (a resonance with zeta >> w_i is the constant zeta_n/zeta_d over [w_i^2/zeta, zeta]
//   and buys attenuation over that whole band); G_d^y away from the w_i is the GESO's,
//   whose peak grows as w_o falls. The wide box lets the optimiser use broad resonances
//   (a harder problem: the optimum may move them far from d0's), and M still binds there:
//   ln w_o cannot fall far before some peak exceeds M;
// - M = d0's peak + 0.3 dB: the optimum stays a few per cent below w_o*, far above
//   omega_min = w_1 / 2 (a draw whose reference falls within 5 % of omega_min is not
//   counted, see GlobalPhaseSet).
// With `goal`, the H-inf limit is loose (d0's peak + 6 dB) and the goal's limit is d0's
// own value of it (modulus margin, or the smallest phase margin over the gain crossings):
// d0 meets it with equality, so the spec is feasible, and the goal (not M) decides how
// far w_o can fall (GoalSet counts a case only when it does, see there).
Case random_case(std::mt19937_64& rng, std::size_t N, ObserverType type, int q, bool narrow,
                 Goal goal = Goal::none) {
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
  sp.zeta_max = narrow ? w1 : 3.0 * c.disturbances.back().frequency;
  ObserverDesign d0;
  d0.omega_o = logu(3 * w1, 30 * w1);
  if (type == ObserverType::rgeso)
    for (const auto& d : c.disturbances) {
      const double zeta_d = logu(1.0, 10.0);
      d0.resonances.push_back({d.frequency, logu(3.0 * zeta_d, sp.zeta_max), zeta_d});
    }
  const ClosedLoop loop(s, d0);
  const LoopAnalysis a = analyse(loop);
  c.omega_star = d0.omega_o;
  c.d0 = d0;
  sp.omega_min = 0.5 * w1;
  for (const auto& d : c.disturbances) {
    sp.attenuation_db.push_back(20 * std::log10(std::abs(loop.gdy(d.frequency))) + 3.0);
    sp.band_db.push_back(std::max(20 * std::log10(std::abs(loop.gdy(0.98 * d.frequency))),
                                  20 * std::log10(std::abs(loop.gdy(1.02 * d.frequency)))) + 3.0);
    sp.band_fraction.push_back(0.02);
  }
  sp.hinf_db = 20 * std::log10(a.gdy_peak.gain) + (goal == Goal::none ? 0.3 : 6.0);
  std::ostringstream t;
  t << (type == ObserverType::rgeso ? "rgeso" : "geso") << " N=" << N << " q=" << q << " plant " << b0 << "/((s+" << p1
    << ")(s+" << p2 << ")) w_c " << std::sqrt(s.k[0]) << " w_1 " << w1 << " zeta_max " << sp.zeta_max
    << " d0.omega_o " << d0.omega_o;
  for (const auto& r : d0.resonances) t << " (" << r.omega << ", " << r.zeta_n << ", " << r.zeta_d << ")";
  c.stable = a.poles.stable && a.poles.spectral_abscissa < -0.1;  // clear of the stability backoff (1e-3 rad/s)
  if (goal != Goal::none && c.stable) {
    // The modulus margin of these loops is often 1 (|S| <= 1 at every w, typical of
    // q = 2): no limit of it can bind, and the phase margin is the goal then.
    if (goal == Goal::modulus_margin && goal_value(a, goal) > 0.99) goal = Goal::phase_margin;
    const double v = goal_value(a, goal);
    // A finite goal inside its domain, else d0 carries no such goal: not a case.
    if (goal == Goal::modulus_margin && v > 0.0) sp.modulus_margin_min = v;
    else if (goal == Goal::phase_margin && v > 0.0 && v < 180.0) sp.phase_margin_min_deg = v;
    else c.stable = false;
    t << (goal == Goal::modulus_margin ? " modulus_margin_min " : " phase_margin_min_deg ") << v;
  }
  c.text = t.str();
  return c;
}

// The kinds of case in the order the sets draw them: the first 12 hold every N = 1..4 of the
// RGESO with q = 2 and q = 1 (each N and each q in both zeta boxes), and N = 1..4 of the GESO
// (q = 1 for N = 1, 2, q = 2 for N = 3, 4); the first 4 (ctest's count) hold an RGESO with
// N = 3. Past 16 the list repeats.
struct Kind {
  std::size_t N;
  ObserverType type;
  int q;
  bool narrow = true;  // zeta box [1e-3, w_1] (else [1e-3, 3 w_N]); no matter for a GESO
};
constexpr ObserverType R = ObserverType::rgeso, G = ObserverType::geso;
const Kind kKinds[] = {
    {3, R, 2, true}, {2, G, 1}, {1, R, 1, false}, {4, G, 2}, {2, R, 2, false}, {4, R, 1, true},
    {1, G, 1}, {3, R, 1, false}, {3, G, 2}, {4, R, 2, false}, {2, R, 1, true}, {1, R, 2, true},
    {1, G, 2}, {2, G, 2}, {3, G, 1}, {4, G, 1},
};
constexpr int kDraws = 20;  // random draws per slot until one gives a case of the set

std::string kind_text(const Kind& k) {
  return std::string(k.type == R ? "rgeso" : "geso") + " N=" + std::to_string(k.N) + " q=" + std::to_string(k.q) +
         (k.type == R ? (k.narrow ? " narrow zeta box" : " wide zeta box") : "");
}

// The lowest w_o on a dense scan (40 points per decade over [omega_min, w_o*], then 40
// bisection steps against the infeasible neighbour) at which the design with d0's
// resonances (none for a GESO) has no re-checked violation of `spec`: an upper bound on
// the optimum found without any optimiser (for a GESO, w_o is the only variable and the
// scan is the optimum up to features narrower than a grid step). w_o* itself is feasible.
double scan_reference(const Case& c, const Spec& spec) {
  Case probe = c;
  probe.spec = spec;
  std::vector<double> x(1 + 2 * c.d0.resonances.size());
  const std::size_t N = c.d0.resonances.size();
  for (std::size_t i = 0; i < N; ++i) {
    x[1 + i] = std::log(c.d0.resonances[i].zeta_n);
    x[1 + N + i] = std::log(c.d0.resonances[i].zeta_d);
  }
  auto feasible = [&](double wo) {
    x[0] = std::log(wo);
    return violation(probe, x) == 0.0;
  };
  const double lo = c.spec.omega_min, hi = c.omega_star;
  const int points = std::max(2, static_cast<int>(std::ceil(40 * std::log10(hi / lo))));
  double below = 0.0;
  for (int k = 0; k <= points; ++k) {
    const double wo = lo * std::pow(hi / lo, static_cast<double>(k) / points);
    if (!feasible(wo)) {
      below = wo;
      continue;
    }
    if (below == 0.0) return wo;  // omega_min itself
    double f = wo;
    for (int i = 0; i < 40; ++i) {
      const double mid = std::sqrt(below * f);
      (feasible(mid) ? f : below) = mid;
    }
    return f;
  }
  return hi;
}

// Whether `tune` reached the reference: status optimal, w_o <= ref (1 + 0.1 %), and the
// design, analysed afresh here, meets every constraint of the spec (within the tolerances
// of evaluate_constraints) with its zetas inside the box: a design that beats the
// reference must be a feasible one.
// The status must be optimal, or feasible (a verified design where no solve converged,
// docs/tuning.md "Statuses": it meets every requirement, exit 0); the design is re-checked
// here on a fresh analysis either way.
bool check_case(const Case& c, const Result& r, double ref, const std::string& detail) {
  const bool verified_status = r.status == Status::optimal || r.status == Status::feasible;
  bool ok = verified_status && r.design.omega_o <= ref * (1 + 1e-3);
  EXPECT_TRUE(verified_status) << c.text << ": " << to_string(r.status) << ": " << r.message;
  EXPECT_LE(r.design.omega_o, ref * (1 + 1e-3)) << c.text << ": reference " << ref << " (" << detail << ")";
  EXPECT_GE(r.design.omega_o, c.spec.omega_min * (1 - 1e-9)) << c.text;
  if (!r.has_design) return false;
  const ClosedLoop loop(c.structure, r.design);
  const auto k = evaluate_constraints(loop, analyse(loop), c.spec,
                                      design_frequencies(c.disturbances, c.spec.design_frequencies));
  const bool feasible = all_satisfied(k);
  EXPECT_TRUE(feasible) << c.text << ": the tuned design fails the spec's re-check here";
  for (const auto& res : r.design.resonances) {
    EXPECT_GE(res.zeta_n, c.spec.zeta_min * (1 - 1e-9)) << c.text;
    EXPECT_LE(res.zeta_n, c.spec.zeta_max * (1 + 1e-9)) << c.text;
    EXPECT_GE(res.zeta_d, c.spec.zeta_min * (1 - 1e-9)) << c.text;
    EXPECT_LE(res.zeta_d, c.spec.zeta_max * (1 + 1e-9)) << c.text;
  }
  return ok && feasible;
}

// Where the chosen design's attempt started (structured, global, role, ...), for the
// measuring runs' lines.
std::string best_origin(const Result& r) {
  if (r.best_attempt < 0 || r.best_attempt >= static_cast<int>(r.attempts.size())) return "none";
  return r.attempts[static_cast<std::size_t>(r.best_attempt)].origin;
}

// Every attempt of a tune that missed its reference, for the report.
void print_attempts(const Result& r) {
  for (const auto& at : r.attempts)
    std::printf("  attempt %s %d: start w_o %.6g, %s (%d iterations, %d exchange rounds), verified %d, violation %.3g, "
                "w_o %.6g%s%s\n",
                at.origin.c_str(), at.candidate, at.start_omega_o, at.ipopt_status.c_str(), at.iterations,
                at.exchange_rounds, at.verified ? 1 : 0, at.violation, at.has_design ? at.design.omega_o : NAN,
                at.error.empty() ? "" : ", error ", at.error.c_str());
}

TEST(GlobalPhaseSet, TuneReachesOrBeatsDifferentialEvolution) {
  const std::uint64_t seed = test::test_seed(20261215);
  const bool measuring = std::getenv("RGESO_TEST_COUNT") != nullptr;
  const int count = test::test_count(4);
  std::mt19937_64 rng(seed);
  int met = 0;
  for (int slot = 0; slot < count; ++slot) {
    const Kind& kind = kKinds[slot % 16];
    bool counted = false;
    for (int draw = 0; draw < kDraws && !counted; ++draw) {
      const Case c = random_case(rng, kind.N, kind.type, kind.q, kind.narrow);
      if (!c.stable) continue;  // d0 is not a feasible point: no reference by construction
      TuningOptions o;
      o.omega_o_max = 1000 * c.disturbances.back().max;
      const double de = de_reference(c, o.omega_o_max, seed + 100 * static_cast<std::uint64_t>(slot) + draw,
                                     measuring ? 24 : 12, measuring ? 80 : 25);
      const double ref = std::min(c.omega_star, de);
      if (ref < 1.05 * c.spec.omega_min) continue;  // omega_min binds, not M: not a case of this set
      counted = true;
      const Result r = tune(c.structure, c.disturbances, c.spec, std::nullopt, o);
      std::ostringstream detail;
      detail << "w_o* " << c.omega_star << ", DE " << de;
      const bool ok = check_case(c, r, ref, detail.str());
      met += ok ? 1 : 0;
      std::printf("case %d.%d %s: tune %.6g, reference %.6g (%s; omega_min %.4g; %zu attempts, best from %s, %.2f s)%s\n",
                  slot, draw, c.text.c_str(), r.has_design ? r.design.omega_o : NAN, ref, detail.str().c_str(),
                  c.spec.omega_min, r.attempts.size(), best_origin(r).c_str(), r.seconds, ok ? "" : "  MISSED");
      if (!ok) print_attempts(r);
    }
    EXPECT_TRUE(counted) << "slot " << slot << " (" << kind_text(kind) << "): no draw of " << kDraws
                         << " gave a case with a binding H-inf limit";
  }
  std::printf("tune reached the reference on %d of %d cases\n", met, count);
}

// A case GlobalPhaseSet drew with RGESO_TEST_SEED=7 RGESO_TEST_COUNT=12 where `tune` missed
// (2026-12-15): slot 7 (RGESO, N = 3, q = 1, wide zeta box), replayed from the generator
// (slots 0..6 each took their first draw, so the case is the 8th draw of the stream).
// d0 (w_o* 602.157) is feasible by construction and the differential evolution finds a
// feasible design at 582.367. Every attempt passed the re-check but none converged (Ipopt
// stalls at mu ~ 4e-4 with tiny steps: a kink of the max-type constraints at the
// optimum), and tune reported `infeasible` with its first zero-violation design (583.42).
// It now reports the lowest verified design with status `feasible` (582.019, below the
// reference). Opt-in (RGESO_TEST_COUNT set): one N = 3 tune of about 9 s.
TEST(GlobalPhaseSetReplay, Seed7Slot7RgesoN3Q1WideBox) {
  if (!std::getenv("RGESO_TEST_COUNT")) GTEST_SKIP() << "opt-in with RGESO_TEST_COUNT (one slow N = 3 tune)";
  std::mt19937_64 rng(7);
  Case c;
  for (int slot = 0; slot <= 7; ++slot)
    c = random_case(rng, kKinds[slot].N, kKinds[slot].type, kKinds[slot].q, kKinds[slot].narrow);
  ASSERT_TRUE(c.stable) << c.text;
  ASSERT_NEAR(c.omega_star, 602.157, 1e-3) << "the generator changed: this is no longer the case that was missed";
  TuningOptions o;
  o.omega_o_max = 1000 * c.disturbances.back().max;
  const double de = de_reference(c, o.omega_o_max, 7 + 100 * 7, 24, 80);
  const double ref = std::min(c.omega_star, de);
  const Result r = tune(c.structure, c.disturbances, c.spec, std::nullopt, o);
  std::ostringstream detail;
  detail << "w_o* " << c.omega_star << ", DE " << de;
  const bool ok = check_case(c, r, ref, detail.str());
  std::printf("%s: %s, tune %.6g, reference %.6g (%s; %zu attempts, %.2f s)%s\n  message: %s\n", c.text.c_str(),
              to_string(r.status).c_str(), r.has_design ? r.design.omega_o : NAN, ref, detail.str().c_str(),
              r.attempts.size(), r.seconds, ok ? "" : "  MISSED", r.message.c_str());
  if (!ok) print_attempts(r);
}

// Margin goals binding by construction (random_case with a goal): the goal's limit is d0's
// own modulus margin or smallest phase margin, M is loose (d0's peak + 6 dB). References,
// computed without the tuner:
// - the differential evolution above on the re-checked violations, which include the goal
//   (evaluate_constraints evaluates every crossing's margin on a fresh analysis);
// - a dense scan of w_o with d0's resonances fixed (scan_reference), exact for a GESO;
// - w_o* (d0 meets the goal with equality).
// The reference is the lowest of the three. A case counts only when the goal binds along
// the scan: the scan without the goal (the same spec minus the goal) ends at least 5 %
// lower, so the goal, not (52), sets w_o there. `tune` must reach or beat the reference
// within 0.1 %. Even slots ask for the modulus margin, odd ones for the phase margin (also
// where d0's modulus margin is 1). ctest runs 3 cases (kinds as GlobalPhaseSet's first 3);
// RGESO_TEST_COUNT raises the count.
TEST(GoalSet, TuneWithAMarginGoalReachesOrBeatsTheReferences) {
  const std::uint64_t seed = test::test_seed(20261216);
  const bool measuring = std::getenv("RGESO_TEST_COUNT") != nullptr;
  const int count = test::test_count(3);
  std::mt19937_64 rng(seed);
  int met = 0;
  for (int slot = 0; slot < count; ++slot) {
    const Kind& kind = kKinds[slot % 16];
    const Goal goal = slot % 2 == 0 ? Goal::modulus_margin : Goal::phase_margin;
    bool counted = false;
    for (int draw = 0; draw < kDraws && !counted; ++draw) {
      const Case c = random_case(rng, kind.N, kind.type, kind.q, kind.narrow, goal);
      if (!c.stable) continue;  // d0 not a feasible point, or it has no such margin
      Spec plain = c.spec;      // (52) alone
      plain.modulus_margin_min.reset();
      plain.phase_margin_min_deg.reset();
      const double scan_plain = scan_reference(c, plain), scan = scan_reference(c, c.spec);
      if (scan < 1.05 * scan_plain) continue;  // the goal does not bind along the scan
      TuningOptions o;
      o.omega_o_max = 1000 * c.disturbances.back().max;
      const double de = de_reference(c, o.omega_o_max, seed + 100 * static_cast<std::uint64_t>(slot) + draw,
                                     measuring ? 24 : 12, measuring ? 80 : 25);
      const double ref = std::min({c.omega_star, de, scan});
      counted = true;
      const Result r = tune(c.structure, c.disturbances, c.spec, std::nullopt, o);
      std::ostringstream detail;
      detail << "w_o* " << c.omega_star << ", DE " << de << ", scan " << scan << ", scan without the goal "
             << scan_plain;
      const bool ok = check_case(c, r, ref, detail.str());
      met += ok ? 1 : 0;
      std::printf("goal case %d.%d %s: tune %.6g, reference %.6g (%s; %zu attempts, best from %s, %.2f s)%s\n", slot, draw,
                  c.text.c_str(), r.has_design ? r.design.omega_o : NAN, ref, detail.str().c_str(),
                  r.attempts.size(), best_origin(r).c_str(), r.seconds, ok ? "" : "  MISSED");
      if (!ok) print_attempts(r);
    }
    EXPECT_TRUE(counted) << "slot " << slot << " (" << kind_text(kind) << "): no draw of " << kDraws
                         << " gave a case whose goal binds";
  }
  std::printf("tune reached the reference on %d of %d goal cases\n", met, count);
}

// tuning.seed = 1..10 on one spec: at least 9 of the 10 w_o within 0.1 % of the lowest.
void expect_seed_independent(const Spec& spec, const char* name) {
  std::vector<double> wo;
  for (unsigned seed = 1; seed <= 10; ++seed) {
    TuningOptions o;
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
