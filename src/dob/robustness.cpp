#include "dob/robustness.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "algebra/errors.h"

namespace rgeso::dob {
namespace {

Polynomial d_tau(const HarmonicModel& h) {
  Polynomial d = Polynomial::monomial(1);
  for (double w : h.omega) d = d * Polynomial({(h.tau * w) * (h.tau * w), 0.0, 1.0});
  return d;
}

Polynomial delta(const HarmonicModel& h) {
  std::vector<double> c = h.alpha;
  c.push_back(1.0);
  return Polynomial(c);
}

// The real and imaginary parts of q(j nu) as polynomials in nu.
void split_on_axis(const Polynomial& q, Polynomial& re, Polynomial& im) {
  std::vector<double> r(q.coefficients().size(), 0.0), i(q.coefficients().size(), 0.0);
  for (std::size_t k = 0; k < q.coefficients().size(); ++k) {
    const double c = q.coefficients()[k];
    switch (k % 4) {
      case 0: r[k] = c; break;
      case 1: i[k] = c; break;
      case 2: r[k] = -c; break;
      default: i[k] = -c; break;
    }
  }
  re = Polynomial(r);
  im = Polynomial(i);
}

}  // namespace

Polynomial a_sigma_polynomial(const HarmonicModel& h, double rho) {
  return delta(h) * rho - d_tau(h) * (rho - 1.0);
}

Matrix a_sigma(const HarmonicModel& h, double rho) {
  const int p = h.order;
  Vector t(p);
  for (int i = 0; i < p; ++i) t(i) = std::pow(h.tau, i);
  const Matrix fast = h.A_delta - (rho - 1.0) * h.B_delta * h.C_delta;
  return h.tau * t.asDiagonal() * fast * t.cwiseInverse().asDiagonal();
}

BRatioRange b_ratio_range(const HarmonicModel& h) {
  const Polynomial D = d_tau(h), E = delta(h) - D;
  Polynomial er, ei, dr, di;
  split_on_axis(E, er, ei);
  split_on_axis(D, dr, di);
  std::vector<double> crossings;
  if (er.degree() > 0) {
    for (const cplx& r : er.roots()) {
      const double nu = r.real();
      if (!(nu > 0.0) || std::abs(r.imag()) > 1e-9 * std::abs(r)) continue;
      const double e = ei(nu);
      if (e == 0.0) continue;
      const double rho = -di(nu) / e;
      if (rho > 0.0 && std::isfinite(rho)) crossings.push_back(rho);
    }
  }
  BRatioRange out;
  out.lo = 0.0;
  out.hi = std::numeric_limits<double>::infinity();
  for (double rho : crossings) {
    if (rho < 1.0) out.lo = std::max(out.lo, rho);
    if (rho > 1.0) out.hi = std::min(out.hi, rho);
  }
  return out;
}

BRatioRange routh_28(const HarmonicModel& h) {
  if (h.order != 3) throw InvalidArgument("dob.omega", "(28) is the case of one harmonic (p = 3)");
  const double a0 = h.alpha[0], a1 = h.alpha[1], a2 = h.alpha[2];
  const double k = (h.tau * h.omega[0]) * (h.tau * h.omega[0]);
  // alpha_2 (rho (alpha_1 - k) + k) > alpha_0.
  BRatioRange r{0.0, std::numeric_limits<double>::infinity()};
  const double slope = a2 * (a1 - k), rhs = a0 - a2 * k;
  if (slope > 0.0) r.lo = std::max(0.0, rhs / slope);
  else if (slope < 0.0) r.hi = rhs / slope;
  return r;
}

std::optional<std::string> b_ratio_not_applicable(const Plant& plant, double rank_tolerance) {
  if (plant.m() != 1) return std::string("the plant has ") + std::to_string(plant.m()) + " inputs (Section 3 is single-input)";
  Matrix BF(plant.n(), 2);
  BF << plant.B, plant.F;
  if (numerical_rank(BF, rank_tolerance) != 1) return std::string("F is not parallel to B (the disturbance is not matched)");
  return std::nullopt;
}

}  // namespace rgeso::dob
