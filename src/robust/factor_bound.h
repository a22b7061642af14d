// The factor bound: a certificate of zero exclusion (56) on a whole frequency interval
// and a whole box at once, from the factored form of the family (docs/robust.md,
// "Factor bound").
//
// For s = j v, v > 0, write Gc = Rd Cd + Rn Cn = Cn Rn (1 + H) with
//   H(v, w) = (Cd / Cn)(j v) * prod_i mu_i(t_i),   mu(t) = (t + j zeta_d) / (t + j zeta_n),
//   t_i = (w_i^2 - v^2) / v,
// since each factor s^2 + zeta s + w^2 at s = j v equals v (t + j zeta).
// Gc(jv, w) = 0 needs |Cd Rd| = |Cn Rn| and arg(Cd Rd) - arg(Cn Rn) = pi (mod 2 pi), so
// an enclosure of log|H| and of a continuous branch of arg H over the set excludes zero
// when log|H| < 0 everywhere, or > 0 everywhere, or the arg interval holds no odd
// multiple of pi. Each mu_i depends on (v, w_i) only through t_i, and its range over a
// t-interval is exact (monotone pieces with known turning points). Cd, Cn enter through
// their roots, each enclosed in a disc that provably holds it (Smith's theorem), which
// gives exact ranges of log|jv - z| and arg(jv - z) per disc.
//
// Conventions: v in rad/s; t in rad/s; logarithms natural; angles in radians. A "t-box"
// holds one t-interval per resonance; the members it stands for at frequency v are the
// w with w_i^2 = v (t_i + v), t_i in the interval (intersected with the family's box).
#pragma once

#include <vector>

#include "algebra/polynomial.h"
#include "observer/loop.h"

namespace rgeso::robust {

struct Range {
  double lo = 0.0, hi = 0.0;
  bool empty() const { return !(lo <= hi); }
  double width() const { return hi - lo; }
  double mid() const { return 0.5 * (lo + hi); }
};

// A disc that holds `multiplicity` roots of a polynomial (counted with multiplicity).
struct RootDisc {
  cplx centre;
  double radius = 0.0;
  int multiplicity = 1;
};

// Inclusion discs for every root of p (Smith 1970, from Gerschgorin's theorem): with
// approximations z_i of the n roots, the discs |z - z_i| <= n |p(z_i)| / |a_n prod_{j!=i}
// (z_i - z_j)| hold every root, and a connected group of k discs holds exactly k roots;
// overlapping discs are merged into one disc with the group's multiplicity. |p(z_i)|
// includes Higham's bound on the rounding of its evaluation. Exact zero roots (trailing
// zero coefficients) get radius 0. Degree < 1: no discs.
std::vector<RootDisc> root_discs(const Polynomial& p);

// Enclosures of log|p(jv)| and of a continuous branch of arg p(jv) for v in [a, b], from
// p's leading coefficient and root discs. `arg_valid` is false (and log.lo = -inf) when a
// disc meets the segment j[a, b] (p may vanish there).
struct PolarRange {
  Range log;
  Range arg;
  bool arg_valid = true;
};
PolarRange polynomial_range(double leading, const std::vector<RootDisc>& discs, double a, double b);

// Exact range of log|mu(t)| and arg mu(t) for t in [t.lo, t.hi] (zeta_d, zeta_n > 0).
PolarRange resonant_factor_range(Range t, double zeta_d, double zeta_n);

// t = (q - v^2) / v over v in [a, b] and q in [q_lo, q_hi]: [q_lo/b - b, q_hi/a - a],
// widened outward by the rounding of its evaluation.
Range t_range(double q_lo, double q_hi, double a, double b);

// How far the enclosure of H is from allowing H = -1 (radians or natural-log units):
// positive when zero is excluded (max of the magnitude and the angle clearances),
// negative (or -inf) otherwise.
double exclusion_slack(const PolarRange& h);

class FactorBound {
 public:
  explicit FactorBound(const ClosedLoop& loop);

  std::size_t dimension() const { return zeta_d_.size(); }
  // Usable: Cd and Cn are non-zero polynomials (so their root discs describe them).
  bool usable() const { return usable_; }
  // Enclosure of H over v in [a, b] and the t-box `t` (one interval per resonance).
  PolarRange enclose(double a, double b, const std::vector<Range>& t) const;
  // exclusion_slack of enclose(a, b, t); +inf when some t-interval is empty (no members).
  double slack(double a, double b, const std::vector<Range>& t) const;

  // Margin below which slack() is not trusted: rounding of the sums of the ranges.
  static constexpr double kSlackTolerance = 1e-10;

 private:
  std::vector<double> zeta_d_, zeta_n_;
  std::vector<RootDisc> cd_discs_, cn_discs_;
  double cd_lead_ = 1.0, cn_lead_ = 1.0;
  bool usable_ = false;
};

}  // namespace rgeso::robust
