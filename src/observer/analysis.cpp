#include "observer/analysis.h"

#include <algorithm>
#include <cmath>

#include "algebra/errors.h"
#include "algebra/linalg.h"

namespace rgeso {

ScaledStateSpace closed_loop_state_space(const ClosedLoop& loop) {
  const auto& st = loop.structure();
  const Polynomial gc = loop.characteristic_polynomial();
  // alpha: geometric mean of the closed-loop pole magnitudes (zero poles aside).
  int z = 0;
  while (gc[z] == 0.0 && z < gc.degree()) ++z;
  double alpha = std::pow(std::abs(gc[z] / gc.leading()), 1.0 / std::max(1, gc.degree() - z));
  if (!(alpha > 0.0) || !std::isfinite(alpha)) alpha = 1.0;

  const StateSpace plant = controllable_canonical(st.plant_num.scaled(alpha), st.plant_den.scaled(alpha));
  // C_F = B / (b0 A) with B = Rd Bd + Rn Bn split as sum_{k<q-1} b_k s^k + s^(q-1) B_top.
  const Polynomial B = loop.controller_numerator();
  const Polynomial A = loop.controller_denominator();
  const int q = st.q;
  std::vector<Polynomial> nums;
  for (int k = 0; k + 1 < q; ++k) nums.push_back(Polynomial::constant(B[k] * std::pow(alpha, k)));
  std::vector<double> top;
  for (int k = q - 1; k <= B.degree(); ++k) top.push_back(B[k]);
  nums.push_back(Polynomial(top).scaled(alpha) * std::pow(alpha, q - 1));
  const StateSpace ctrl = observable_canonical(nums, A.scaled(alpha));

  const Eigen::Index np = plant.A.rows(), nc = ctrl.A.rows();
  // Measured derivatives in scaled time: t^k y = C A^k x (no feedthrough: rel. degree >= q).
  Eigen::MatrixXd Y(q, np);
  Eigen::MatrixXd row = plant.C;
  for (int k = 0; k < q; ++k) {
    Y.row(k) = row;
    row = row * plant.A;
  }
  ScaledStateSpace out;
  out.alpha = alpha;
  Eigen::MatrixXd& Acl = out.ss.A;
  Acl = Eigen::MatrixXd::Zero(np + nc, np + nc);
  // u = -(C_c x_c + D_c Y x_p)
  const Eigen::MatrixXd DY = ctrl.D * Y;  // 1 x np
  Acl.topLeftCorner(np, np) = plant.A - plant.B * DY;
  Acl.topRightCorner(np, nc) = -plant.B * ctrl.C;
  Acl.bottomLeftCorner(nc, np) = ctrl.B * Y;
  Acl.bottomRightCorner(nc, nc) = ctrl.A;
  out.ss.B = Eigen::MatrixXd::Zero(np + nc, 1);
  out.ss.B.topRows(np) = plant.B;  // input disturbance d enters with u
  out.ss.C = Eigen::MatrixXd::Zero(1, np + nc);
  out.ss.C.leftCols(np) = plant.C;
  out.ss.D = Eigen::MatrixXd::Zero(1, 1);
  return out;
}

namespace {

// The third certificate of a pole (docs/margins.md): a simple root of the characteristic
// polynomial with an isolating disk (Polynomial::inclusion_radii, exactly one root in
// it); when the disk's relative radius is within the tolerance, that root is the pole
// (reported instead of the eigenvalue, which a badly scaled realisation can leave less
// accurate). inclusion[j] receives the relative radius of pole j's disk.
void certify_by_inclusion(const Polynomial& gc, const std::vector<cplx>& z, const std::vector<std::size_t>& pole_of,
                          const std::vector<bool>& simple, const PoleOptions& opt, ClosedLoopPoles& r,
                          std::vector<double>& inclusion) {
  const std::vector<double> rad = gc.inclusion_radii(z);
  for (std::size_t i = 0; i < z.size(); ++i) {
    if (!simple[i] || !std::isfinite(rad[i])) continue;
    const std::size_t j = pole_of[i];
    inclusion[j] = rad[i] / std::max(1.0, std::abs(z[i]));
    if (inclusion[j] <= opt.cross_check_tolerance) {
      r.poles[j] = z[i];
      r.polynomial_roots[j] = z[i];
    }
  }
}

}  // namespace

ClosedLoopPoles closed_loop_poles(const ClosedLoop& loop, const PoleOptions& opt) {
  ClosedLoopPoles r;
  const ScaledStateSpace cl = closed_loop_state_space(loop);
  const CheckedEigenvalues ev = eigenvalues_with_bounds(cl.ss.A);
  std::vector<std::size_t> order(ev.values.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) {
    const cplx a = ev.values[x], b = ev.values[y];
    return a.real() != b.real() ? a.real() > b.real() : a.imag() > b.imag();
  });
  // Relative certified accuracy of each pole: its condition-number bound, or (better
  // for repeated poles, whose bound is infinite) the agreement of the eigenvalues with
  // the polished roots of the characteristic polynomial.
  std::vector<double> bound;
  for (std::size_t i : order) {
    const cplx p = ev.values[i] * cl.alpha;
    r.poles.push_back(p);
    bound.push_back(ev.error_bound[i] * cl.alpha / std::max(1.0, std::abs(p)));
  }
  r.polynomial_roots = r.poles;
  std::vector<double> agreement(r.poles.size(), INFINITY), inclusion(r.poles.size(), INFINITY);
  const Polynomial gc = loop.characteristic_polynomial();
  std::vector<Polynomial::RootCluster> clusters;
  try {
    clusters = gc.root_clusters();
  } catch (const NumericalError&) {
    clusters.clear();  // no polynomial roots: the condition bounds alone decide
  }
  std::size_t nroots = 0;
  for (const auto& c : clusters) nroots += static_cast<std::size_t>(c.multiplicity);
  if (nroots == r.poles.size()) {
    // Each root of multiplicity k takes its k nearest unused eigenvalues (highest
    // multiplicity first); the eigenvalues of a k-fold pole scatter by ~eps^(1/k) around
    // it, but their mean does not, so the mean is what is compared.
    std::stable_sort(clusters.begin(), clusters.end(),
                     [](const auto& x, const auto& y) { return x.multiplicity > y.multiplicity; });
    std::vector<bool> used(r.poles.size(), false);
    // The approximations of the inclusion disks: each simple root's polished value, the
    // eigenvalues taken by a repeated one (distinct where the root's values are not).
    std::vector<cplx> approx;
    std::vector<std::size_t> approx_pole;
    std::vector<bool> approx_simple;
    for (const auto& c : clusters) {
      cplx mean(0.0);
      std::vector<std::size_t> taken;
      for (int k = 0; k < c.multiplicity; ++k) {
        std::size_t best = 0;
        double bd = INFINITY;
        for (std::size_t j = 0; j < r.poles.size(); ++j) {
          if (used[j]) continue;
          const double d = std::abs(r.poles[j] - c.value);
          if (d < bd) {
            bd = d;
            best = j;
          }
        }
        used[best] = true;
        taken.push_back(best);
        mean += r.poles[best];
      }
      mean /= static_cast<double>(c.multiplicity);
      const double d = std::abs(mean - c.value) / std::max(1.0, std::abs(c.value));
      for (std::size_t j : taken) {
        approx.push_back(c.multiplicity == 1 ? gc.polished_root(c.value) : r.poles[j]);
        approx_pole.push_back(j);
        approx_simple.push_back(c.multiplicity == 1);
        agreement[j] = d;
        // The polished root where it agrees better than the eigenvalue is certified
        // (a repeated pole is then one value, not a scattered pair).
        if (d <= bound[j] || d <= opt.cross_check_tolerance) r.polynomial_roots[j] = c.value;
      }
    }
    certify_by_inclusion(gc, approx, approx_pole, approx_simple, opt, r, inclusion);
  }
  r.cross_check_discrepancy = 0.0;
  for (std::size_t j = 0; j < r.poles.size(); ++j) {
    const double certified = std::min({bound[j], agreement[j], inclusion[j]});
    r.cross_check_discrepancy = std::max(r.cross_check_discrepancy, certified);
    if (!(certified <= opt.cross_check_tolerance))
      throw NumericalError("closed-loop poles: the pole " + format_value(r.poles[j].real()) + (r.poles[j].imag() < 0 ? " - " : " + ") +
                           format_value(std::abs(r.poles[j].imag())) + "j is not certified to the relative accuracy " +
                           format_value(opt.cross_check_tolerance) + " (eigenvalue condition bound " + format_value(bound[j]) +
                           ", disagreement with the characteristic-polynomial roots " + format_value(agreement[j]) + ")");
  }
  r.spectral_abscissa = -INFINITY;
  r.stable = true;
  for (const cplx& p : r.poles) {
    r.spectral_abscissa = std::max(r.spectral_abscissa, p.real());
    if (!(p.real() < -opt.stability_tolerance * std::max(1.0, std::abs(p)))) r.stable = false;
  }
  return r;
}

