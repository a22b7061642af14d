#include "implementation/controller.h"

#include <cmath>

#include "algebra/errors.h"

namespace rgeso::implementation {

namespace {

constexpr double kPi = 3.14159265358979323846;

// cos(w_d T), sin(w_d T) / w_d and 1 - cos(w_d T) for w_d^2 = w^2 - sigma^2 (cosh, sinh
// when negative), without cancellation.
struct Oscillation {
  double cs = 1, sn = 0, one_minus_cs = 0;
};
Oscillation oscillation(double w, double sigma, double T) {
  Oscillation o;
  const double disc = (w - sigma) * (w + sigma);
  if (disc > 0) {
    const double wd = std::sqrt(disc), h = std::sin(0.5 * wd * T);
    o.cs = std::cos(wd * T);
    o.sn = std::sin(wd * T) / wd;
    o.one_minus_cs = 2 * h * h;
  } else if (disc < 0) {
    const double wd = std::sqrt(-disc), h = std::sinh(0.5 * wd * T);
    o.cs = std::cosh(wd * T);
    o.sn = std::sinh(wd * T) / wd;
    o.one_minus_cs = -2 * h * h;
  } else {
    o.sn = T;
  }
  return o;
}

void require_resonance(DiscretisationMethod method, double T, const Resonance& r) {
  if (!(std::isfinite(T) && T > 0)) throw InvalidArgument("implementation.sampling_frequency_hz", "must be > 0");
  if (!(r.omega > 0 && std::isfinite(r.omega)))
    throw InvalidArgument("design.omega", "a resonance frequency must be finite and > 0, got " + format_value(r.omega));
  if (method == DiscretisationMethod::tustin && !(r.omega * T < kPi))
    throw InvalidArgument("implementation.sampling_frequency_hz",
                          "the Nyquist frequency " + format_value(kPi / T) + " rad/s must be above the resonance at " +
                              format_value(r.omega) + " rad/s");
}

// y-path numerator Y(s) split over the measured inputs y^(0..q-1): s^k y = y^(k).
std::vector<Polynomial> split_channels(const Polynomial& Y, int q) {
  std::vector<Polynomial> ch(static_cast<std::size_t>(q));
  for (int k = 0; k <= Y.degree(); ++k) {
    const int j = std::min(k, q - 1);
    ch[static_cast<std::size_t>(j)] += Polynomial::monomial(k - j, Y[k]);
  }
  return ch;
}

// A row vector over z = [X; inputs].
using Row = Eigen::RowVectorXd;

struct ObserverRow {
  Row C, D;
};

// The output row (C, D) on the states of b = observable_canonical(nums, den) whose
// transfer from input j is extra * nums[j] / den: the direct term from the leading
// coefficients, C from the first n Markov parameters C A^k B_j of every input (one
// least-squares system, exactly consistent since every transfer of the block shares its
// states; a residual above 1e-9 of the parameters' size is a NumericalError).
ObserverRow output_on_states(const StateSpace& b, const std::vector<Polynomial>& nums, const Polynomial& extra,
                             const Polynomial& den) {
  const int n = den.degree();
  const Eigen::Index ni = static_cast<Eigen::Index>(nums.size());
  ObserverRow r{Row::Zero(n), Row::Zero(ni)};
  Eigen::MatrixXd M(n, n * ni);
  Eigen::RowVectorXd h(n * ni);
  for (Eigen::Index j = 0; j < ni; ++j) {
    Polynomial p = nums[static_cast<std::size_t>(j)] * extra;
    if (p.degree() > n) throw NumericalError("discrete controller: the f_hat output is improper");
    r.D(j) = p[n] / den[n];
    p += den * (-r.D(j));
    std::vector<double> hk(static_cast<std::size_t>(n));
    for (int k = 0; k < n; ++k) {  // p / den = sum_k h_k s^(-k-1)
      double x = p[n - 1 - k];
      for (int i = 1; i <= k; ++i) x -= den[n - i] * hk[static_cast<std::size_t>(k - i)];
      hk[static_cast<std::size_t>(k)] = x / den[n];
    }
    Eigen::VectorXd v = b.B.col(j);
    for (int k = 0; k < n; ++k, v = b.A * v) {
      M.col(j * n + k) = v;
      h(j * n + k) = hk[static_cast<std::size_t>(k)];
    }
  }
  r.C = M.transpose().colPivHouseholderQr().solve(h.transpose()).transpose();
  const double scale = std::max(h.cwiseAbs().maxCoeff(), 1e-300);
  if (!((r.C * M - h).cwiseAbs().maxCoeff() <= 1e-9 * scale))
    throw NumericalError("discrete controller: the f_hat output is not a combination of the observer's states");
  return r;
}

}  // namespace


ImplementationOptions::Delay ImplementationOptions::delay_at(double sample_time) const {
  Delay d;
  if (!delay_s) {
    d.samples = delay_samples;
    return d;
  }
  const double x = *delay_s / sample_time;
  if (!(std::isfinite(x) && x <= 100.0 + 1e-9))
    throw InvalidArgument("implementation.delay_s", "must be at most 100 samples (" + format_value(100 * sample_time) +
                                                        " s at this sampling frequency), got " + format_value(*delay_s));
  // A delay within 1e-9 of a sample of a whole number of samples is that number.
  const double k = std::round(x);
  if (std::abs(x - k) <= 1e-9) {
    d.samples = static_cast<int>(k);
    return d;
  }
  d.samples = static_cast<int>(std::floor(x));
  d.fraction = x - d.samples;
  return d;
}

std::vector<double> predictor_taps(const std::vector<double>& omega, double sample_time, int delay_samples, double delay_fraction) {
  // Complex numbers as (re, im) pairs: the generated C runs the same operations.
  const std::size_t N = omega.size(), M = 2 * N;
  std::vector<double> xr(M), xi(M), ar(M), ai(M);
  for (std::size_t i = 0; i < N; ++i) {
    const double th = omega[i] * sample_time;
    if (!(th > 0 && th < kPi))
      throw InvalidArgument("implementation.sampling_frequency_hz",
                            "the predictor needs every resonance below the Nyquist frequency " + format_value(kPi / sample_time) +
                                " rad/s, got " + format_value(omega[i]));
    for (std::size_t j = 0; j < i; ++j)
      if (omega[j] == omega[i])
        throw InvalidArgument("design.omega", "the predictor needs distinct resonance frequencies, " +
                                                  format_value(omega[i]) + " rad/s is repeated");
    // 1 / D(e^{j th}) = e^{j K th} / (1 - f + f e^{-j th}).
    const double dr = 1 - delay_fraction + delay_fraction * std::cos(th), di = -delay_fraction * std::sin(th), dd = dr * dr + di * di;
    const double er = std::cos(delay_samples * th), ei = std::sin(delay_samples * th);
    const double cr = (er * dr + ei * di) / dd, ci = (ei * dr - er * di) / dd;
    xr[2 * i] = std::cos(th);
    xi[2 * i] = -std::sin(th);
    xr[2 * i + 1] = std::cos(th);
    xi[2 * i + 1] = std::sin(th);
    ar[2 * i] = cr;
    ai[2 * i] = ci;
    ar[2 * i + 1] = cr;
    ai[2 * i + 1] = -ci;
  }
  // Divided differences a_m = P[x_0..x_m].
  for (std::size_t k = 1; k < M; ++k)
    for (std::size_t m = M - 1; m >= k; --m) {
      const double nr = ar[m] - ar[m - 1], ni = ai[m] - ai[m - 1];
      const double hr = xr[m] - xr[m - k], hi = xi[m] - xi[m - k], hh = hr * hr + hi * hi;
      ar[m] = (nr * hr + ni * hi) / hh;
      ai[m] = (ni * hr - nr * hi) / hh;
    }
  // Horner on the Newton form: p <- p (x - x_k) + a_k, k = M-2 .. 0.
  std::vector<double> pr(M, 0.0), pi(M, 0.0);
  if (M == 0) return {};
  pr[0] = ar[M - 1];
  pi[0] = ai[M - 1];
  for (std::size_t k = M - 1; k-- > 0;) {
    for (std::size_t j = M - 1; j >= 1; --j) {  // degree grows by one: coefficient j from j - 1
      const double r = pr[j - 1] - (xr[k] * pr[j] - xi[k] * pi[j]);
      const double im = pi[j - 1] - (xr[k] * pi[j] + xi[k] * pr[j]);
      pr[j] = r;
      pi[j] = im;
    }
    const double r0 = ar[k] - (xr[k] * pr[0] - xi[k] * pi[0]);
    const double i0 = ai[k] - (xr[k] * pi[0] + xi[k] * pr[0]);
    pr[0] = r0;
    pi[0] = i0;
  }
  return pr;  // the imaginary parts vanish up to rounding (conjugate nodes and values)
}

Section resonant_section(DiscretisationMethod method, double sample_time, const Resonance& r) {
  require_resonance(method, sample_time, r);
  const double w = r.omega, zn = r.zeta_n, zd = r.zeta_d;
  Section s;
  if (method == DiscretisationMethod::tustin) {
    const double c = w / std::tan(0.5 * w * sample_time), c2 = c * c, w2 = w * w;
    const double den0 = c2 + zd * c + w2;
    s.b0 = (c2 + zn * c + w2) / den0;
    s.b1 = s.a1 = 2 * (w2 - c2) / den0;
    s.b2 = (c2 - zn * c + w2) / den0;
    s.a2 = (c2 - zd * c + w2) / den0;
  } else {
    const double sigma = 0.5 * zd, e = std::exp(-sigma * sample_time);
    const Oscillation o = oscillation(w, sigma, sample_time);
    const double g = e * o.sn;
    s.a1 = -2 * e * o.cs;
    s.a2 = e * e;
    s.b0 = 1;
    s.b1 = s.a1 + (zn - zd) * g;
    s.b2 = s.a2 - (zn - zd) * g;
  }
  return s;
}

DeltaSection resonant_delta_section(DiscretisationMethod method, double sample_time, const Resonance& r) {
  require_resonance(method, sample_time, r);
  const double w = r.omega, zn = r.zeta_n, zd = r.zeta_d;
  DeltaSection d;
  if (method == DiscretisationMethod::tustin) {
    const double c = w / std::tan(0.5 * w * sample_time), w2 = w * w;
    const double den0 = c * c + zd * c + w2;
    d.g0 = (c * c + zn * c + w2) / den0;
    d.d1 = (2 * zd * c + 4 * w2) / (den0 * sample_time);
    d.g1 = (2 * zn * c + 4 * w2) / (den0 * sample_time);
    d.d2 = d.g2 = 4 * w2 / (den0 * sample_time * sample_time);
    // g1 - g0 d1 = 2 (zn - zd) c (c^2 - w^2) / (den0^2 T), c^2 - w^2 = w^2 cos(w T) / sin^2(w T / 2);
    // g2 - g0 d2 = (1 - g0) d2 = -4 w^2 (zn - zd) c / (den0^2 T^2).
    const double h = std::sin(0.5 * w * sample_time), cmw = w2 * std::cos(w * sample_time) / (h * h);
    d.e1 = 2 * (zn - zd) * c * cmw / (den0 * den0 * sample_time);
    d.e2 = -4 * w2 * (zn - zd) * c / (den0 * den0 * sample_time * sample_time);
  } else {
    const double sigma = 0.5 * zd, e = std::exp(-sigma * sample_time), em1 = -std::expm1(-sigma * sample_time);  // 1 - e
    const Oscillation o = oscillation(w, sigma, sample_time);
    d.g0 = 1;
    d.d1 = 2 * (em1 + e * o.one_minus_cs) / sample_time;                        // (2 + a1) / T, 1 - e cs = (1 - e) + e (1 - cs)
    d.d2 = (em1 * em1 + 2 * e * o.one_minus_cs) / (sample_time * sample_time);  // (1 + a1 + a2) / T^2
    d.e1 = (zn - zd) * e * o.sn / sample_time;
    d.g1 = d.d1 + d.e1;
    d.g2 = d.d2;
    d.e2 = 0;
  }
  return d;
}

namespace {
// The predictor's taps at c's resonances, sample time and delay.
std::vector<double> predictor_of(const DiscreteController& c) {
  std::vector<double> w;
  for (const Resonance& r : c.resonances) w.push_back(r.omega);
  return predictor_taps(w, c.sample_time, c.delay_samples, c.delay_fraction);
}
}  // namespace

DiscreteController discretise(const ClosedLoop& loop, double sample_time, const ImplementationOptions& options) {
  const ImplementationOptions::Delay d = options.delay_at(sample_time);
  return discretise(loop, sample_time, options.method, d.samples, options.resolved_compensation(sample_time), d.fraction);
}

DiscreteController discretise(const ClosedLoop& loop, double sample_time, DiscretisationMethod method, int delay_samples,
                              Compensation compensation, double delay_fraction) {
  if (!(std::isfinite(sample_time) && sample_time > 0))
    throw InvalidArgument("implementation.sampling_frequency_hz", "must be finite and > 0");
  if (delay_samples < 0)
    throw InvalidArgument("implementation.delay_samples", "must be >= 0, got " + std::to_string(delay_samples));
  if (!(delay_fraction >= 0 && delay_fraction < 1))
    throw InvalidArgument("implementation.delay_s", "the fraction of a sample must lie in [0, 1), got " +
                                                        format_value(delay_fraction));
  const LoopStructure& st = loop.structure();
  DiscreteController c;
  c.method = method;
  c.sample_time = sample_time;
  c.delay_samples = delay_samples;
  c.delay_fraction = delay_fraction;
  c.ua_taps.assign(static_cast<std::size_t>(delay_samples) + (delay_fraction > 0 ? 2 : 1), 0.0);
  c.ua_taps[static_cast<std::size_t>(delay_samples)] = 1 - delay_fraction;
  if (delay_fraction > 0) c.ua_taps[static_cast<std::size_t>(delay_samples) + 1] = delay_fraction;
  c.q = st.q;
  c.b0 = st.b0;

  // The GESO part of the same structure: Bd (its C_F numerator) and b0 s^m Pa.
  LoopStructure gst = st;
  gst.observer = ObserverType::geso;
  ObserverDesign gds;
  gds.omega_o = loop.design().omega_o;
  const ClosedLoop geso(gst, gds);
  const Polynomial Bd = geso.controller_numerator();
  const Polynomial smPa = geso.controller_denominator() * (1.0 / st.b0);
  const int a = st.n_o + st.m;
  const Polynomial DL = Polynomial::from_roots(std::vector<cplx>(static_cast<std::size_t>(a), cplx(-gds.omega_o, 0.0)));

  // Core numerators over D_L, inputs (y_0..y_{q-1}, u_a, rho); in the time unit T.
  std::vector<Polynomial> u_num = split_channels(Bd * (-1.0 / st.b0), st.q);
  u_num.push_back(DL - smPa);
  u_num.push_back(smPa * (-1.0 / st.b0));
  std::vector<Polynomial> e_num = split_channels(Polynomial::monomial(st.n, 1.0), st.q);
  e_num.push_back(Polynomial::constant(-st.b0));
  e_num.push_back(Polynomial::constant(-1.0));
  const double tscale = 1.0 / sample_time;  // p(s) = p(sigma / T)
  const Polynomial DLt = DL.scaled(tscale);
  for (auto* nums : {&u_num, &e_num})
    for (std::size_t j = 0; j < nums->size(); ++j) {
      if ((*nums)[j].degree() > a)
        throw InvalidArgument("measured_derivatives",
                              "the controller's path from y^(" + std::to_string(std::min<int>(static_cast<int>(j), st.q - 1)) +
                                  ") is improper: not realisable from the measured derivatives");
      Polynomial p = (*nums)[j].scaled(tscale);
      (*nums)[j] = p;
    }
  // Derivative inputs in the time unit T: y^(k) = T^-k d^k y / d sigma^k; the channel of
  // y^(k) multiplies y^(k) itself, so nothing changes (the scaling is in s only).
  const StateSpace cu = observable_canonical(u_num, DLt), ce = observable_canonical(e_num, DLt);
  // fn = N_L eta on the states of the eta block (N_L: the terms of D_L below s^m).
  Polynomial NL;
  for (int k = 0; k < st.m; ++k) NL += Polynomial::monomial(k, DL[k]);
  const ObserverRow fn = output_on_states(ce, e_num, NL.scaled(tscale), DLt);
  StateSpace core;
  const Eigen::Index na = cu.A.rows(), ni = static_cast<Eigen::Index>(u_num.size());
  core.A = Eigen::MatrixXd::Zero(2 * na, 2 * na);
  core.A.topLeftCorner(na, na) = cu.A;
  core.A.bottomRightCorner(na, na) = ce.A;
  core.B.resize(2 * na, ni);
  core.B << cu.B, ce.B;
  core.C = Eigen::MatrixXd::Zero(2, 2 * na);
  core.C.block(0, 0, 1, na) = cu.C;
  core.C.block(1, na, 1, na) = ce.C;
  core.D.resize(2, ni);
  core.D << cu.D, ce.D;
  // The f_hat row is discretised with the core (Tustin and ZOH map each output row alone).
  StateSpace core3 = core;
  core3.C.conservativeResize(3, Eigen::NoChange);
  core3.C.row(2).setZero();
  core3.C.block(2, na, 1, na) = fn.C;
  core3.D.conservativeResize(3, Eigen::NoChange);
  core3.D.row(2) = fn.D;
  const DiscreteStateSpace d3 = method == DiscretisationMethod::tustin ? tustin(core3, 1.0) : zoh(core3, 1.0);
  c.core = d3;
  c.core.C = d3.C.topRows(2);
  c.core.D = d3.D.topRows(2);
  c.core.sample_time = sample_time;
  c.core_f_hat_C = d3.C.row(2);
  c.core_f_hat_D = d3.D.row(2);
  // The two rows' blocks stay apart (both discretisations map a block-diagonal system to a
  // block-diagonal one); the coupling entries, zero in exact arithmetic, are set to zero.
  c.core_u_states = na;
  c.core.A.topRightCorner(na, na).setZero();
  c.core.A.bottomLeftCorner(na, na).setZero();
  c.core.C.block(0, na, 1, na).setZero();
  c.core.C.block(1, 0, 1, na).setZero();
  c.core_f_hat_C.head(na).setZero();

  // Reference path.
  if (st.reference == ReferencePath::position) {
    c.reference = {st.k[0] / st.b0};
  } else {
    Polynomial ref;
    const Polynomial nabla({1.0 / sample_time, -1.0 / sample_time});
    Polynomial pw = Polynomial::constant(1.0);
    for (int i = 0; i < st.n; ++i, pw = pw * nabla) ref += pw * (st.k[static_cast<std::size_t>(i)] / st.b0);
    c.reference.assign(static_cast<std::size_t>(st.n), 0.0);
    for (int j = 0; j < st.n; ++j) c.reference[static_cast<std::size_t>(j)] = ref[j];
  }

  if (loop.has_resonance()) {
    c.resonances = loop.design().resonances;
    for (const Resonance& r : c.resonances) c.sections.push_back(resonant_section(method, sample_time, r));
  }
  // Without a resonance there is nothing to carry forward: the predictor is `none`.
  c.compensation = c.sections.empty() ? Compensation::none : compensation;
  if (c.compensation == Compensation::predictor) {
    c.predictor = predictor_of(c);
  }
  c.assembled = assemble(c);
  return c;
}

void set_frequency(DiscreteController& c, std::size_t i, double omega) {
  if (i >= c.sections.size())
    throw InvalidArgument("design.omega", "no resonance " + std::to_string(i) + " (the controller has " +
                                              std::to_string(c.sections.size()) + ")");
  Resonance r = c.resonances[i];
  r.omega = omega;
  c.sections[i] = resonant_section(c.method, c.sample_time, r);
  c.resonances[i] = r;
  if (c.compensation == Compensation::predictor) {
    c.predictor = predictor_of(c);
  }
  c.assembled = assemble(c);
}

namespace {
// Both outputs: row 0 u, row 1 f_hat.
DiscreteStateSpace assemble_outputs(const DiscreteController& c) {
  const int q = c.q;
  const bool pred = c.compensation == Compensation::predictor && !c.predictor.empty();
  const Eigen::Index nc = c.core.A.rows(), ncu = c.core_u_states;
  const Eigen::Index ns = 2 * static_cast<Eigen::Index>(c.sections.size());
  const Eigen::Index nr = static_cast<Eigen::Index>(c.reference.size()) - 1;
  const Eigen::Index nu = static_cast<Eigen::Index>(c.ua_taps.size()) - 1;               // u[k-1..k-nu]
  const Eigen::Index nv = pred ? static_cast<Eigen::Index>(c.predictor.size()) - 1 : 0;  // v[k-1..k-nv]
  const Eigen::Index nx = nc + ns + nr + nu + nv, nin = 1 + q, nz = nx + nin;
  const Eigen::Index oc = 0, os = nc, orr = nc + ns, ou = nc + ns + nr, ov = ou + nu, oin = nx;
  auto unit = [&](Eigen::Index i) {
    Row r = Row::Zero(nz);
    r(i) = 1.0;
    return r;
  };
  const Eigen::MatrixXd& Cc = c.core.C;
  const Eigen::MatrixXd& Dc = c.core.D;
  const Eigen::Index iua = q, irho = q + 1;
  // u_a = a0 u + ua_past.
  const double a0 = c.ua_taps[0];
  Row ua_past = Row::Zero(nz);
  for (Eigen::Index j = 1; j <= nu; ++j) ua_past += c.ua_taps[static_cast<std::size_t>(j)] * unit(ou + j - 1);
  // Parts of eta and u known before the loops are solved.
  Row eta0 = Row::Zero(nz), u0 = Row::Zero(nz);
  eta0.segment(oc, nc) = Cc.row(1);
  u0.segment(oc, nc) = Cc.row(0);
  for (int j = 0; j < q; ++j) {
    eta0 += Dc(1, j) * unit(oin + 1 + j);
    u0 += Dc(0, j) * unit(oin + 1 + j);
  }
  u0 += c.reference[0] * unit(oin);
  for (Eigen::Index j = 1; j <= nr; ++j) u0 += c.reference[static_cast<std::size_t>(j)] * unit(orr + j - 1);
  // rho = rho0 + dR eta (the cascade with zero input, then its gain).
  Row rho0 = Row::Zero(nz);
  double dR = 0.0;
  if (!c.sections.empty()) {
    dR = 1.0;
    for (std::size_t i = 0; i < c.sections.size(); ++i) {
      rho0 = c.sections[i].b0 * rho0 + unit(os + 2 * static_cast<Eigen::Index>(i));
      dR *= c.sections[i].b0;
    }
  }
  // The control law's inputs: none: u_in = u_a, rho_in = rho; predictor: u_in = u,
  // rho_in = eta + P (rho - eta) = p0 rho0 + (1 + p0 (dR - 1)) eta + v_past.
  Row v_past = Row::Zero(nz);
  const double p0 = pred ? c.predictor[0] : 1.0;
  for (Eigen::Index j = 1; j <= nv; ++j) v_past += c.predictor[static_cast<std::size_t>(j)] * unit(ov + j - 1);
  const double d_eu = Dc(1, iua), d_er = Dc(1, irho), d_uu = Dc(0, iua), d_ur = Dc(0, irho);
  const double g = pred ? 1 + p0 * (dR - 1) : dR, h = pred ? 1.0 : a0;
  // [1 - d_er dR, -d_eu a0; -d_ur g, 1 - d_uu h] [eta; u] = [rhs1; rhs2].
  const double m11 = 1 - d_er * dR, m12 = -d_eu * a0, m21 = -d_ur * g, m22 = 1 - d_uu * h;
  const double det = m11 * m22 - m12 * m21;
  if (!(std::abs(det) > 1e-12 * (std::abs(m11 * m22) + std::abs(m12 * m21))))
    throw NumericalError("discrete controller: the per-sample loop (u, eta, rho) is singular (det " + format_value(det) +
                         ")");
  const Row rhs1 = eta0 + d_eu * ua_past + d_er * rho0;
  const Row rhs2 = pred ? Row(u0 + d_ur * (p0 * rho0 + v_past)) : Row(u0 + d_uu * ua_past + d_ur * rho0);
  const Row eta = (m22 * rhs1 - m12 * rhs2) / det;
  const Row u = (m11 * rhs2 - m21 * rhs1) / det;
  const Row rho = rho0 + dR * eta;
  const Row ua = a0 * u + ua_past;
  const Row u_in = pred ? u : ua;
  const Row rho_in = pred ? Row(p0 * rho + (1 - p0) * eta + v_past) : rho;

  Eigen::MatrixXd next = Eigen::MatrixXd::Zero(nx, nz);
  for (Eigen::Index i = 0; i < nc; ++i) {
    Row r = Row::Zero(nz);
    r.segment(oc, nc) = c.core.A.row(i);
    for (int j = 0; j < q; ++j) r += c.core.B(i, j) * unit(oin + 1 + j);
    const bool law = i < ncu;  // a state of the control law's row
    r += c.core.B(i, iua) * (law ? u_in : ua) + c.core.B(i, irho) * (law ? rho_in : rho);
    next.row(oc + i) = r;
  }
  Row e = eta;
  for (std::size_t i = 0; i < c.sections.size(); ++i) {
    const Section& s = c.sections[i];
    const Eigen::Index k = os + 2 * static_cast<Eigen::Index>(i);
    const Row out = s.b0 * e + unit(k);
    next.row(k) = s.b1 * e - s.a1 * out + unit(k + 1);
    next.row(k + 1) = s.b2 * e - s.a2 * out;
    e = out;
  }
  for (Eigen::Index j = 0; j < nr; ++j) next.row(orr + j) = j == 0 ? unit(oin) : unit(orr + j - 1);
  for (Eigen::Index j = 0; j < nu; ++j) next.row(ou + j) = j == 0 ? u : unit(ou + j - 1);
  for (Eigen::Index j = 0; j < nv; ++j) next.row(ov + j) = j == 0 ? Row(rho - eta) : unit(ov + j - 1);

  // f_hat = rho + fn, fn the core's third output (the observer's row: u_a, rho).
  Row f_hat = rho;
  if (c.core_f_hat_C.size() == nc && c.core_f_hat_D.size() == q + 2) {
    f_hat.segment(oc, nc) += c.core_f_hat_C;
    for (int j = 0; j < q; ++j) f_hat += c.core_f_hat_D(j) * unit(oin + 1 + j);
    f_hat += c.core_f_hat_D(iua) * ua + c.core_f_hat_D(irho) * rho;
  }

  DiscreteStateSpace d;
  d.sample_time = c.sample_time;
  d.A = next.leftCols(nx);
  d.B = next.rightCols(nin);
  d.C.resize(2, nx);
  d.C << u.leftCols(nx), f_hat.leftCols(nx);
  d.D.resize(2, nin);
  d.D << u.rightCols(nin), f_hat.rightCols(nin);
  return d;
}

DiscreteStateSpace output_row(DiscreteStateSpace d, Eigen::Index row) {
  d.C = Eigen::MatrixXd(d.C.row(row));
  d.D = Eigen::MatrixXd(d.D.row(row));
  return d;
}
}  // namespace

DiscreteStateSpace assemble(const DiscreteController& c) { return output_row(assemble_outputs(c), 0); }
DiscreteStateSpace assemble_f_hat(const DiscreteController& c) { return output_row(assemble_outputs(c), 1); }

Eigen::MatrixXd simulate(const DiscreteStateSpace& ss, const Eigen::MatrixXd& inputs) {
  Eigen::VectorXd x = Eigen::VectorXd::Zero(ss.A.rows());
  Eigen::MatrixXd out(inputs.rows(), ss.C.rows());
  for (Eigen::Index k = 0; k < inputs.rows(); ++k) {
    const Eigen::VectorXd in = inputs.row(k).transpose();
    out.row(k) = (ss.C * x + ss.D * in).transpose();
    x = ss.A * x + ss.B * in;
  }
  return out;
}

}  // namespace rgeso::implementation
