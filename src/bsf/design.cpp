#include "bsf/design.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "algebra/errors.h"

namespace rgeso::bsf {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kEps = std::numeric_limits<double>::epsilon();
// Roots closer than this (relative to max(1, |root|)) count as one common root of two
// factors of (18): the Sylvester matrix is then singular.
constexpr double kCommonRootTolerance = 1e-6;
// A Sylvester system whose pivoted-QR reciprocal condition is below this is singular to
// working precision.
constexpr double kSingular = 1e3 * kEps;
// The Bezout identity must hold to this normwise backward error after refinement.
constexpr double kResidualLimit = 1e-10;

int deg(const Polynomial& p) { return std::max(p.degree(), 0); }

std::optional<cplx> common_root(const Polynomial& p, const Polynomial& q) {
  if (p.degree() <= 0 || q.degree() <= 0) return std::nullopt;
  const std::vector<cplx> rp = p.roots(), rq = q.roots();
  for (const cplx& a : rp)
    for (const cplx& b : rq)
      if (std::abs(a - b) <= kCommonRootTolerance * std::max(1.0, std::abs(a))) return a;
  return std::nullopt;
}

// "z = 0.5 + 0.2j" (a root given in x = z^-1).
std::string z_text(cplx x) {
  const cplx z = 1.0 / x;
  std::string s = "z = " + format_value(z.real());
  if (z.imag() != 0.0) s += (z.imag() < 0 ? " - " : " + ") + format_value(std::abs(z.imag())) + "j";
  return s;
}

// Two factors of (18) whose coprimality the design needs, and the key that answers for it.
struct FactorPair {
  const Polynomial* p;
  const Polynomial* q;
  const char* field;
  const char* what;
};

// After a Sylvester matrix singular to working precision: InvalidArgument naming the pair
// of factors with the closest roots (relative distance), which the tolerance of
// require_coprime let through (the roots of a plant sampled far faster than its slowest
// dynamics all crowd at z = 1).
[[noreturn]] void throw_nearly_common_root(const std::vector<FactorPair>& pairs, const SingularSylvester& e,
                                           double sample_time) {
  double best = INFINITY;
  const FactorPair* where = &pairs.front();
  cplx a_best(0.0), b_best(0.0);
  for (const FactorPair& f : pairs) {
    if (f.p->degree() <= 0 || f.q->degree() <= 0) continue;
    for (const cplx& a : f.p->roots())
      for (const cplx& b : f.q->roots()) {
        const double d = std::abs(a - b) / std::max(1.0, std::abs(a));
        if (d < best) {
          best = d;
          where = &f;
          a_best = a;
          b_best = b;
        }
      }
  }
  std::string rule = std::string(e.what()) + ": ";
  if (std::isfinite(best))
    rule += std::string("the closest roots are those of ") + where->what + ", " + z_text(a_best) + " and " +
            z_text(b_best) + " (relative distance " + format_value(best) + ")";
  else
    rule += "the factors of (18) are nearly dependent";
  rule += "; at f_s = " + format_value(1.0 / sample_time) +
          " Hz the design cannot separate them: a lower bsf.sampling_frequency_hz, or a plant without the near "
          "pole-zero pair";
  throw InvalidArgument(where->field, rule);
}

void require_coprime(const Polynomial& p, const Polynomial& q, const std::string& field, const std::string& what) {
  if (const auto r = common_root(p, q))
    throw InvalidArgument(field, what + " share the root " + z_text(*r) +
                                     ": (18) needs A H_S1 S_BSF and z^-d B H_R1 coprime (its Sylvester matrix is "
                                     "singular otherwise)");
}

}  // namespace