std::vector<FrequencyFeature> analysis_features(const ClosedLoop& loop, const std::vector<cplx>& poles) {
  std::vector<FrequencyFeature> f = loop.features();
  for (const cplx& p : poles) {
    const double a = std::abs(p);
    if (!(a > 0) || !std::isfinite(a)) continue;
    const FrequencyFeature natural{a, std::abs(p.imag()) > 0 ? std::abs(p.real()) : 0.0};
    f.push_back(natural);
    // The damped frequency |Im p| only where the pole is lightly damped (there the
    // resonance peak sits); for a well damped pair it is no feature, and for a repeated
    // real pole computed as a pair with a tiny imaginary part it would be a spurious one
    // far below every other.
    if (lightly_damped(natural)) f.push_back({std::abs(p.imag()), std::abs(p.real())});
  }
  return f;
}

namespace {

// |num(j w) / den(j w)| as w -> inf (+inf when num has the higher degree).
double limit_at_infinity(const Polynomial& num, const Polynomial& den) {
  if (num.degree() < den.degree()) return 0.0;
  if (num.degree() > den.degree()) return INFINITY;
  return std::abs(num.leading() / den.leading());
}

}  // namespace

LowFrequencyAsymptote low_frequency_asymptote(const ClosedLoop& loop) {
  // L = (Rd Bd + Rn Bn) Np / (b0 s^m Rd Pa Dp): the lowest non-zero coefficients.
  auto lowest = [](const Polynomial& p, int* power) {
    int k = 0;
    while (k < p.degree() && p[k] == 0.0) ++k;
    *power = k;
    return p[k];
  };
  int a = 0, b = 0, c = 0, d = 0;
  const double num = lowest(loop.controller_numerator(), &a) * lowest(loop.structure().plant_num, &b);
  const double den = lowest(loop.controller_denominator(), &c) * lowest(loop.structure().plant_den, &d);
  if (!(num != 0.0) || !(den != 0.0) || !std::isfinite(num / den))
    throw NumericalError("loop transfer function: no low-frequency asymptote (zero numerator or denominator)");
  return LowFrequencyAsymptote{(c + d) - (a + b), num / den};
}

