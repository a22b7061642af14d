#include "bsf/analysis.h"

#include <algorithm>
#include <cmath>

#include "algebra/errors.h"
#include "algebra/linalg.h"
#include "algebra/scalar_solvers.h"
#include "lti/log_grid.h"

namespace rgeso::bsf {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kPoleCrossCheck = 1e-6;  // as the continuous loops' cross-check (observer/analysis.h)
constexpr int kPointsPerDecade = 100;
constexpr double kLowestDecades = 5.0;  // the grid starts 5 decades below Nyquist
constexpr double kTopGap = 1e-7;        // and stops just short of it (H_R1 may vanish there)

double db(double g) { return 20.0 * std::log10(g); }

// x = z^-1 = e^{-j w T}.
cplx unit_x(const Design& d, double w) { return std::polar(1.0, -w * d.plant.sample_time); }

cplx filters_num(const Design& d, double w) {
  cplx v = 1.0;
  for (const auto& f : d.filters) v *= f.num_at(w);
  return v;
}
cplx filters_den(const Design& d, double w) {
  cplx v = 1.0;
  for (const auto& f : d.filters) v *= f.den_at(w);
  return v;
}
// (1 - radius x)^count: P_0 / A.
cplx extra_factor(const Design& d, cplx x) { return std::pow(1.0 - d.extra.radius * x, d.extra.count); }

}  // namespace

cplx Responses::syp(double w) const {
  const cplx x = unit_x(*design, w);
  return design->central.hs1(x) * filters_num(*design, w) * controller->s_prime(x) /
         (extra_factor(*design, x) * filters_den(*design, w));
}

cplx Responses::sup(double w) const {
  const cplx x = unit_x(*design, w);
  return -design->central.hr1(x) * controller->r_prime(x) / (extra_factor(*design, x) * filters_den(*design, w));
}

cplx Responses::input_to_output(double w) const {
  const cplx x = unit_x(*design, w);
  const DiscretePlant& p = design->plant;
  return std::pow(x, p.d) * p.b(x) / p.a(x) * syp(w);
}

cplx Responses::loop(double w) const {
  const cplx x = unit_x(*design, w);
  const DiscretePlant& p = design->plant;
  return std::pow(x, p.d) * p.b(x) * design->central.hr1(x) * controller->r_prime(x) /
         (p.a(x) * design->central.hs1(x) * filters_num(*design, w) * controller->s_prime(x));
}

cplx Responses::central_syp(double w) const {
  const cplx x = unit_x(*design, w);
  return design->central.hs1(x) * design->central.bezout.u(x) / extra_factor(*design, x);
}

Responses responses(const Design& d, const RstController& k) { return Responses{&d, &k}; }

std::vector<Band> attenuation_bands(const Design& d) {
  const double T = d.plant.sample_time;
  std::vector<Band> out;
  for (const auto& f : d.filters) {
    const double k = f.zeta_d * std::pow(10.0, -f.attenuation_db / 40.0);
    const double root = std::sqrt(1.0 + k * k);
    const double c = std::tan(0.5 * f.omega * T) / f.omega;  // prewarped Tustin: w_d = (2/T) atan(c w)
    out.push_back({2.0 / T * std::atan(c * f.omega * (root - k)), 2.0 / T * std::atan(c * f.omega * (root + k))});
  }
  return out;
}

IntervalPeak interval_peak(const Response& g, double lo, double hi, const std::vector<double>& grid) {
  std::vector<double> w{lo};
  for (double x : grid)
    if (x > lo && x < hi) w.push_back(x);
  w.push_back(hi);
  std::vector<double> v;
  v.reserve(w.size());
  for (double x : w) v.push_back(std::abs(g(x)));
  IntervalPeak best;
  for (std::size_t i = 0; i < w.size(); ++i)
    if (v[i] > best.gain) best = {v[i], w[i]};
  // Interior local maxima: refine between the neighbours (linear in w: lo may be 0).
  for (std::size_t i = 1; i + 1 < w.size(); ++i) {
    if (!(v[i] >= v[i - 1] && v[i] >= v[i + 1])) continue;
    double f = 0.0;
    const double x = brent_maximise([&](double y) { return std::abs(g(y)); }, w[i - 1], w[i + 1], &f);
    if (f > best.gain) best = {f, x};
  }
  return best;
}