void BsfOptions::validate(double sample_time) const {
  check_fields(*this, "bsf");
  if (frequencies.empty()) throw InvalidArgument("bsf.frequencies", "the bsf design needs at least one disturbance");
  if (attenuation_db.size() != frequencies.size())
    throw InvalidArgument("bsf.attenuation_db", "needs one value per disturbance (" + std::to_string(frequencies.size()) +
                                                    "), got " + std::to_string(attenuation_db.size()));
  if (hs1[0] != 1.0) throw InvalidArgument("bsf.hs1.0", "must be 1 (S monic), got " + format_value(hs1[0]));
  if (Polynomial(hr1).is_zero()) throw InvalidArgument("bsf.hr1", "must not be the zero polynomial");
  if (!(sample_time > 0.0 && std::isfinite(sample_time)))
    throw InvalidArgument("bsf.sampling_frequency_hz", "must be > 0 (the plant is continuous)");
  const double nyquist = kPi / sample_time;
  const std::vector<double>& top = highest.empty() ? frequencies : highest;
  for (std::size_t i = 0; i < top.size(); ++i)
    if (!(nyquist > top[i]))
      throw InvalidArgument("bsf.sampling_frequency_hz",
                            "its Nyquist frequency pi f_s = " + format_value(nyquist) +
                                " rad/s must exceed every disturbance's max (disturbance " + std::to_string(i) + ": " +
                                format_value(top[i]) + " rad/s), got f_s = " + format_value(1.0 / sample_time) + " Hz");
}

DiscretePlant discrete_plant(const Polynomial& a, const Polynomial& b, int d, double sample_time) {
  if (a.is_zero() || a[0] != 1.0) throw InvalidArgument("plant.a", "a[0] must be 1 (A monic), got " + format_value(a[0]));
  if (b[0] != 0.0) throw InvalidArgument("plant.b", "b[0] must be 0 (B = b_1 z^-1 + ...), got " + format_value(b[0]));
  if (b.is_zero()) throw InvalidArgument("plant.b", "must not be the zero polynomial");
  if (d < 0) throw InvalidArgument("plant.d", "must be >= 0, got " + std::to_string(d));
  if (!(sample_time > 0.0 && std::isfinite(sample_time)))
    throw InvalidArgument("plant.sampling_frequency_hz", "must be finite and > 0");
  DiscretePlant p;
  p.a = a;
  p.b = b;
  p.d = d;
  p.sample_time = sample_time;
  return p;
}

DiscretePlant discretise(const Polynomial& num, const Polynomial& den, double sample_time, int delay) {
  if (num.degree() >= den.degree())
    throw InvalidArgument("plant.num", "the bsf design needs a strictly proper plant (B(0) = 0), got deg num = " +
                                           std::to_string(num.degree()) + " >= deg den = " +
                                           std::to_string(den.degree()));
  const DiscreteTransferFunction g = zoh(num, den, sample_time);
  std::vector<double> b = g.num.coefficients();
  b[0] = 0.0;  // a strictly proper plant has no direct term: the computed one is rounding
  return discrete_plant(g.den, Polynomial(b), delay, sample_time);
}

BandStopFilter band_stop_filter(double omega, double attenuation_db, double zeta_d, double sample_time) {
  BandStopFilter f;
  f.omega = omega;
  f.attenuation_db = attenuation_db;
  f.zeta_d = zeta_d;
  f.zeta_n = zeta_d * std::pow(10.0, -attenuation_db / 20.0);  // (12)
  f.sample_time = sample_time;
  const Polynomial num({omega * omega, 2.0 * f.zeta_n * omega, 1.0});  // (11), ascending powers of s
  const Polynomial den({omega * omega, 2.0 * f.zeta_d * omega, 1.0});
  const DiscreteTransferFunction g = tustin(num, den, sample_time, omega);
  f.num = g.num;  // den[0] = 1: P_BSF_i monic, (10)
  f.den = g.den;
  return f;
}

namespace {
// (1 + x)^2 (s^2 + 2 zeta w_i s + w_i^2) / D(c) at x = e^{-j w T} (BandStopFilter::num_at).
cplx bsf_factor(const BandStopFilter& f, double zeta, double w) {
  const double T = f.sample_time, h = 0.5 * w * T, hi = 0.5 * f.omega * T;
  const double c = f.omega / std::tan(hi), si = std::sin(hi);
  const double re = f.omega * f.omega * std::sin(0.5 * (f.omega - w) * T) * std::sin(hi + h) / (si * si);
  const double im = 2.0 * zeta * f.omega * c * std::sin(h) * std::cos(h);
  const double d0 = c * c + 2.0 * f.zeta_d * f.omega * c + f.omega * f.omega;  // normalises P_BSF_i(0) = 1
  return std::polar(4.0 / d0, -2.0 * h) * cplx(re, im);
}
}  // namespace