LoopAnalysis analyse(const ClosedLoop& loop, const GridOptions& grid_options, const PoleOptions& pole_options) {
  LoopAnalysis a;
  a.poles = closed_loop_poles(loop, pole_options);
  // The polished roots: a repeated pole is one real value there, not a scattered pair.
  a.grid = make_grid(analysis_features(loop, a.poles.polynomial_roots), grid_options);
  const Response L = [&loop](double w) { return loop.loop(w); };
  const LowFrequencyAsymptote low = low_frequency_asymptote(loop);
  a.margins = compute_margins(L, sample_adaptive(L, a.grid, grid_options), &low);
  // The limits w -> inf from the leading coefficients: the supremum of |S| is the limit
  // 1 / |1 + L(j inf)| (= 1 for a strictly proper L) when |1 + L| > 1 at every w.
  const Response G = [&loop](double w) { return loop.gdy(w); };
  const Polynomial gdy_num = loop.structure().plant_num * loop.controller_denominator();
  a.gdy_peak = peak_gain(G, sample_adaptive(G, a.grid, grid_options), limit_at_infinity(gdy_num, loop.characteristic_polynomial()));
  const Response S = [&loop](double w) { return loop.sensitivity(w); };
  const Polynomial l_num = loop.controller_numerator() * loop.structure().plant_num;
  const Polynomial l_den = loop.controller_denominator() * loop.structure().plant_den;
  a.sensitivity_peak = peak_gain(S, sample_adaptive(S, a.grid, grid_options), limit_at_infinity(l_den, l_den + l_num));
  // S(j inf) = lim l_den / (l_den + l_num): real, 1 for a strictly proper L. An unstable
  // closed loop has no disk margin (alpha = 0: the nominal loop already fails).
  const Polynomial l_sum = l_den + l_num;
  const double s_inf = l_num.degree() < l_den.degree() ? 1.0 : l_den.leading() / l_sum.leading();
  a.disk_margin = a.poles.stable ? disk_margin(S, a.grid, std::abs(s_inf - 0.5), grid_options) : disk_margin_from_alpha(0.0, 0.0);
  return a;
}

Margins loop_margins(const ClosedLoop& loop, const GridOptions& grid_options) {
  const std::vector<double> grid = make_grid(loop.features(), grid_options);
  const Response L = [&loop](double w) { return loop.loop(w); };
  const LowFrequencyAsymptote low = low_frequency_asymptote(loop);
  return compute_margins(L, sample_adaptive(L, grid, grid_options), &low);
}

}  // namespace rgeso