DiscreteStateSpace closed_loop_state_space(const Design& d, const RstController& k) {
  const DiscretePlant& p = d.plant;
  const DiscreteStateSpace g = realisation({p.delayed_b(), p.a, p.sample_time});
  const DiscreteStateSpace c = realisation({k.r, k.s, p.sample_time});  // v = (R / S) y, u = -v
  const Eigen::Index np = g.A.rows(), nc = c.A.rows();
  DiscreteStateSpace cl;
  cl.sample_time = p.sample_time;
  cl.A = Eigen::MatrixXd::Zero(np + nc, np + nc);
  // y = C_g x_g + p (B(0) = 0: no direct term); u = -(C_c x_c + D_c y).
  cl.A.topLeftCorner(np, np) = g.A - g.B * c.D * g.C;
  cl.A.topRightCorner(np, nc) = -g.B * c.C;
  cl.A.bottomLeftCorner(nc, np) = c.B * g.C;
  cl.A.bottomRightCorner(nc, nc) = c.A;
  cl.B = Eigen::MatrixXd::Zero(np + nc, 1);
  cl.B.topRows(np) = -g.B * c.D;
  cl.B.bottomRows(nc) = c.B;
  cl.C = Eigen::MatrixXd::Zero(2, np + nc);
  cl.C.block(0, 0, 1, np) = g.C;
  cl.C.block(1, 0, 1, np) = -c.D * g.C;
  cl.C.block(1, np, 1, nc) = -c.C;
  cl.D = Eigen::MatrixXd::Zero(2, 1);
  cl.D(0, 0) = 1.0;
  cl.D(1, 0) = -c.D(0, 0);
  return cl;
}

