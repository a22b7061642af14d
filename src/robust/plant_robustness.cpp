#include "robust/plant_robustness.h"

#include <cmath>
#include <random>
#include <sstream>

#include "algebra/errors.h"

namespace rgeso::robust {

namespace {


// Pade polynomial P(x) = sum_k (2n-k)! n! / ((2n)! k! (n-k)!) x^k; exp(-x) ~ P(-x)/P(x).
std::vector<double> pade_coefficients(int n) {
  std::vector<double> c(static_cast<std::size_t>(n) + 1);
  c[0] = 1.0;
  for (int k = 1; k <= n; ++k)
    c[static_cast<std::size_t>(k)] = c[static_cast<std::size_t>(k - 1)] * (n - k + 1) / (static_cast<double>(k) * (2 * n - k + 1));
  return c;
}

}  // namespace

void PlantPerturbationOptions::validate() const { check_fields(*this, "robust.plant_perturbation"); }

void DelayOptions::validate() const {
  check_fields(*this, "robust");
  if (!(relative_tolerance > 0.0 && relative_tolerance < 0.1))
    throw InvalidArgument("robust.delay.relative_tolerance", "must be in (0, 0.1), got " + format_value(relative_tolerance));
  if (!(check_fraction > 0.0 && check_fraction < 0.5))
    throw InvalidArgument("robust.delay.check_fraction", "must be in (0, 0.5), got " + format_value(check_fraction));
}

PlantPerturbationResult plant_monte_carlo(const ClosedLoop& loop, const PlantPerturbationOptions& opt) {
  opt.validate();
  const LoopStructure& st = loop.structure();
  const std::vector<double> num0 = st.plant_num.coefficients(), den0 = st.plant_den.coefficients();
  // Perturbed coefficients: all of num, den without its leading coefficient.
  const std::size_t P = num0.size() + den0.size() - 1;
  PlantPerturbationResult r;
  r.fraction = opt.fraction;
  r.seed = opt.seed;
  auto evaluate = [&](const std::vector<double>& d) {
    LoopStructure s = st;
    std::vector<double> n = num0, dd = den0;
    for (std::size_t i = 0; i < n.size(); ++i) n[i] *= 1.0 + d[i];
    for (std::size_t i = 0; i + 1 < dd.size(); ++i) dd[i] *= 1.0 + d[n.size() + i];
    s.plant_num = Polynomial(n);
    s.plant_den = Polynomial(dd);
    const ClosedLoopPoles p = closed_loop_poles(ClosedLoop(s, loop.design()), opt.poles);
    r.worst_spectral_abscissa = std::max(r.worst_spectral_abscissa, p.spectral_abscissa);
    if (p.stable) {
      ++r.stable;
    } else {
      ++r.unstable;
      if (!r.first_unstable) r.first_unstable = PerturbedPlant{n, dd, p.spectral_abscissa};
    }
  };
  if (opt.corners && P <= 12 && opt.fraction > 0.0) {
    for (std::size_t k = 0; k < (std::size_t{1} << P); ++k) {
      std::vector<double> d(P);
      for (std::size_t i = 0; i < P; ++i) d[i] = (k >> i) & 1u ? opt.fraction : -opt.fraction;
      evaluate(d);
      ++r.corners;
    }
  }
  std::mt19937_64 rng(opt.seed);
  std::uniform_real_distribution<double> u(-opt.fraction, opt.fraction);
  for (int s = 0; s < opt.samples; ++s) {
    std::vector<double> d(P);
    for (double& x : d) x = u(rng);
    evaluate(d);
    ++r.samples;
  }
  return r;
}

bool delayed_loop_stable(const ClosedLoop& loop, double tau, int pade_order, double stability_tolerance) {
  if (!(tau >= 0.0) || !std::isfinite(tau)) throw InvalidArgument("robust.delay.tau", "must be finite and non-negative, got " + format_value(tau));
  const auto& st = loop.structure();
  const Polynomial den = loop.controller_denominator() * st.plant_den;
  const Polynomial nm = loop.controller_numerator() * st.plant_num;
  const std::vector<double> c = pade_coefficients(pade_order);
  std::vector<double> pp(c.size()), pm(c.size());
  double tk = 1.0;
  for (std::size_t k = 0; k < c.size(); ++k) {
    pp[k] = c[k] * tk;                  // P(s tau)
    pm[k] = (k % 2 ? -1.0 : 1.0) * pp[k];  // P(-s tau)
    tk *= tau;
  }
  const Polynomial g = den * Polynomial(pp) + nm * Polynomial(pm);
  for (const cplx& p : g.roots())
    if (!(p.real() < -stability_tolerance * std::max(1.0, std::abs(p)))) return false;
  return true;
}

DelayResult delay_tolerance(const ClosedLoop& loop, const DelayOptions& opt) {
  opt.validate();
  DelayResult r;
  r.pade_order = opt.pade_order;
  r.delay_margin_s = loop_margins(loop).delay_margin_s;
  if (!delayed_loop_stable(loop, 0.0, opt.pade_order)) {
    r.delay_tolerance_s = 0.0;
    return r;
  }
  // Bracket: from the delay margin if known (else 1e-6 s), doubling until unstable.
  double lo = 0.0, hi = r.delay_margin_s ? 2.0 * *r.delay_margin_s : 1e-6;
  int guard = 0;
  while (delayed_loop_stable(loop, hi, opt.pade_order) && guard++ < 60) {
    lo = hi;
    hi *= 2.0;
  }
  if (guard > 60) return r;  // stable for every delay tried: no finite tolerance found
  while (hi - lo > opt.relative_tolerance * hi) {
    const double mid = 0.5 * (lo + hi);
    (delayed_loop_stable(loop, mid, opt.pade_order) ? lo : hi) = mid;
  }
  r.delay_tolerance_s = lo;
  if (r.delay_margin_s) {
    r.stable_below = delayed_loop_stable(loop, *r.delay_margin_s * (1.0 - opt.check_fraction), opt.pade_order);
    r.unstable_above = !delayed_loop_stable(loop, *r.delay_margin_s * (1.0 + opt.check_fraction), opt.pade_order);
  }
  return r;
}

}  // namespace rgeso::robust
