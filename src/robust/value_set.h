// Value sets of the family Gc(s, w) = Rd(s, w) Cd(s) + Rn(s, w) Cn(s) (54), (61) over
// a box of resonance frequencies (53), and the bounds that certify zero exclusion (56)
// on whole frequency intervals.
//
// Conventions: v is the evaluation frequency (s = j v, rad/s, v >= 0); w_i are the
// resonance frequencies of the family (rad/s), q_i = w_i^2. Gc is multilinear in q, so
// by the mapping theorem (57) conv Gc(jv, Q) = conv Gc(jv, Q_vertices); a box in w is
// a box in q with the same vertices. Values are normalised by the nominal member's
// value Gc(jv, w0) (docs/robust.md): a complex scaling per v that maps hulls to hulls
// and keeps the origin. Vertex k of a box takes w_i = hi_i when bit i of k is set.
#pragma once

#include <vector>

#include "algebra/polynomial.h"
#include "observer/loop.h"

namespace rgeso::robust {

// (53): w_i in [lo_i, hi_i].
struct FrequencyBox {
  std::vector<double> lo, hi;  // rad/s, 0 < lo_i <= hi_i
  std::size_t size() const { return lo.size(); }
  std::size_t vertex_count() const { return std::size_t{1} << lo.size(); }
  std::vector<double> vertex(std::size_t k) const;
  std::vector<double> centre() const;
  // Halves along dimension i (at the midpoint in w).
  std::pair<FrequencyBox, FrequencyBox> split(std::size_t i) const;
  // Throws InvalidArgument unless 0 < lo_i <= hi_i, finite, sizes equal.
  void validate() const;
};

// Normalised vertex values at one frequency with their error bounds.
struct VertexValues {
  double v = 0.0;
  std::vector<cplx> value;   // Gc(jv, vertex k) / Gc(jv, w0)
  std::vector<double> error; // bound on the rounding error of value[k] (absolute)
};

class ValueSetEvaluator {
 public:
  // `loop` supplies Cd, Cn, zeta_n, zeta_d (fixed over the family); `nominal` = w0.
  ValueSetEvaluator(const ClosedLoop& loop, std::vector<double> nominal);

  std::size_t dimension() const { return zeta_n_.size(); }
  const std::vector<double>& nominal() const { return nominal_; }

  // Gc(jv, w) from the factors (quadratic_factor) and Cd(jv), Cn(jv); *rel_error gets
  // a bound on its relative rounding error.
  cplx value(double v, const std::vector<double>& w, double* rel_error = nullptr) const;
  // Gc(s, w) multiplied out (ascending powers): for pole computations and coefficient bounds.
  Polynomial polynomial(const std::vector<double>& w) const;

  // All 2^N vertex values of `box` at v, normalised by the nominal member.
  VertexValues vertex_values(double v, const FrequencyBox& box) const;

 private:
  struct Factors;
  std::vector<double> zeta_n_, zeta_d_, nominal_;
  Polynomial cd_, cn_, cd_abs_, cn_abs_;
};

// Bound on |d/dv log Gc(jv)| for v in [a, b] from the roots p_r of Gc:
// |sum_r 1/(jv - p_r)| <= sum_r 1/dist(p_r, j[a, b]). Infinite when a root is within
// `root_tolerance * max(1, |p|)` of the segment.
double log_derivative_bound(const std::vector<cplx>& roots, double a, double b, double root_tolerance = 1e-9);
// The same for the second derivative: |d^2/dv^2 log Gc(jv)| = |sum_r (jv - p_r)^-2|
// <= sum_r 1/dist(p_r, j[a, b])^2.
double second_log_derivative_bound(const std::vector<cplx>& roots, double a, double b, double root_tolerance = 1e-9);

// Low-frequency certificate from the constant term: with c_j(w) the coefficients of
// Gc(s, w), zero is excluded for every v in [0, v_lo] and every member of the box if
// sum_{j>=1} max_vertex |c_j| v^j <= safety * min_vertex |c_0| and every vertex's c_0
// has the same sign (c_0 is multilinear, so its extremes over the box are at vertices).
// Returns v_lo (0 when the constant terms do not share a sign or vanish).
double constant_term_bound(const std::vector<Polynomial>& vertex_polys, double safety = 0.5);

// High-frequency certificate from the leading terms (g0 = Gc_0, the nominal member's
// polynomial; polys = the vertices' Gc_k): with Delta_k = Gc_k - Gc_0,
// |Gc(jv, w)/Gc(jv, w0) - 1| <= [sum_j max_k |Delta_k,j| v^(j-D)] / [|c0_D| - sum_{j<D} |c0_j| v^(j-D)]
// for every member (|multilinear| peaks at a vertex), and the right side decreases in
// v, so the family's values stay in a disc of radius < 1 about 1 for every v >= v_hi.
// Returns the smallest v_hi found (doubling from `start`) at which the bound is <= `bound`,
// or +inf when none up to 1e15.
double leading_term_bound(const Polynomial& g0, const std::vector<Polynomial>& polys, double start,
                          double bound = 0.5);

}  // namespace rgeso::robust
