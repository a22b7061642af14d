#include "lti/discrete.h"

#include <algorithm>
#include <cmath>
#include <unsupported/Eigen/MatrixFunctions>

#include "algebra/errors.h"

namespace rgeso {

namespace {

constexpr double kPi = 3.14159265358979323846;

void require_sample_time(double sample_time) {
  if (!(std::isfinite(sample_time) && sample_time > 0.0))
    throw InvalidArgument("sample_time", "must be finite and > 0, got " + format_value(sample_time));
}

void require_proper(const Polynomial& num, const Polynomial& den) {
  if (den.degree() < 0) throw InvalidArgument("den", "zero denominator");
  if (num.degree() > den.degree()) throw InvalidArgument("num", "improper transfer function");
}

// x^n p(1/x): the coefficients of p in reverse order (n = deg p).
Polynomial reversed(const Polynomial& p) {
  std::vector<double> c = p.coefficients();
  c.resize(static_cast<std::size_t>(std::max(p.degree(), 0) + 1));
  return Polynomial(std::vector<double>(c.rbegin(), c.rend()));
}

// (1 - x)^a (1 + x)^b.
Polynomial bilinear_factor(int a, int b) {
  Polynomial f = Polynomial::constant(1.0);
  const Polynomial minus({1.0, -1.0}), plus({1.0, 1.0});
  for (int k = 0; k < a; ++k) f = f * minus;
  for (int k = 0; k < b; ++k) f = f * plus;
  return f;
}

}  // namespace

cplx DiscreteStateSpace::transfer(cplx z, int input, int output) const {
  const Eigen::Index n = A.rows();
  if (n == 0) return D(output, input);
  Eigen::MatrixXcd M = z * Eigen::MatrixXcd::Identity(n, n) - A.cast<cplx>();
  Eigen::VectorXcd x = M.partialPivLu().solve(B.col(input).cast<cplx>());
  return (C.row(output).cast<cplx>() * x)(0) + D(output, input);
}

Eigen::MatrixXcd DiscreteStateSpace::transfer_matrix(cplx z) const {
  const Eigen::Index n = A.rows();
  if (n == 0) return D.cast<cplx>();
  Eigen::MatrixXcd M = z * Eigen::MatrixXcd::Identity(n, n) - A.cast<cplx>();
  return C.cast<cplx>() * M.partialPivLu().solve(B.cast<cplx>()) + D.cast<cplx>();
}

cplx DiscreteStateSpace::frequency_response(double w, int input, int output) const {
  return transfer(std::polar(1.0, w * sample_time), input, output);
}

cplx DiscreteTransferFunction::at_z(cplx z) const {
  const cplx x = 1.0 / z;
  return num(x) / den(x);
}

cplx DiscreteTransferFunction::frequency_response(double w) const {
  return at_z(std::polar(1.0, w * sample_time));
}

Eigen::MatrixXd matrix_exponential(const Eigen::MatrixXd& M) {
  if (!M.allFinite()) throw NumericalError("matrix exponential: matrix has non-finite entries");
  Eigen::MatrixXd E = M.exp();
  if (!E.allFinite()) throw NumericalError("matrix exponential overflowed (||M|| = " + format_value(M.norm()) + ")");
  return E;
}

DiscreteStateSpace zoh(const StateSpace& sys, double sample_time) {
  require_sample_time(sample_time);
  const Eigen::Index n = sys.A.rows(), m = sys.B.cols();
  Eigen::MatrixXd aug = Eigen::MatrixXd::Zero(n + m, n + m);
  aug.topLeftCorner(n, n) = sys.A * sample_time;
  aug.topRightCorner(n, m) = sys.B * sample_time;
  const Eigen::MatrixXd E = matrix_exponential(aug);
  DiscreteStateSpace d;
  d.A = E.topLeftCorner(n, n);
  d.B = E.topRightCorner(n, m);
  d.C = sys.C;
  d.D = sys.D;
  d.sample_time = sample_time;
  return d;
}

DiscreteTransferFunction zoh(const Polynomial& num, const Polynomial& den, double sample_time) {
  require_sample_time(sample_time);
  require_proper(num, den);
  const int n = den.degree();
  DiscreteTransferFunction out;
  out.sample_time = sample_time;
  if (n == 0) {
    out.num = Polynomial::constant(num[0] / den[0]);
    out.den = Polynomial::constant(1.0);
    return out;
  }
  // In the time unit T (s = sigma / T) the realisation is well scaled and the hold is
  // over one unit: the ZOH of G at T equals the ZOH of G(sigma / T) at 1.
  const Polynomial num_t = num.scaled(1.0 / sample_time), den_t = den.scaled(1.0 / sample_time);
  DiscreteStateSpace ss = zoh(controllable_canonical(num_t, den_t), 1.0);
  std::vector<cplx> poles;
  for (const cplx& p : den_t.roots()) poles.push_back(std::exp(p));
  out.den = reversed(Polynomial::from_roots(poles));  // prod (1 - e^{p} x), x = z^-1
  // N(x) = G_d(z) den_d(x) has degree <= n in x; sample it at M = n + 1 points
  // z_m = exp(j (2 pi m + 1/2) / M) and invert the (offset) discrete Fourier transform.
  const int M = n + 1;
  std::vector<cplx> values(static_cast<std::size_t>(M));
  for (int m = 0; m < M; ++m) {
    const double theta = (2.0 * kPi * m + 0.5) / M;
    const cplx z = std::polar(1.0, theta);
    values[static_cast<std::size_t>(m)] = ss.transfer(z) * out.den(1.0 / z);
  }
  std::vector<double> c(static_cast<std::size_t>(M));
  for (int k = 0; k < M; ++k) {
    cplx acc = 0.0;
    for (int m = 0; m < M; ++m) acc += values[static_cast<std::size_t>(m)] * std::polar(1.0, k * (2.0 * kPi * m + 0.5) / M);
    c[static_cast<std::size_t>(k)] = acc.real() / M;
  }
  out.num = Polynomial(c);
  if (!std::isfinite(out.num[0]) || out.num.coefficients().empty())
    throw NumericalError("zero-order hold: numerator is not finite");
  for (double v : out.num.coefficients())
    if (!std::isfinite(v)) throw NumericalError("zero-order hold: numerator is not finite");
  return out;
}

double tustin_constant(double sample_time, double prewarp_frequency) {
  require_sample_time(sample_time);
  if (!(std::isfinite(prewarp_frequency) && prewarp_frequency >= 0.0 && prewarp_frequency * sample_time < kPi))
    throw InvalidArgument("prewarp_frequency", "must be in [0, pi / T) = [0, " + format_value(kPi / sample_time) +
                                                   "), got " + format_value(prewarp_frequency));
  if (prewarp_frequency == 0.0) return 2.0 / sample_time;
  return prewarp_frequency / std::tan(0.5 * prewarp_frequency * sample_time);
}

DiscreteTransferFunction tustin(const Polynomial& num, const Polynomial& den, double sample_time,
                                double prewarp_frequency) {
  require_proper(num, den);
  const double c = tustin_constant(sample_time, prewarp_frequency);
  const int n = den.degree();
  // p(c (1 - x) / (1 + x)) (1 + x)^n = sum_k p_k c^k (1 - x)^k (1 + x)^(n - k).
  auto map = [&](const Polynomial& p) {
    Polynomial r;
    double ck = 1.0;
    for (int k = 0; k <= n; ++k, ck *= c)
      if (p[k] != 0.0) r += bilinear_factor(k, n - k) * (p[k] * ck);
    return r;
  };
  DiscreteTransferFunction out;
  out.sample_time = sample_time;
  out.num = map(num);
  out.den = map(den);
  const double d0 = out.den[0];
  if (d0 == 0.0 || !std::isfinite(d0))
    throw NumericalError("Tustin map: a pole at s = -c maps to z = infinity (c = " + format_value(c) + ")");
  out.num = out.num * (1.0 / d0);
  out.den = out.den * (1.0 / d0);
  return out;
}

std::vector<cplx> z_roots(const Polynomial& p) {
  if (p.degree() <= 0) return {};
  return reversed(p).roots();  // z^n p(1/z): p(0) = 0 lowers its degree (a root at z = inf)
}

DiscreteStateSpace realisation(const DiscreteTransferFunction& g) {
  const double d0 = g.den[0];
  if (d0 == 0.0 || !std::isfinite(d0)) throw InvalidArgument("den", "den[0] must be finite and non-zero");
  const int m = std::max(std::max(g.num.degree(), g.den.degree()), 0);
  // z^m num(1/z) / z^m den(1/z) = (n_0 z^m + ... + n_m) / (z^m + a_1 z^(m-1) + ... + a_m).
  std::vector<double> a(static_cast<std::size_t>(m) + 1), n(static_cast<std::size_t>(m) + 1);
  for (int k = 0; k <= m; ++k) {
    a[static_cast<std::size_t>(k)] = g.den[k] / d0;
    n[static_cast<std::size_t>(k)] = g.num[k] / d0;
  }
  DiscreteStateSpace s;
  s.sample_time = g.sample_time;
  s.A = Eigen::MatrixXd::Zero(m, m);
  s.B = Eigen::MatrixXd::Zero(m, 1);
  s.C = Eigen::MatrixXd::Zero(1, m);
  s.D = Eigen::MatrixXd::Constant(1, 1, n[0]);
  if (m == 0) return s;
  // State x_i = z^(i - m) v with v = u / den(z): x_i+1 = x_(i+1) for i < m, and the last
  // row carries -a_m .. -a_1; y = sum (n_k - n_0 a_k) x_(m + 1 - k) + n_0 u.
  for (int i = 0; i + 1 < m; ++i) s.A(i, i + 1) = 1.0;
  for (int k = 1; k <= m; ++k) {
    s.A(m - 1, m - k) = -a[static_cast<std::size_t>(k)];
    s.C(0, m - k) = n[static_cast<std::size_t>(k)] - n[0] * a[static_cast<std::size_t>(k)];
  }
  s.B(m - 1, 0) = 1.0;
  return s;
}

DiscreteStateSpace tustin(const StateSpace& sys, double sample_time, double prewarp_frequency) {
  const double c = tustin_constant(sample_time, prewarp_frequency);
  const Eigen::Index n = sys.A.rows();
  DiscreteStateSpace d;
  d.sample_time = sample_time;
  if (n == 0) {
    d.A = sys.A;
    d.B = sys.B;
    d.C = sys.C;
    d.D = sys.D;
    return d;
  }
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(n, n);
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(I - sys.A / c);
  const double rcond = lu.rcond();
  if (!(rcond > 1e-14))
    throw NumericalError("Tustin map: I - A / c is singular (a pole at s = c = " + format_value(c) + ")");
  const Eigen::MatrixXd M = lu.inverse();
  d.A = M * (I + sys.A / c);
  d.B = (2.0 / c) * M * sys.B;
  d.C = sys.C * M;
  d.D = sys.D + sys.C * M * sys.B / c;
  return d;
}

std::vector<double> discrete_grid(const std::vector<FrequencyFeature>& features, double sample_time,
                                  const GridOptions& opt) {
  require_sample_time(sample_time);
  const double nyquist = kPi / sample_time;
  std::vector<FrequencyFeature> below;
  for (const auto& f : features)
    if (f.omega > 0.0 && f.omega < nyquist) below.push_back(f);
  below.push_back({nyquist, 0.0});
  std::vector<double> grid;
  for (double w : make_grid(below, opt))
    if (w < nyquist * (1.0 - kGridMergeTolerance)) grid.push_back(w);
  grid.push_back(nyquist);
  return grid;
}

}  // namespace rgeso
