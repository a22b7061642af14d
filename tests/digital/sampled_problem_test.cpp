// The rows of the sampled-data tuning problem against independent computations: the
// loop's responses against a sampled-data model built here (own companion-form plant,
// own ZOH by the matrix exponential, own delay line, the assembled controller's transfer),
// crossing rows against the margins module on the same loop, tracked peaks against a
// dense scan, and the difference Jacobian against a higher-order difference.
#include "digital/sampled_problem.h"

#include <gtest/gtest.h>

#include <unsupported/Eigen/MatrixFunctions>

#include <cmath>

#include "implementation/loops.h"
#include "test_util.h"
#include "vcm_fixture.h"

namespace rgeso::digital {
namespace {

constexpr double kPi = 3.14159265358979323846;

// y^(j) / u = s^j num / den in companion form, physical time; ZOH at T by
// expm([[A, B], [0, 0]] T); transfer at z by a direct solve.
struct OwnPlant {
  Eigen::MatrixXd Ad, Bd, C, D;
  OwnPlant(const LoopStructure& st, double T) {
    const Polynomial& den = st.plant_den;
    const int n = den.degree();
    const double lead = den[n];
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n), B = Eigen::MatrixXd::Zero(n, 1);
    for (int i = 0; i + 1 < n; ++i) A(i, i + 1) = 1.0;
    for (int i = 0; i < n; ++i) A(n - 1, i) = -den[i] / lead;
    B(n - 1, 0) = 1.0 / lead;
    C = Eigen::MatrixXd::Zero(st.q, n);
    D = Eigen::MatrixXd::Zero(st.q, 1);
    for (int j = 0; j < st.q; ++j) {
      // s^j num, reduced modulo den when of degree n (a direct term).
      std::vector<double> c(static_cast<std::size_t>(n + 1), 0.0);
      for (int k = 0; k <= st.plant_num.degree(); ++k) c[static_cast<std::size_t>(k + j)] = st.plant_num[k];
      const double d = c[static_cast<std::size_t>(n)] / lead;
      D(j, 0) = d;
      for (int k = 0; k < n; ++k) C(j, k) = c[static_cast<std::size_t>(k)] - d * den[k];
    }
    Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n + 1, n + 1);
    M.topLeftCorner(n, n) = A * T;
    M.topRightCorner(n, 1) = B * T;
    const Eigen::MatrixXd E = M.exp();
    Ad = E.topLeftCorner(n, n);
    Bd = E.topRightCorner(n, 1);
  }
  cplx at(cplx z, int j) const {
    const Eigen::Index n = Ad.rows();
    const Eigen::MatrixXcd M = z * Eigen::MatrixXcd::Identity(n, n) - Ad.cast<cplx>();
    const Eigen::VectorXcd x = M.fullPivLu().solve(Bd.cast<cplx>());
    return (C.row(j).cast<cplx>() * x)(0) + D(j, 0);
  }
};

// G_d^y of the controller's assembled state space with the own plant and delay z^-K.
cplx own_gdy(const implementation::DiscreteController& c, const OwnPlant& p, double w) {
  const cplx z = std::polar(1.0, w * c.sample_time);
  cplx L = 0.0;
  for (int j = 0; j < c.q; ++j) L += c.assembled.transfer(z, 1 + j, 0) * p.at(z, j);
  L = -L * std::pow(z, -c.delay_samples);
  return p.at(z, 0) / (1.0 + L);
}

struct Case {
  LoopStructure structure;
  ObserverDesign design;
  Spec spec;
  double fs;
  int delay;
};

std::vector<Case> cases() {
  std::vector<Case> out;
  Spec s = test::vcm_spec();
  s.phase_margin_min_deg = 30;
  s.gain_margin_min_db = 6;
  s.modulus_margin_min = 0.5;
  out.push_back({test::vcm_structure(), test::table4_design(3000.0), s, 20000.0, 1});
  out.push_back({test::vcm_structure(), test::table4_design(1500.0), s, 8000.0, 2});
  const ClosedLoop third = test::third_order_loop();
  Spec s3;
  s3.omega_min = 50;
  s3.attenuation_db = {-40};
  s3.hinf_db = 0;
  s3.phase_margin_min_deg = 30;
  s3.gain_margin_min_db = 3;
  out.push_back({third.structure(), third.design(), s3, 2000.0, 1});
  return out;
}

implementation::ImplementationOptions options_of(const Case& c) {
  implementation::ImplementationOptions o;
  o.sampling_frequency_hz = c.fs;
  o.delay_samples = c.delay;
  return o;
}

// The problem of a case (its resonances where the design puts them) and the case's
// design on its sampled loop.
struct CaseSetup {
  std::vector<double> w_res;
  std::unique_ptr<tuning::Problem> problem;
  std::unique_ptr<SampledProblem> sp;
  std::unique_ptr<SampledPoint> point;
  explicit CaseSetup(const Case& c) {
    for (const Resonance& r : c.design.resonances) w_res.push_back(r.omega);
    problem = std::make_unique<tuning::Problem>(c.structure, w_res, c.spec);
    sp = std::make_unique<SampledProblem>(*problem, options_of(c), 1.0 / c.fs);
    point = sp->at(c.design);
  }
};