cplx BandStopFilter::num_at(double w) const { return bsf_factor(*this, zeta_n, w); }
cplx BandStopFilter::den_at(double w) const { return bsf_factor(*this, zeta_d, w); }

std::vector<BandStopFilter> band_stop_filters(const BsfOptions& o, double sample_time) {
  std::vector<BandStopFilter> out;
  for (std::size_t i = 0; i < o.frequencies.size(); ++i)
    out.push_back(band_stop_filter(o.frequencies[i], o.attenuation_db[i], o.zeta_d, sample_time));
  return out;
}

Polynomial filter_numerator(const std::vector<BandStopFilter>& f) {
  std::vector<Polynomial> p;
  p.reserve(f.size());
  for (const auto& x : f) p.push_back(x.num);
  return p.empty() ? Polynomial::constant(1.0) : product(p);
}

Polynomial filter_denominator(const std::vector<BandStopFilter>& f) {
  std::vector<Polynomial> p;
  p.reserve(f.size());
  for (const auto& x : f) p.push_back(x.den);
  return p.empty() ? Polynomial::constant(1.0) : product(p);
}

BezoutSolution solve_bezout(const Polynomial& X, const Polynomial& Y, const Polynomial& P) {
  const int nx = deg(X), ny = deg(Y), N = nx + ny;
  if (X.is_zero() || Y.is_zero() || N == 0) throw NumericalError("Bezout equation: a zero or constant pair of factors");
  if (P.degree() > N - 1)
    throw NumericalError("Bezout equation: deg P = " + std::to_string(P.degree()) + " exceeds deg X + deg Y - 1 = " +
                         std::to_string(N - 1) + " (no minimal solution)");
  // Columns 0..ny-1: z^-j X (unknown U_j); columns ny..N-1: z^-j Y (unknown V_j).
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(N, N);
  for (int j = 0; j < ny; ++j)
    for (int k = 0; k <= nx; ++k) M(j + k, j) = X[k];
  for (int j = 0; j < nx; ++j)
    for (int k = 0; k <= ny; ++k) M(j + k, ny + j) = Y[k];
  Eigen::VectorXd p = Eigen::VectorXd::Zero(N);
  for (int k = 0; k <= P.degree(); ++k) p(k) = P[k];
  // Column equilibration (|X| and |Y| may differ by orders of magnitude: a fast-sampled
  // B is ~T^2 small), then column-pivoted Householder QR.
  Eigen::VectorXd scale(N);
  for (int j = 0; j < N; ++j) scale(j) = 1.0 / M.col(j).norm();
  const Eigen::MatrixXd Ms = M * scale.asDiagonal();
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(Ms);
  const Eigen::MatrixXd& R = qr.matrixR();
  const double rmax = std::abs(R(0, 0)), rmin = std::abs(R(N - 1, N - 1));
  BezoutSolution s;
  s.dimension = N;
  s.reciprocal_condition = rmax > 0.0 ? rmin / rmax : 0.0;
  if (!(s.reciprocal_condition > kSingular))
    throw SingularSylvester("Bezout equation: the Sylvester matrix (" + std::to_string(N) + " x " + std::to_string(N) +
                         ") is singular to working precision (reciprocal condition " +
                         format_value(s.reciprocal_condition) + "): the two factors have a (nearly) common root");
  Eigen::VectorXd w = qr.solve(p);
  // One step of iterative refinement with the residual accumulated in long double.
  auto residual = [&](const Eigen::VectorXd& ws) {
    Eigen::VectorXd r(N);
    for (int i = 0; i < N; ++i) {
      long double acc = p(i);
      for (int j = 0; j < N; ++j) acc -= static_cast<long double>(Ms(i, j)) * ws(j);
      r(i) = static_cast<double>(acc);
    }
    return r;
  };
  w += qr.solve(residual(w));
  const Eigen::VectorXd x = scale.asDiagonal() * w;
  s.u = Polynomial(std::vector<double>(x.data(), x.data() + ny));
  s.v = Polynomial(std::vector<double>(x.data() + ny, x.data() + N));
  // The identity itself, on the polynomial coefficients (normwise backward error).
  const Polynomial e = X * s.u + Y * s.v - P;
  double res = 0.0;
  for (double c : e.coefficients()) res = std::max(res, std::abs(c));
  const double denom =
      M.cwiseAbs().rowwise().sum().maxCoeff() * x.lpNorm<Eigen::Infinity>() + p.lpNorm<Eigen::Infinity>();
  s.relative_residual = denom > 0.0 ? res / denom : res;
  if (!(s.relative_residual <= kResidualLimit))
    throw NumericalError("Bezout equation: relative residual " + format_value(s.relative_residual) +
                         " after refinement (reciprocal condition " + format_value(s.reciprocal_condition) + ")");
  return s;
}

