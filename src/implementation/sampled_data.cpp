#include "implementation/sampled_data.h"

#include <cmath>

#include "algebra/errors.h"
#include "algebra/linalg.h"

namespace rgeso::implementation {

namespace {

double db(cplx g) { return 20.0 * std::log10(std::abs(g)); }

using Row = Eigen::RowVectorXd;

}  // namespace

StateSpace plant_continuous(const LoopStructure& st, double sample_time) {
  const double tscale = 1.0 / sample_time;
  const Polynomial den = st.plant_den.scaled(tscale);
  StateSpace p;
  for (int j = 0; j < st.q; ++j) {
    const Polynomial num = st.plant_num.shifted_up(j).scaled(tscale);
    if (num.degree() > den.degree())
      throw InvalidArgument("measured_derivatives", "y^(" + std::to_string(j) + ") of the plant is improper");
    const StateSpace cj = controllable_canonical(num, den);
    if (j == 0) {
      p.A = cj.A;
      p.B = cj.B;
      p.C.resize(st.q, cj.C.cols());
      p.D.resize(st.q, 1);
    }
    // y^(j) in physical units: d/dt = T^-1 d/dsigma, and num was built in s = sigma / T.
    p.C.row(j) = cj.C;
    p.D.row(j) = cj.D;
  }
  return p;
}

DiscreteStateSpace plant_zoh(const LoopStructure& st, double sample_time, double fraction) {
  if (!(fraction >= 0 && fraction < 1))
    throw InvalidArgument("implementation.delay_s", "the fraction of a sample must lie in [0, 1), got " + format_value(fraction));
  const StateSpace p = plant_continuous(st, sample_time);
  if (fraction == 0) {
    DiscreteStateSpace d = zoh(p, 1.0);
    d.sample_time = sample_time;
    return d;
  }
  // The held input switches at k T + f T: over [k T, k T + f T) the previous sample's
  // v[k-1], over the rest v[k]. Exact by the two sub-intervals' ZOH (time unit T):
  // x[k+1] = e^{A (1-f)} (e^{A f} x + G_f v[k-1]) + G_{1-f} v[k], G_h = int_0^h e^{A s} ds B,
  // and y[k] = C x[k] + D v[k-1] (at the sampling instant the previous value is still held).
  // The state is augmented by v[k-1].
  const DiscreteStateSpace a = zoh(p, fraction), b = zoh(p, 1.0 - fraction);
  const Eigen::Index n = p.A.rows();
  DiscreteStateSpace d;
  d.sample_time = sample_time;
  d.A = Eigen::MatrixXd::Zero(n + 1, n + 1);
  d.A.topLeftCorner(n, n) = b.A * a.A;
  d.A.topRightCorner(n, 1) = b.A * a.B;
  d.B = Eigen::MatrixXd::Zero(n + 1, 1);
  d.B.topRows(n) = b.B;
  d.B(n, 0) = 1.0;
  d.C = Eigen::MatrixXd::Zero(st.q, n + 1);
  d.C.leftCols(n) = p.C;
  d.C.rightCols(1) = p.D;
  d.D = Eigen::MatrixXd::Zero(st.q, 1);
  return d;
}

std::vector<cplx> controller_response(const DiscreteController& c, cplx z) {
  const int q = c.q;
  const cplx zi = 1.0 / z;
  // The observer's delay line A(z) = sum_j ua_taps[j] z^-j.
  cplx Aua = 0.0, zk = 1.0;
  for (double a : c.ua_taps) {
    Aua += a * zk;
    zk *= zi;
  }
  cplx R = 0.0;
  if (!c.sections.empty()) {
    R = 1.0;
    for (const Section& s : c.sections) R *= (s.b0 + zi * (s.b1 + zi * s.b2)) / (1.0 + zi * (s.a1 + zi * s.a2));
  }
  const bool pred = c.compensation == Compensation::predictor && !c.predictor.empty();
  cplx P = 0.0, zp = 1.0;
  for (double p : c.predictor) {
    P += p * zp;
    zp *= zi;
  }
  cplx F = 0.0, zj = 1.0;
  for (double r : c.reference) {
    F += r * zj;
    zj *= zi;
  }
  // The control law's inputs: none u_a = A u, rho; predictor u, (1 + P (R - 1)) eta.
  const cplx Rin = pred ? 1.0 + P * (R - 1.0) : R, Hin = pred ? cplx(1.0) : Aua;
  const Eigen::MatrixXcd Gm = c.core.transfer_matrix(z);  // one LU for every path of the core
  auto G = [&](int out, int in) { return Gm(out, in); };
  const cplx Gua_u = G(0, q), Grho_u = G(0, q + 1), Gua_e = G(1, q), Grho_e = G(1, q + 1);
  // [1 - Grho_e R, -Gua_e A; -Grho_u Rin, 1 - Gua_u Hin] [eta; u] = [e_in; u_in].
  const cplx m11 = 1.0 - Grho_e * R, m12 = -Gua_e * Aua, m21 = -Grho_u * Rin, m22 = 1.0 - Gua_u * Hin;
  const cplx det = m11 * m22 - m12 * m21;
  auto solve_u = [&](cplx e_in, cplx u_in) { return (m11 * u_in - m21 * e_in) / det; };
  std::vector<cplx> out(static_cast<std::size_t>(q + 1));
  out[0] = solve_u(0.0, F);
  for (int j = 0; j < q; ++j) out[static_cast<std::size_t>(1 + j)] = solve_u(G(1, j), G(0, j));
  return out;
}

SampledLoop sampled_loop(const DiscreteController& c, const LoopStructure& st) {
  SampledLoop s;
  s.controller = &c;
  s.plant = plant_zoh(st, c.sample_time, c.delay_fraction);
  return s;
}

cplx SampledLoop::loop(double w) const {
  const cplx z = std::polar(1.0, w * controller->sample_time);
  const std::vector<cplx> C = controller_response(*controller, z);
  const Eigen::MatrixXcd P = plant.transfer_matrix(z);
  cplx L = 0.0;
  for (int j = 0; j < controller->q; ++j) L += C[static_cast<std::size_t>(1 + j)] * P(j, 0);
  return -L * std::pow(z, -controller->delay_samples);
}

cplx SampledLoop::sensitivity(double w) const { return 1.0 / (1.0 + loop(w)); }

cplx SampledLoop::gdy(double w) const {
  const cplx z = std::polar(1.0, w * controller->sample_time);
  return plant.transfer(z, 0, 0) * sensitivity(w);
}

Eigen::MatrixXd SampledLoop::closed_loop_matrix() const {
  const DiscreteStateSpace& k = controller->assembled;
  const int q = controller->q, K = controller->delay_samples;
  const Eigen::Index nx = k.A.rows(), np = plant.A.rows(), n = nx + np + K;
  const Eigen::MatrixXd Ky = k.D.rightCols(q);  // 1 x q
  // u = k.C X + Ky (Cp xp + Dp u_p), u_p = u[k-K] (K > 0) or u.
  Row u = Row::Zero(n);
  u.head(nx) = k.C;
  u.segment(nx, np) = Ky * plant.C;
  const double kd = (Ky * plant.D)(0, 0);
  Row up = Row::Zero(n);
  if (K > 0) {
    u(nx + np + K - 1) += kd;
    up(nx + np + K - 1) = 1.0;
  } else {
    if (!(std::abs(1.0 - kd) > 1e-12)) throw NumericalError("sampled-data loop without delay is singular (1 - K_y D_p = 0)");
    u /= (1.0 - kd);
    up = u;
  }
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n, n);
  // ym = Cp xp + Dp up
  Eigen::MatrixXd ym = Eigen::MatrixXd::Zero(q, n);
  ym.middleCols(nx, np) = plant.C;
  ym += plant.D * up;
  M.topRows(nx) = k.B.rightCols(q) * ym;
  M.topLeftCorner(nx, nx) += k.A;
  M.middleRows(nx, np) = plant.B * up;
  M.block(nx, nx, np, np) += plant.A;
  for (int j = 0; j < K; ++j) {
    if (j == 0) M.row(nx + np) = u;
    else M(nx + np + j, nx + np + j - 1) = 1.0;
  }
  return M;
}

