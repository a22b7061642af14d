#include "tuning/problem.h"

#include <cmath>

#include "algebra/errors.h"
#include "algebra/scalar_solvers.h"

namespace rgeso::tuning {

namespace {
constexpr double kDbPerNeper = 20.0 / 2.302585092994045684;  // 20 / ln 10
}

Problem::Problem(LoopStructure structure, std::vector<double> omegas, Spec spec)
    : structure_(std::move(structure)), omegas_(std::move(omegas)), spec_(std::move(spec)) {
  structure_.validate();
  spec_.validate(omegas_.size());
  for (std::size_t i = 0; i < omegas_.size(); ++i)
    if (!(std::isfinite(omegas_[i]) && omegas_[i] > 0.0))
      throw InvalidArgument("disturbances." + std::to_string(i) + ".frequency", "must be finite and positive");
  for (std::size_t i = 0; i < spec_.attenuation_db.size(); ++i)
    points_.push_back({ConstraintKind::attenuation, static_cast<int>(i), omegas_[i], spec_.attenuation_db[i]});
  for (std::size_t i = 0; i < spec_.band_db.size(); ++i) {
    const double g = spec_.band_fraction[i];
    points_.push_back({ConstraintKind::band_low, static_cast<int>(i), omegas_[i] * (1.0 - g), spec_.band_db[i]});
    points_.push_back({ConstraintKind::band_high, static_cast<int>(i), omegas_[i] * (1.0 + g), spec_.band_db[i]});
  }
}

ObserverDesign Problem::design(const std::vector<double>& x) const {
  if (x.size() != dimension()) throw InvalidArgument("x", "needs " + std::to_string(dimension()) + " variables");
  ObserverDesign d;
  d.omega_o = std::exp(x[0]);
  const std::size_t N = resonances();
  for (std::size_t i = 0; i < N; ++i) d.resonances.push_back({omegas_[i], std::exp(x[1 + i]), std::exp(x[1 + N + i])});
  return d;
}

std::vector<double> Problem::variables(const ObserverDesign& d) const {
  const std::size_t N = resonances();
  if (d.resonances.size() != N) throw InvalidArgument("design", "needs " + std::to_string(N) + " resonances");
  std::vector<double> x(dimension());
  x[0] = std::log(d.omega_o);
  for (std::size_t i = 0; i < N; ++i) {
    x[1 + i] = std::log(d.resonances[i].zeta_n);
    x[1 + N + i] = std::log(d.resonances[i].zeta_d);
  }
  return x;
}

std::vector<double> Problem::lower() const {
  std::vector<double> l(dimension(), std::log(spec_.zeta_min));
  l[0] = std::log(spec_.omega_min);
  return l;
}

std::vector<double> Problem::upper(double omega_o_max) const {
  std::vector<double> u(dimension(), std::log(spec_.zeta_max));
  u[0] = std::log(omega_o_max);
  return u;
}

double Problem::gain_db(const ClosedLoop& loop, double w, double* grad) {
  if (!grad) return kDbPerNeper * loop.log_abs_gdy(w);
  // The complex derivatives straight into a per-thread buffer (this runs a few hundred
  // thousand times per tune; log_abs_gdy's gradient would allocate two vectors each time).
  thread_local std::vector<cplx> g;
  const double v = kDbPerNeper * loop.log_gdy_derivatives(w, g);
  // d/d ln v = v d/dv.
  const auto& d = loop.design();
  const std::size_t N = d.resonances.size();
  grad[0] = kDbPerNeper * g[0].real() * d.omega_o;
  for (std::size_t i = 0; i < N && 1 + N + i < g.size(); ++i) {
    grad[1 + i] = kDbPerNeper * g[1 + i].real() * d.resonances[i].zeta_n;
    grad[1 + N + i] = kDbPerNeper * g[1 + N + i].real() * d.resonances[i].zeta_d;
  }
  return v;
}

namespace {

// d/d ln v = v d/dv for the variables (omega_o, zeta_n.., zeta_d..).
void to_log_variables(const ObserverDesign& d, std::vector<cplx>& g) {
  const std::size_t N = d.resonances.size();
  g[0] *= d.omega_o;
  for (std::size_t i = 0; i < N && 1 + N + i < g.size(); ++i) {
    g[1 + i] *= d.resonances[i].zeta_n;
    g[1 + N + i] *= d.resonances[i].zeta_d;
  }
}

bool shapes_sensitivity(ConstraintKind k) { return k == ConstraintKind::modulus_margin || k == ConstraintKind::disk_margin; }

constexpr double kRadToDeg = 57.295779513082320877;

}  // namespace

double Problem::response_db(const ClosedLoop& loop, ConstraintKind kind, double w, double* grad) {
  if (!shapes_sensitivity(kind)) return gain_db(loop, w, grad);
  const cplx S = loop.sensitivity(w);
  const cplx H = kind == ConstraintKind::modulus_margin ? S : S - 0.5;
  const double v = kDbPerNeper * std::log(std::abs(H));
  if (grad) {
    // d log S / dx = d log G_d^y / dx (G_d^y = Gp S); d log(S - 1/2) = S d log S / (S - 1/2).
    thread_local std::vector<cplx> c;  // reused: no allocation per evaluation
    loop.log_gdy_derivatives(w, c);
    to_log_variables(loop.design(), c);
    const cplx f = kind == ConstraintKind::modulus_margin ? cplx(1.0) : S / H;
    for (std::size_t k = 0; k < c.size(); ++k) grad[k] = kDbPerNeper * (f * c[k]).real();
  }
  return v;
}

CrossingValue Problem::crossing_goal(const ClosedLoop& loop, const CrossingGoal& cg, double* grad) {
  CrossingValue out;
  const bool gain = cg.kind != ConstraintKind::gain_margin;
  // Event functions in u = ln w: ln|L| (gain crossing), Im L / |L| = sin arg L (phase crossing).
  auto event = [&](double u) {
    const cplx L = loop.loop(std::exp(u));
    return gain ? std::log(std::abs(L)) : L.imag() / std::abs(L);
  };
  // The root nearest to the stored crossing: brackets [u0 - t, u0] and [u0, u0 + t] with t
  // doubling from 0.01 up to the track width, the first with a sign change refined.
  const double u0 = std::log(cg.frequency), f0 = event(u0);
  if (!std::isfinite(f0)) return out;
  double u = u0;
  bool bracketed = f0 == 0.0;
  for (double t = std::min(0.01, cg.track); !bracketed; t = std::min(2.0 * t, cg.track)) {
    const double fl = event(u0 - t), fr = event(u0 + t);
    if (std::isfinite(fr) && fr * f0 <= 0.0) {
      u = fr == 0.0 ? u0 + t : brent_root(event, u0, u0 + t, f0, fr);
      bracketed = true;
    } else if (std::isfinite(fl) && fl * f0 <= 0.0) {
      u = fl == 0.0 ? u0 - t : brent_root(event, u0 - t, u0, fl, f0);
      bracketed = true;
    }
    if (t >= cg.track) break;
  }
  if (!bracketed) return out;
  const double w = std::exp(u);
  const cplx L = loop.loop(w);
  if (!gain && !(L.real() < 0.0)) return out;  // Im L = 0 on the positive real axis: no phase crossing
  out.found = true;
  out.frequency = w;
  // dl = d log L = -(1 + L)/L d log S, for x and for u.
  std::vector<cplx> c;
  cplx dlogs_du;
  loop.log_gdy_derivatives(w, c, &dlogs_du);
  to_log_variables(loop.design(), c);
  const cplx k = -(1.0 + L) / L;
  const cplx dl_du = k * dlogs_du;
  const std::size_t n = c.size();
  double pm_deg = 180.0 + std::arg(L) * kRadToDeg;  // in (0, 360]
  if (pm_deg > 180.0) pm_deg -= 360.0;                // (-180, 180]
  switch (cg.kind) {
    case ConstraintKind::phase_margin:
      out.margin = pm_deg;
      out.g = cg.limit - pm_deg;
      break;
    case ConstraintKind::delay_margin: {
      double pm = pm_deg < 0.0 ? pm_deg + 360.0 : pm_deg;
      out.margin = pm / kRadToDeg / w;
      out.g = 1.0 - out.margin / cg.limit;
      break;
    }
    default: {
      const double gm = -kDbPerNeper * std::log(std::abs(L));
      out.margin = gm;
      out.g = cg.side < 0 ? cg.limit - gm : cg.limit + gm;
      break;
    }
  }
  if (!grad) return out;
  for (std::size_t j = 0; j < n; ++j) {
    const cplx dl = k * c[j];
    if (gain) {
      // On the crossing Re l = 0: du/dx = -Re dl/dx / Re dl/du.
      const double du = -dl.real() / dl_du.real();
      const double dphase = dl.imag() + dl_du.imag() * du;  // d arg L / dx along the crossing (rad)
      if (cg.kind == ConstraintKind::phase_margin) {
        grad[j] = -kRadToDeg * dphase;
      } else {
        double pm = pm_deg < 0.0 ? pm_deg + 360.0 : pm_deg;
        const double pm_rad = pm / kRadToDeg;
        // DM = PM / w, w = e^u: dDM = dPM / w - DM du.
        grad[j] = -(dphase / w - pm_rad / w * du) / cg.limit;
      }
    } else {
      // On the crossing Im l = pi: du/dx = -Im dl/dx / Im dl/du; GM = -kDb Re l.
      const double du = -dl.imag() / dl_du.imag();
      const double dgm = -kDbPerNeper * (dl.real() + dl_du.real() * du);
      grad[j] = cg.side < 0 ? -dgm : dgm;
    }
  }
  return out;
}

std::vector<CrossingGoal> Problem::crossing_goals(const Margins& m) const {
  std::vector<CrossingGoal> out;
  auto brackets = [](const std::vector<double>& w) {
    std::vector<double> t(w.size(), 1.0);
    for (std::size_t i = 0; i < w.size(); ++i) {
      if (i > 0) t[i] = std::min(t[i], 0.45 * std::log(w[i] / w[i - 1]));
      if (i + 1 < w.size()) t[i] = std::min(t[i], 0.45 * std::log(w[i + 1] / w[i]));
      t[i] = std::max(t[i], 1e-9);
    }
    return t;
  };
  std::vector<double> wg, wp;
  for (const auto& c : m.gain_crossings) wg.push_back(c.frequency);
  for (const auto& c : m.phase_crossings) wp.push_back(c.frequency);
  const auto tg = brackets(wg), tp = brackets(wp);
  for (std::size_t i = 0; i < wg.size(); ++i) {
    if (spec_.phase_margin_min_deg) out.push_back({ConstraintKind::phase_margin, wg[i], tg[i], *spec_.phase_margin_min_deg});
    if (spec_.delay_margin_min_s) out.push_back({ConstraintKind::delay_margin, wg[i], tg[i], *spec_.delay_margin_min_s});
  }
  if (spec_.gain_margin_min_db)
    for (std::size_t i = 0; i < wp.size(); ++i)
      out.push_back({ConstraintKind::gain_margin, wp[i], tp[i], *spec_.gain_margin_min_db,
                     m.phase_crossings[i].gain_margin_db > 0.0 ? -1 : 1});
  return out;
}

double Problem::point_gain_db(const ClosedLoop& loop, const GainPoint& p, double* grad, double* at) {
  double w = p.frequency;
  if (p.track > 0.0) {
    const auto f = [&](double x) { return response_db(loop, p.kind, std::exp(x), nullptr); };
    const double c = std::log(p.frequency);
    double fmax = 0.0;
    double lw = brent_maximise(f, c - p.track, c + p.track, &fmax, 1e-13);
    if (p.follow) {
      // A crossover peak of |S| or |S - 1/2| moves with w_o by far more than a bracket as
      // x moves (docs/tuning.md, "Goals"): while the maximiser sits on an edge of its
      // bracket the peak lies beyond it, so the bracket follows it, up to kTrackReach in
      // ln w. The value stays the local maximum the point started on, continuous in x.
      constexpr double kTrackReach = 4.0;  // ln w (a factor 55 in frequency)
      const double t = p.track, edge_tol = 1e-6 * t;
      // The bracket grows geometrically on the side where the maximiser sits on its edge
      // (widths t, 2t, 4t, ... beyond it), so following a peak a factor F away costs
      // O(log(ln F / t)) maximisations, not O(ln F / t).
      double lo = c - t, hi = c + t, step = t;
      while (hi - c <= kTrackReach && c - lo <= kTrackReach) {
        double a = 0.0, b = 0.0;
        if (hi - lw <= edge_tol) {
          a = hi;
          b = hi + step;
          hi = b;
        } else if (lw - lo <= edge_tol) {
          b = lo;
          a = lo - step;
          lo = a;
        } else {
          break;
        }
        step *= 2.0;
        double fn = 0.0;
        const double ln = brent_maximise(f, a, b, &fn, 1e-13);
        if (!(fn > fmax)) break;  // a flat or falling continuation: the edge was the maximum
        lw = ln;
        fmax = fn;
      }
    }
    w = std::exp(lw);
  }
  if (at) *at = w;
  return response_db(loop, p.kind, w, grad);
}

double Problem::pole_peak_db(const ClosedLoop& loop, double* grad, double* at) const {
  return pole_peak_db(loop, closed_loop_roots(loop), grad, at);
}

double Problem::pole_peak_db(const ClosedLoop& loop, const std::vector<cplx>& roots, double* grad, double* at,
                             double xtol) const {
  double best = -INFINITY, best_w = 0.0;
  for (const cplx& r : roots) {
    const double wp = r.imag(), sg = std::abs(r.real());
    if (!(wp > 0.0) || !(sg < 0.2 * wp)) continue;
    const double half = std::max(5.0 * sg, 2e-3 * wp);
    double fmax = 0.0;
    const double w = brent_maximise([&](double v) { return gain_db(loop, v, nullptr); }, std::max(0.5 * wp, wp - half),
                                    wp + half, &fmax, xtol);
    if (fmax > best) {
      best = fmax;
      best_w = w;
    }
  }
  if (at) *at = best_w;
  if (grad && std::isfinite(best)) gain_db(loop, best_w, grad);
  return best;
}

Abscissa Problem::abscissa(const ClosedLoop& loop, bool with_grad) const {
  return abscissa(loop, closed_loop_roots(loop), with_grad);
}

Abscissa Problem::abscissa(const ClosedLoop& loop, const std::vector<cplx>& roots, bool with_grad) const {
  Abscissa a;
  if (roots.empty()) throw NumericalError("tuning: the characteristic polynomial has no roots");
  a.value = -INFINITY;
  for (const cplx& r : roots)
    if (r.real() > a.value || (r.real() == a.value && r.imag() > a.pole.imag())) {
      a.value = r.real();
      a.pole = r;
    }
  if (a.pole.imag() < 0) a.pole = std::conj(a.pole);
  if (!with_grad) return a;

  const cplx p = a.pole;
  const auto& d = loop.design();
  const std::size_t N = d.resonances.size();
  const bool res = loop.has_resonance();
  cplx cd, dcd, cn, dcn;
  loop.cd_polynomial().eval_with_derivative(p, cd, dcd);
  loop.cn_polynomial().eval_with_derivative(p, cn, dcn);
  // Rd, Rn and their s-derivatives from the factors (7).
  std::vector<cplx> rd(N), rn(N);
  cplx Rd(1.0), Rn(1.0), dRd(0.0), dRn(0.0);
  for (std::size_t i = 0; i < N; ++i) {
    rd[i] = quadratic_factor(p, d.resonances[i].zeta_d, d.resonances[i].omega);
    rn[i] = quadratic_factor(p, d.resonances[i].zeta_n, d.resonances[i].omega);
  }
  auto prod_except = [](const std::vector<cplx>& f, std::size_t skip) {
    cplx r(1.0);
    for (std::size_t j = 0; j < f.size(); ++j)
      if (j != skip) r *= f[j];
    return r;
  };
  if (res) {
    for (std::size_t i = 0; i < N; ++i) {
      Rd *= rd[i];
      Rn *= rn[i];
      dRd += (2.0 * p + d.resonances[i].zeta_d) * prod_except(rd, i);
      dRn += (2.0 * p + d.resonances[i].zeta_n) * prod_except(rn, i);
    }
  }
  const cplx dGc = res ? dRd * cd + Rd * dcd + dRn * cn + Rn * dcn : dcd;

  // dCd/dw_o at p: Cd is a polynomial of degree n_o + m in w_o (the l_k are), so the
  // derivative of its interpolant on 2K+1 >= n_o+m+1 symmetric nodes is exact.
  const int M = loop.order_observer();
  const int K = (M + 1) / 2;
  const double w0 = d.omega_o, h = 0.1 * w0;
  cplx dcd_dwo(0.0);
  for (int j = -K; j <= K; ++j) {
    if (j == 0) continue;
    // Derivative at 0 of the Lagrange basis polynomial of node j on nodes -K..K:
    // L_j'(0) = (1/t_j) prod_{l != j, l != 0} (-t_l)/(t_j - t_l).
    double wj = 1.0 / j;
    for (int l = -K; l <= K; ++l)
      if (l != j && l != 0) wj *= static_cast<double>(-l) / static_cast<double>(j - l);
    ObserverDesign dj = d;
    dj.omega_o = w0 + h * j;
    const ClosedLoop lj(loop.structure(), dj);
    dcd_dwo += wj * lj.terms(p).Cd;
  }
  dcd_dwo /= h;

  a.grad.assign(dimension(), 0.0);
  auto dre = [&](cplx dG) { return (-dG / dGc).real(); };
  a.grad[0] = dre((res ? Rd : cplx(1.0)) * dcd_dwo) * w0;
  for (std::size_t i = 0; i < N; ++i) {
    a.grad[1 + i] = dre(p * prod_except(rn, i) * cn) * d.resonances[i].zeta_n;
    a.grad[1 + N + i] = dre(p * prod_except(rd, i) * cd) * d.resonances[i].zeta_d;
  }
  return a;
}

}  // namespace rgeso::tuning