Polynomial central_poles(const DiscretePlant& plant, const ExtraPoles& extra) {
  Polynomial p0 = plant.a;
  const Polynomial pole({1.0, -extra.radius});
  for (int k = 0; k < extra.count; ++k) p0 = p0 * pole;
  return p0;
}

CentralController central_controller(const DiscretePlant& plant, const Polynomial& hr1, const Polynomial& hs1,
                                     const Polynomial& p0) {
  CentralController c;
  c.hr1 = hr1;
  c.hs1 = hs1;
  c.p0 = p0;
  // (22): A H_S1 S'' + z^-d B H_R1 R'' = P_0.
  c.bezout = solve_bezout(plant.a * hs1, plant.delayed_b() * hr1, p0);
  c.s0 = hs1 * c.bezout.u;
  c.r0 = hr1 * c.bezout.v;
  return c;
}

int bezout_size_direct(const DiscretePlant& plant, const CentralController& c, int n) {
  return plant.na() + plant.nb() + plant.d + deg(c.hs1) + deg(c.hr1) + 2 * n - 1;  // (19)
}

int bezout_size_yk(const DiscretePlant& plant, const CentralController& c, int n) {
  return plant.nb() + plant.d + deg(c.hr1) + 2 * n - 1;  // (28)
}

RstController direct_design(const DiscretePlant& plant, const CentralController& c, const std::vector<BandStopFilter>& f) {
  const Polynomial s_bsf = filter_numerator(f), p_bsf = filter_denominator(f);
  RstController k;
  // (18): A H_S1 S_BSF S' + z^-d B H_R1 R' = P_0 P_BSF.
  k.bezout = solve_bezout(plant.a * c.hs1 * s_bsf, plant.delayed_b() * c.hr1, c.p0 * p_bsf);
  k.s_prime = k.bezout.u;
  k.r_prime = k.bezout.v;
  k.s = c.hs1 * s_bsf * k.s_prime;
  k.r = c.hr1 * k.r_prime;
  k.paper_size = bezout_size_direct(plant, c, static_cast<int>(f.size()));
  return k;
}

RstController yk_design(const DiscretePlant& plant, const CentralController& c, const std::vector<BandStopFilter>& f) {
  const Polynomial s_bsf = filter_numerator(f), p_bsf = filter_denominator(f);
  const Polynomial s2 = c.bezout.u;  // S'' of (21)
  const Polynomial bhr = plant.delayed_b() * c.hr1;
  RstController k;
  // (27): S'' P_BSF = S_BSF S' + z^-d B H_R1 Q.
  k.bezout = solve_bezout(s_bsf, bhr, s2 * p_bsf);
  k.q = k.bezout.v;
  k.s_prime = k.bezout.u;
  k.r_prime = c.bezout.v * p_bsf + plant.a * c.hs1 * k.q;  // R / H_R1 by (23)
  const Polynomial fixed = c.hr1 * c.hs1 * k.q;
  k.r = c.r0 * p_bsf + plant.a * fixed;            // (23)
  k.s = c.s0 * p_bsf - plant.delayed_b() * fixed;  // (24)
  k.paper_size = bezout_size_yk(plant, c, static_cast<int>(f.size()));
  return k;
}