namespace {

ClosedLoopPoles poles_of(const Design& d, const RstController& k) {
  ClosedLoopPoles r;
  // Expected: the factors of P_0 P_BSF (roots of A, the extra poles, each BSF's pair).
  r.expected = z_roots(d.plant.a);
  for (int i = 0; i < d.extra.count; ++i) r.expected.push_back(d.extra.radius);
  for (const auto& f : d.filters)
    for (const cplx& z : z_roots(f.den)) r.expected.push_back(z);
  for (const cplx& z : r.expected) r.spectral_radius = std::max(r.spectral_radius, std::abs(z));
  r.stable = r.spectral_radius < 1.0;
  const DiscreteStateSpace cl = closed_loop_state_space(d, k);
  const std::vector<cplx> eig = eigenvalues_balanced(cl.A);
  if (eig.size() < r.expected.size())
    throw NumericalError("bsf closed-loop poles: the state space has " + std::to_string(eig.size()) +
                         " poles but P_0 P_BSF has degree " + std::to_string(r.expected.size()));
  r.expected.resize(eig.size(), cplx(0.0));  // z^N P(z^-1) has N - deg P roots at z = 0
  // Distinct expected roots with multiplicities; each takes its k nearest unused
  // eigenvalues, highest multiplicity first, and the mean is compared (a k-fold root's
  // eigenvalues scatter by ~eps^(1/k), their mean does not).
  std::vector<std::pair<cplx, int>> distinct;
  for (const cplx& z : r.expected) {
    auto it = std::find_if(distinct.begin(), distinct.end(), [&](const auto& e) {
      return std::abs(e.first - z) <= 1e-12 * std::max(1.0, std::abs(z));
    });
    if (it == distinct.end()) distinct.push_back({z, 1});
    else ++it->second;
  }
  std::stable_sort(distinct.begin(), distinct.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
  std::vector<bool> used(eig.size(), false);
  r.expected.clear();
  for (const auto& [z, m] : distinct) {
    cplx mean = 0.0;
    for (int j = 0; j < m; ++j) {
      std::size_t best = eig.size();
      for (std::size_t i = 0; i < eig.size(); ++i)
        if (!used[i] && (best == eig.size() || std::abs(eig[i] - z) < std::abs(eig[best] - z))) best = i;
      used[best] = true;
      mean += eig[best];
      r.expected.push_back(z);
      r.eigenvalues.push_back(eig[best]);
    }
    mean /= static_cast<double>(m);
    r.discrepancy = std::max(r.discrepancy, std::abs(mean - z) / std::max(1.0, std::abs(z)));
  }
  if (!(r.discrepancy <= kPoleCrossCheck))
    throw NumericalError("bsf closed-loop poles: the state-space eigenvalues differ from the roots of P_0 P_BSF by " +
                         format_value(r.discrepancy) + " (relative)");
  return r;
}

}  // namespace

Analysis analyse(const Design& d, const RstController& k) {
  Analysis a;
  const double T = d.plant.sample_time;
  a.nyquist = kPi / T;
  const Responses rsp = responses(d, k);
  // Grid: log-spaced up to just below Nyquist, plus a dense linear patch over each BSF's
  // band (five half-widths zeta_d w_i either side) and the w_i themselves.
  const double top = a.nyquist * (1.0 - kTopGap);
  std::vector<double> grid = log_grid(a.nyquist * std::pow(10.0, -kLowestDecades), top, kPointsPerDecade);
  for (const auto& f : d.filters) {
    const double half = 5.0 * f.zeta_d * f.omega;
    for (int i = -100; i <= 100; ++i) {
      const double w = f.omega + half * i / 100.0;
      if (w > 0.0 && w < top) grid.push_back(w);
    }
  }
  std::sort(grid.begin(), grid.end());
  grid.erase(std::unique(grid.begin(), grid.end()), grid.end());
  const Response S = [&](double w) { return rsp.syp(w); };
  const Response U = [&](double w) { return rsp.sup(w); };
  const Response L = [&](double w) { return rsp.loop(w); };
  const std::vector<Sample> ss = sample_adaptive(S, grid);
  a.grid.clear();
  for (const auto& s : ss) a.grid.push_back(s.w);
  a.syp_peak = peak_gain(S, ss);
  a.sup_peak = peak_gain(U, sample_adaptive(U, grid));
  a.modulus_margin = 1.0 / a.syp_peak.gain;
  a.margins = compute_margins(L, sample_adaptive(L, a.grid));
  a.margins.sampling_frequency_hz.reset();  // W_c / pi: a continuous-time notion (docs/bsf.md)

  for (std::size_t i = 0; i < d.filters.size(); ++i) {
    const auto& f = d.filters[i];
    AttenuationPoint p;
    p.frequency = f.omega;
    p.value_db = db(std::abs(rsp.syp(f.omega)));
    p.target_db = -f.attenuation_db;
    p.filter_db = db(std::abs(f.num_at(f.omega) / f.den_at(f.omega)));
    p.central_db = db(std::abs(rsp.central_syp(f.omega)));
    a.attenuation.push_back(p);
  }
  // Waterbed: the largest |S_yp| on [0, Nyquist] outside the bands.
  a.bands = attenuation_bands(d);
  std::vector<Band> sorted = a.bands;
  std::sort(sorted.begin(), sorted.end(), [](const Band& x, const Band& y) { return x.lo < y.lo; });
  double lo = 0.0;
  for (const Band& b : sorted) {
    if (b.lo > lo) {
      const IntervalPeak p = interval_peak(S, lo, b.lo, a.grid);
      if (p.gain > a.max_amplification.gain) a.max_amplification = p;
    }
    lo = std::max(lo, b.hi);
  }
  if (lo < top) {
    const IntervalPeak p = interval_peak(S, lo, top, a.grid);
    if (p.gain > a.max_amplification.gain) a.max_amplification = p;
  }
  a.poles = poles_of(d, k);
  return a;
}

}  // namespace rgeso::bsf