SampledPoles sampled_poles(const SampledLoop& loop) {
  const double T = loop.controller->sample_time;
  const Eigen::MatrixXd M = loop.closed_loop_matrix();
  // Eigenvalues of the delta-operator matrix (M - I) / T, z = 1 + T lambda: the poles
  // crowd z = 1 when |p| T is small, and the observer's repeated pole (s + w_o)^(n_o+m)
  // is a Jordan block whose computed eigenvalues spread like eps^(1/k) of the matrix's
  // scale; in delta form that scale is |p|, not 1.
  const Eigen::MatrixXd Md = (M - Eigen::MatrixXd::Identity(M.rows(), M.cols())) / T;
  SampledPoles r;
  ClosedLoopPoles& p = r.s;
  p.spectral_abscissa = -HUGE_VAL;
  bool stable = true;
  for (const cplx& lambda : eigenvalues_balanced(Md)) {
    const cplx z = 1.0 + T * lambda;
    r.z.push_back(z);
    // |z|^2 = 1 + x, x = T (2 Re lambda + T |lambda|^2), without forming 1 + ...
    const double x = T * (2.0 * lambda.real() + T * std::norm(lambda));
    if (x <= -1.0) continue;  // z = 0 (a delay): no equivalent s
    const cplx s(0.5 * std::log1p(x) / T, std::atan2(T * lambda.imag(), 1.0 + T * lambda.real()) / T);
    p.poles.push_back(s);
    p.spectral_abscissa = std::max(p.spectral_abscissa, s.real());
    if (!(s.real() < -PoleOptions{}.stability_tolerance * std::max(1.0, std::abs(s)))) stable = false;
  }
  p.polynomial_roots = p.poles;
  r.spectral_radius = std::exp(std::max(p.spectral_abscissa, -700.0) * T);
  if (p.spectral_abscissa == -HUGE_VAL) r.spectral_radius = 0.0;
  p.stable = stable;
  return r;
}

