// The factor bound (robust/factor_bound.h): root inclusion discs from chosen roots,
// analytic ranges of one resonant factor, the exclusion slack on hand-made enclosures,
// and the property that every enclosure holds the sampled values of H on random
// boxes, frequency intervals and t-sub-boxes of varied loops (seeded); the joint bound's
// claim checked the same way against the closed loop's characteristic polynomial.
#include "robust/factor_bound.h"
#include "robust/joint_bound.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>

#include "test_util.h"
#include "vcm_fixture.h"

namespace rgeso::robust {
namespace {

// Is x (an angle) within [r.lo, r.hi] modulo 2 pi, up to tol?
bool angle_in(double x, Range r, double tol) {
  const double k = std::floor((x - r.lo + tol) / (2.0 * M_PI));
  const double y = x - 2.0 * M_PI * k;  // in [r.lo - tol, r.lo - tol + 2 pi)
  return y <= r.hi + tol;
}

TEST(RootDiscs, HoldTheChosenRootsWithTheirMultiplicities) {
  // p = 3 s^2 (s + 2)(s + 7)^2 (s^2 + 2 s + 401): roots 0 (twice), -2, -7 (twice), -1 +- 20j.
  const std::vector<cplx> roots = {0.0, 0.0, -2.0, -7.0, -7.0, cplx(-1, 20), cplx(-1, -20)};
  const Polynomial p = Polynomial::from_roots(roots, 3.0);
  const std::vector<RootDisc> discs = root_discs(p);
  int total = 0;
  for (const RootDisc& d : discs) total += d.multiplicity;
  EXPECT_EQ(total, 7);
  for (const cplx& z : roots) {
    int holding = 0;
    for (const RootDisc& d : discs)
      if (std::abs(z - d.centre) <= d.radius) holding += d.multiplicity;
    EXPECT_GE(holding, 1) << z;
  }
  // The exact zero roots are one disc of radius 0; the simple roots' discs are tiny.
  EXPECT_EQ(discs.front().multiplicity, 2);
  EXPECT_EQ(discs.front().radius, 0.0);
  for (const RootDisc& d : discs) {
    if (d.multiplicity == 1) {
      EXPECT_LT(d.radius, 1e-9 * std::max(1.0, std::abs(d.centre))) << d.centre;
    }
  }
  EXPECT_TRUE(root_discs(Polynomial::constant(4.0)).empty());
}

TEST(ResonantFactor, AnalyticRanges) {
  const double zd = 0.01, zn = 4.0;
  // t in [-1, 1] holds 0 (|mu| = zd/zn) and both turning points +-sqrt(zd zn) = +-0.2.
  const PolarRange r = resonant_factor_range({-1.0, 1.0}, zd, zn);
  // Exact up to the outward widening for rounding (a few 1e-14 here), never inward.
  EXPECT_NEAR(r.log.lo, std::log(zd / zn), 1e-13);
  EXPECT_LE(r.log.lo, std::log(zd / zn));
  EXPECT_NEAR(r.log.hi, 0.5 * std::log((1 + zd * zd) / (1 + zn * zn)), 1e-13);
  EXPECT_GE(r.log.hi, 0.5 * std::log((1 + zd * zd) / (1 + zn * zn)));
  const double peak = std::atan(std::sqrt(zn / zd)) - std::atan(std::sqrt(zd / zn));
  EXPECT_NEAR(r.arg.hi, peak, 1e-13);
  EXPECT_NEAR(r.arg.lo, -peak, 1e-13);
  // Far from the resonance (t in [100, 200]) mu is close to 1.
  const PolarRange f = resonant_factor_range({100.0, 200.0}, zd, zn);
  EXPECT_LT(f.log.hi, 0.0);
  EXPECT_GT(f.log.lo, -1e-3);
  EXPECT_LT(f.arg.hi, 0.0);
  EXPECT_GT(f.arg.lo, -0.05);
}

TEST(ExclusionSlack, HandMadeEnclosures) {
  PolarRange h;
  h.log = {-0.1, 0.1};
  h.arg = {0.9 * M_PI, 1.1 * M_PI};
  EXPECT_LT(exclusion_slack(h), 0.0);  // H = -1 possible
  h.arg = {0.5 * M_PI, 0.8 * M_PI};
  EXPECT_NEAR(exclusion_slack(h), 0.2 * M_PI, 1e-12);  // the angle keeps 0.2 pi from pi
  h.arg = {-0.8 * M_PI, 0.8 * M_PI};
  EXPECT_NEAR(exclusion_slack(h), 0.2 * M_PI, 1e-12);  // and from -pi
  h.arg = {2.5 * M_PI, 2.8 * M_PI};
  EXPECT_NEAR(exclusion_slack(h), 0.2 * M_PI, 1e-12);  // modulo 2 pi
  h.log = {0.3, 0.5};
  h.arg = {0.0, 4.0 * M_PI};
  EXPECT_NEAR(exclusion_slack(h), 0.3, 1e-12);  // |H| > 1 everywhere
  h.arg_valid = false;
  h.log = {-INFINITY, 0.5};
  EXPECT_LT(exclusion_slack(h), 0.0);
}

// H computed directly: Cd(jv) Rd / (Cn(jv) Rn) from Horner and the factors.
cplx direct_h(const ClosedLoop& loop, double v, const std::vector<double>& w) {
  cplx h = loop.cd_polynomial().at_jw(v) / loop.cn_polynomial().at_jw(v);
  const auto& res = loop.design().resonances;
  for (std::size_t i = 0; i < w.size(); ++i)
    h *= quadratic_factor(cplx(0, v), res[i].zeta_d, w[i]) / quadratic_factor(cplx(0, v), res[i].zeta_n, w[i]);
  return h;
}

TEST(FactorBound, EnclosesSampledValuesOnRandomBoxes) {
  const std::uint64_t seed = test::test_seed(11);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  auto log_uniform = [&](double a, double b) { return a * std::pow(b / a, u(rng)); };
  int checked = 0;
  for (int family = 0; family < 40; ++family) {
    // VCM plant with the observer variants n_o = 0, m = 1; n_o = 1; m = 2, 1 to 4
    // resonances, damping from very light to heavy.
    const int variant = family % 3;
    const LoopStructure st = test::vcm_structure(ObserverType::rgeso, variant == 1 ? 1 : 0, variant == 2 ? 2 : 1);
    ObserverDesign d;
    d.omega_o = log_uniform(200, 5000);
    const int N = 1 + family % 4;
    for (int i = 0; i < N; ++i) d.resonances.push_back({200.0 * (i + 1), log_uniform(1e-3, 1e3), log_uniform(1e-3, 10)});
    const ClosedLoop loop(st, d);
    const FactorBound fb(loop);
    ASSERT_TRUE(fb.usable());
    for (int trial = 0; trial < 20; ++trial) {
      const double centre = log_uniform(50, 2000), width = centre * log_uniform(1e-4, 0.3);
      const double a = centre, b = centre + width;
      std::vector<Range> t;
      std::vector<std::pair<double, double>> q;
      for (int i = 0; i < N; ++i) {
        const double w = 200.0 * (i + 1) * (0.6 + 0.8 * u(rng)), F = 0.3 * u(rng);
        q.push_back({std::pow(w * (1 - F), 2), std::pow(w * (1 + F), 2)});
        Range r = t_range(q.back().first, q.back().second, a, b);
        if (u(rng) < 0.5) {  // a t-sub-box, as after splits
          const double x = r.lo + u(rng) * r.width(), y = r.lo + u(rng) * r.width();
          r = {std::min(x, y), std::max(x, y)};
        }
        t.push_back(r);
      }
      const PolarRange h = fb.enclose(a, b, t);
      for (int s = 0; s < 60; ++s) {
        const double v = a + u(rng) * (b - a);
        std::vector<double> w(static_cast<std::size_t>(N));
        bool inside = true;
        for (std::size_t i = 0; i < w.size(); ++i) {
          const double ti = t[i].lo + u(rng) * t[i].width(), qi = v * (ti + v);
          inside = inside && qi >= q[i].first && qi <= q[i].second;
          w[i] = std::sqrt(std::max(qi, 0.0));
        }
        if (!inside) continue;
        const cplx x = direct_h(loop, v, w);
        const std::string where = "seed " + std::to_string(seed) + " family " + std::to_string(family) + " trial " +
                                  std::to_string(trial) + " v " + std::to_string(v);
        EXPECT_GE(std::log(std::abs(x)), h.log.lo - 1e-9) << where;
        EXPECT_LE(std::log(std::abs(x)), h.log.hi + 1e-9) << where;
        if (h.arg_valid) {
          EXPECT_TRUE(angle_in(std::arg(x), h.arg, 1e-9)) << where << " arg " << std::arg(x);
        }
        // The factorisation itself: Gc = Cn Rn (1 + H).
        cplx rn = loop.cn_polynomial().at_jw(v);
        for (std::size_t i = 0; i < w.size(); ++i) rn *= quadratic_factor(cplx(0, v), d.resonances[i].zeta_n, w[i]);
        const cplx gc = loop.characteristic_with(cplx(0, v), w);
        EXPECT_LE(std::abs(rn * (1.0 + x) - gc), 1e-9 * (std::abs(rn) * (1 + std::abs(x)))) << where;
        ++checked;
      }
    }
  }
  std::printf("factor bound: %d sampled members checked (seed %llu)\n", checked, static_cast<unsigned long long>(seed));
  EXPECT_GT(checked, 10000);
}

// The joint bound's claim (robust/joint_bound.h): on a piece it excludes, every member
// (v in [a, b], t in T with w_i^2 = v (t_i + v) >= 0) has Re(conj(u) Gc(jv, w) / v^N) /
// scale >= clearance > 0, Gc from the closed loop's characteristic polynomial (an
// independent evaluation). Random loops as above, lightly damped resonances sharing a
// frequency band (so the pieces where the factor bound fails occur), narrow intervals
// and t-sub-boxes so that exclusions are common; also the vertex values against P.
TEST(JointBound, ClaimHoldsOnSampledMembersOfRandomPieces) {
  const std::uint64_t seed = test::test_seed(11);
  std::mt19937_64 rng(seed + 101);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  auto log_uniform = [&](double a, double b) { return a * std::pow(b / a, u(rng)); };
  int checked = 0, excluded = 0, not_by_factor = 0;
  for (int family = 0; family < 60; ++family) {
    const int variant = family % 3;
    const LoopStructure st = test::vcm_structure(ObserverType::rgeso, variant == 1 ? 1 : 0, variant == 2 ? 2 : 1);
    ObserverDesign d;
    d.omega_o = log_uniform(200, 5000);
    const int N = 1 + family % 3;
    for (int i = 0; i < N; ++i) d.resonances.push_back({250.0 + 20.0 * i, log_uniform(1e-2, 1e3), log_uniform(1e-3, 1)});
    const ClosedLoop loop(st, d);
    const JointBound jb(loop);
    const FactorBound fb(loop);
    for (int trial = 0; trial < 80; ++trial) {
      const double a = log_uniform(150, 400), b = a * (1 + log_uniform(1e-5, 1e-2));
      std::vector<Range> t;
      for (int i = 0; i < N; ++i) {
        // Half the pieces near the resonances (t around 0, where the factor bound fails
        // when several factors vary at once), half anywhere.
        const bool near = trial % 2 == 0;
        const double lo = near ? -log_uniform(1e-4, 1.0) : -log_uniform(1e-3, 100) * (u(rng) < 0.5 ? 1 : -1e-2);
        const double width = near ? log_uniform(1e-4, 2.0) : log_uniform(1e-3, 200);
        t.push_back({lo, lo + width});
      }
      const JointResult r = jb.evaluate(a, b, t);
      ASSERT_EQ(r.vertex_values.size(), std::size_t{1} << N);
      const std::string where = "seed " + std::to_string(seed) + " family " + std::to_string(family) + " trial " + std::to_string(trial);
      for (std::size_t k = 0; k < r.vertex_values.size(); ++k) {  // the vertex values are P(c, t_k) / scale
        const double c = 0.5 * (a + b);
        std::vector<double> w(static_cast<std::size_t>(N));
        bool real = true;
        for (std::size_t i = 0; i < w.size(); ++i) {
          const double ti = ((k >> i) & 1u) ? t[i].hi : t[i].lo, q = c * (ti + c);
          real = real && q >= 0.0;
          w[i] = std::sqrt(std::max(q, 0.0));
        }
        if (!real) continue;
        const cplx p = loop.characteristic_with(cplx(0, c), w) / std::pow(c, N) / r.scale;
        EXPECT_LE(std::abs(p - r.vertex_values[k]), 1e-8 * (1 + std::abs(p))) << where;
      }
      if (!r.excluded) continue;
      ++excluded;
      if (!(fb.slack(a, b, t) > FactorBound::kSlackTolerance)) ++not_by_factor;
      for (int s = 0; s < 40; ++s) {
        const double v = a + u(rng) * (b - a);
        std::vector<double> w(static_cast<std::size_t>(N));
        bool real = true;
        for (std::size_t i = 0; i < w.size(); ++i) {
          const double ti = t[i].lo + (s == 0 ? 0.0 : s == 1 ? 1.0 : u(rng)) * t[i].width(), q = v * (ti + v);
          real = real && q >= 0.0;
          w[i] = std::sqrt(std::max(q, 0.0));
        }
        if (!real) continue;
        const cplx p = loop.characteristic_with(cplx(0, v), w) / std::pow(v, N) / r.scale;
        EXPECT_GE((std::conj(r.direction) * p).real(), r.clearance - 1e-9 * (1 + std::abs(p))) << where << " v " << v;
        ++checked;
      }
    }
  }
  std::printf("joint bound: %d excluded pieces (%d not by the factor bound), %d sampled members (seed %llu)\n", excluded,
              not_by_factor, checked, static_cast<unsigned long long>(seed));
  EXPECT_GT(excluded, 100);
  EXPECT_GT(not_by_factor, 3);
  EXPECT_GT(checked, 2000);
}

}  // namespace
}  // namespace rgeso::robust