double max_coefficient_difference(const Polynomial& x, const Polynomial& y) {
  const int n = std::max(deg(x), deg(y));
  double m = 0.0;
  for (int k = 0; k <= n; ++k) m = std::max(m, std::abs(x[k] - y[k]));
  return m;
}

Design design(const DiscretePlant& plant, const BsfOptions& o) {
  o.validate(plant.sample_time);
  const Polynomial hr1(o.hr1), hs1(o.hs1);
  for (const cplx& z : z_roots(plant.a))
    if (!(std::abs(z) < 1.0 - 1e-12))
      throw InvalidArgument("plant.a", "has a pole at |z| = " + format_value(std::abs(z)) +
                                           " >= 1: P_0 = A (1 - radius z^-1)^count keeps every plant pole as a "
                                           "closed-loop pole, so the design needs a stable plant");
  const int max_count = plant.nb() + plant.d + deg(hs1) + deg(hr1) - 1;
  if (o.extra_poles.count > max_count)
    throw InvalidArgument("bsf.extra_poles.count",
                          "must be <= nB + d + nHS1 + nHR1 - 1 = " + std::to_string(max_count) +
                              " for (22) to have its unique minimal solution, got " + std::to_string(o.extra_poles.count));
  Design d;
  d.plant = plant;
  d.extra = o.extra_poles;
  d.filters = band_stop_filters(o, plant.sample_time);
  d.s_bsf = filter_numerator(d.filters);
  d.p_bsf = filter_denominator(d.filters);
  // The pairs of factors of (18) that must be coprime.
  require_coprime(plant.a, plant.b, "plant.b", "A and B (a non-minimal plant)");
  require_coprime(plant.a, hr1, "bsf.hr1", "H_R1 and the plant's A");
  require_coprime(hs1, plant.b, "bsf.hs1", "H_S1 and the plant's B");
  require_coprime(hs1, hr1, "bsf.hs1", "H_S1 and H_R1");
  require_coprime(d.s_bsf, hr1, "bsf.hr1", "H_R1 and the BSF numerators S_BSF");
  require_coprime(d.s_bsf, plant.b, "plant.b", "the plant's B and the BSF numerators S_BSF");
  double bnorm = 0.0;
  for (double c : plant.b.coefficients()) bnorm += std::abs(c);
  for (std::size_t i = 0; i < o.frequencies.size(); ++i) {
    const cplx x = std::polar(1.0, -o.frequencies[i] * plant.sample_time);
    if (std::abs(plant.b(x)) <= 1e-9 * bnorm)
      throw InvalidArgument("plant.b", "has a zero on the unit circle at w = " + format_value(o.frequencies[i]) +
                                           " rad/s (disturbance " + std::to_string(i) +
                                           "): no feedback acts there, S_yp = 1 whatever the controller");
  }
  try {
    d.central = central_controller(plant, hr1, hs1, central_poles(plant, o.extra_poles));
    d.p = d.central.p0 * d.p_bsf;
    d.direct = direct_design(plant, d.central, d.filters);
    d.yk = yk_design(plant, d.central, d.filters);
  } catch (const SingularSylvester& e) {
    throw_nearly_common_root({{&plant.a, &plant.b, "plant.b", "A and B"},
                              {&plant.a, &hr1, "bsf.hr1", "A and H_R1"},
                              {&hs1, &plant.b, "bsf.hs1", "H_S1 and B"},
                              {&hs1, &hr1, "bsf.hs1", "H_S1 and H_R1"},
                              {&d.s_bsf, &hr1, "bsf.hr1", "S_BSF and H_R1"},
                              {&d.s_bsf, &plant.b, "plant.b", "S_BSF and B"}},
                             e, plant.sample_time);
  }
  d.yk_direct_difference =
      std::max(max_coefficient_difference(d.direct.r, d.yk.r), max_coefficient_difference(d.direct.s, d.yk.s));
  return d;
}

}  // namespace rgeso::bsf