TEST(SampledRows, GdyEqualsAnIndependentSampledDataModel) {
  for (const Case& c : cases()) {
    const CaseSetup su(c);
    const auto& p = su.point;
    const OwnPlant own(c.structure, 1.0 / c.fs);
    for (double f : {0.01, 0.07, 0.2, 0.45, 0.93}) {
      const double w = f * kPi * c.fs;
      const double mine = 20 * std::log10(std::abs(own_gdy(p->controller, own, w)));
      EXPECT_NEAR(response_db(p->sampled, ConstraintKind::hinf, w), mine, 1e-7) << c.fs << " " << w;
    }
  }
}

TEST(SampledRows, CrossingRowsEqualTheMarginsOfTheSampledLoop) {
  for (const Case& c : cases()) {
    const CaseSetup su(c);
    SampledProblem& sp = *su.sp;
    const auto& p = su.point;
    const LoopAnalysis cont = analyse(p->loop);
    const implementation::SampledAnalysis a = implementation::analyse_sampled(p->loop, cont, p->controller);
    sp.set_crossings(a.analysis.margins);
    ASSERT_FALSE(sp.crossings.empty());
    for (tuning::CrossingGoal g : sp.crossings) {
      g.frequency *= std::exp(0.3 * g.track);  // the row finds the crossing from near it
      const tuning::CrossingValue v = crossing_value(p->sampled, g);
      ASSERT_TRUE(v.found);
      double expect = 0.0;
      bool matched = false;
      if (g.kind == ConstraintKind::gain_margin) {
        for (const PhaseCrossing& x : a.analysis.margins.phase_crossings)
          if (std::abs(x.frequency / v.frequency - 1) < 1e-7) expect = x.gain_margin_db, matched = true;
      } else if (g.kind == ConstraintKind::phase_margin) {
        for (const GainCrossing& x : a.analysis.margins.gain_crossings)
          if (std::abs(x.frequency / v.frequency - 1) < 1e-7) expect = x.phase_margin_deg, matched = true;
      } else {
        continue;
      }
      ASSERT_TRUE(matched) << to_string(g.kind) << " at " << v.frequency;
      EXPECT_NEAR(v.margin, expect, 1e-6) << to_string(g.kind);
    }
  }
}

TEST(SampledRows, TrackedPeakIsTheMaximumOfADenseScan) {
  for (const Case& c : cases()) {
    const CaseSetup su(c);
    const auto& p = su.point;
    const LoopAnalysis cont = analyse(p->loop);
    const implementation::SampledAnalysis a = implementation::analyse_sampled(p->loop, cont, p->controller);
    const double wp = a.analysis.gdy_peak.frequency;
    tuning::GainPoint g{ConstraintKind::hinf, -1, wp * 1.03, 0.0, 0.1};
    double at = 0.0;
    const double v = point_gain_db(p->sampled, g, &at);
    double scan = -HUGE_VAL;
    for (int k = 0; k <= 4000; ++k) {
      const double w = std::min(kPi * c.fs, wp * 1.03 * std::exp(-0.1 + 0.2 * k / 4000.0));
      scan = std::max(scan, response_db(p->sampled, ConstraintKind::hinf, w));
    }
    EXPECT_GE(v, scan - 1e-9);
    EXPECT_LE(v, scan + 1e-3);  // a 4000-point scan misses the top by at most this here
    EXPECT_NEAR(v, 20 * std::log10(a.analysis.gdy_peak.gain), 1e-6);
  }
}

// The central-difference Jacobian (step 1e-5) against a fourth-order difference at a
// step of 1e-4.
TEST(SampledRows, DerivativesAgreeWithHigherOrderDifferences) {
  const Case c = cases()[0];
  std::vector<double> w_res;
  for (const Resonance& r : c.design.resonances) w_res.push_back(r.omega);
  const tuning::Problem problem(c.structure, w_res, c.spec);
  SampledProblem sp(problem, options_of(c), 1.0 / c.fs);
  sp.add_spec_points();
  const std::vector<double> x = problem.variables(c.design);
  sp.add_peak_rows(x, 2.0, 4, 10.0);
  const auto p = sp.at(x);
  const implementation::SampledAnalysis a = implementation::analyse_sampled(p->loop, analyse(p->loop), p->controller);
  sp.set_crossings(a.analysis.margins);
  std::vector<double> g, jac;
  sp.evaluate(x, g, &jac);
  const std::size_t n = x.size(), m = sp.rows();
  const double h = 1e-4;
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<std::vector<double>> v(4);
    const double d[4] = {2 * h, h, -h, -2 * h};
    for (int k = 0; k < 4; ++k) {
      std::vector<double> xk = x;
      xk[i] += d[k];
      sp.values(xk, v[static_cast<std::size_t>(k)]);
    }
    for (std::size_t j = 0; j < m; ++j) {
      const double ref = (-v[0][j] + 8 * v[1][j] - 8 * v[2][j] + v[3][j]) / (12 * h);
      EXPECT_NEAR(jac[j * n + i], ref, 1e-3 * std::max(1.0, std::abs(ref))) << "row " << j << " x" << i;
    }
  }
}

}  // namespace
}  // namespace rgeso::digital