SampledAnalysis analyse_sampled(const ClosedLoop& loop, const LoopAnalysis& continuous, const DiscreteController& c,
                                const Spec* spec, const std::vector<double>& design_frequencies, const GridOptions& grid_options) {
  const double T = c.sample_time;
  const SampledLoop sl = sampled_loop(c, loop.structure());
  SampledAnalysis r;
  SampledPoles sp = sampled_poles(sl);
  std::vector<FrequencyFeature> features = analysis_features(loop, continuous.poles.poles);
  for (const cplx& s : sp.s.poles)
    if (std::abs(s) > 0) features.push_back({std::abs(s), std::abs(s.real())});
  r.poles = std::move(sp.z);
  r.spectral_radius = sp.spectral_radius;
  r.stable = sp.s.stable;
  r.analysis.poles = std::move(sp.s);
  LoopAnalysis& a = r.analysis;
  a.grid = discrete_grid(features, T, grid_options);
  const Response L = [&sl](double w) { return sl.loop(w); };
  const Response Gd = [&sl](double w) { return sl.gdy(w); };
  const Response S = [&sl](double w) { return sl.sensitivity(w); };
  // No low-frequency extension: at w T -> 0 the discrete responses lose the digits of
  // z - 1 (and the coefficients place the integrators at z = 1 only to rounding), so the
  // grid starts where the continuous one does (its features two decades down), where
  // the sampled loop equals the continuous one to O(w T) and the continuous analysis
  // has already shown the loop in its low-frequency regime.
  a.margins = compute_margins(L, sample_adaptive(L, a.grid, grid_options));
  a.gdy_peak = peak_gain(Gd, sample_adaptive(Gd, a.grid, grid_options));
  a.sensitivity_peak = peak_gain(S, sample_adaptive(S, a.grid, grid_options));
  // The responses are periodic in w: past pi / T nothing new, so the "limit" is the
  // value at the Nyquist frequency; no margin for an unstable loop (as analyse does).
  a.disk_margin = r.stable ? disk_margin(S, a.grid, std::abs(sl.sensitivity(M_PI / T) - 0.5), grid_options)
                           : disk_margin_from_alpha(0.0, 0.0);
  if (spec) {
    r.constraints = evaluate_constraints(loop, a, *spec, design_frequencies);
    for (ConstraintValue& cv : r.constraints)
      if (cv.kind == ConstraintKind::attenuation || cv.kind == ConstraintKind::band_low ||
          cv.kind == ConstraintKind::band_high)
        cv = constraint_bound(cv.kind, cv.index, cv.frequency, db(sl.gdy(cv.frequency)), cv.limit, true);
  }
  return r;
}

}  // namespace rgeso::implementation
