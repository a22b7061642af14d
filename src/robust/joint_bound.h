// The joint bound (docs/robust.md, "The joint bound"): zero exclusion on a piece
// (frequency interval [a, b], t-box T) that keeps all resonant factors together.
//
// With s = jv each factor s^2 + zeta s + w_i^2 equals v (t_i + j zeta), t_i = (w_i^2 -
// v^2) / v, so Gc(jv, w) = v^N P(v, t) with
//   P(v, t) = Cd(jv) A(t) + Cn(jv) B(t),  A = prod_i (t_i + j zeta_d,i),  B = prod_i (t_i + j zeta_n,i).
// For fixed v, P is multilinear in t, so its values over T lie in the hull of its 2^N
// values at T's vertices (mapping theorem in t); for fixed t, P depends on v only through
// Cd(jv) and Cn(jv), which carry no resonance: |p(jv) - p(jc)| <= h max_[a,b] |p'(jv)| <=
// h sum_k k |p_k| b^(k-1) (c the midpoint, h the half-width). The piece excludes zero
// when the hull at c separates the origin (direction u, margin m) by more than that
// variation plus a rounding allowance. Unlike the factor bound (which adds the ranges of
// the factors independently), the hull keeps the resonances together: what pieces need
// where two lightly damped ranges overlap.
#pragma once

#include <cmath>
#include <vector>

#include "observer/loop.h"
#include "robust/factor_bound.h"

namespace rgeso::robust {

struct JointResult {
  bool excluded = false;  // zero excluded on the whole piece
  // The claim when excluded: Re(conj(direction) P(v, t)) / scale >= clearance > 0 for
  // every v in [a, b] and t in T (clearance = margin - variation - rounding allowance).
  double clearance = -INFINITY;
  cplx direction = 0.0;
  double scale = 1.0;                // |Cn(jc)| prod_i s_i (the values' normaliser, > 0)
  std::vector<cplx> vertex_values;   // P(c, t_k) / scale at T's 2^N vertices (bit i: t_i.hi)
};

class JointBound {
 public:
  explicit JointBound(const ClosedLoop& loop);
  // N <= 16 resonances; an empty t-interval (no members) counts as excluded.
  JointResult evaluate(double a, double b, const std::vector<Range>& t) const;

 private:
  Polynomial cd_, cn_;
  std::vector<double> zd_, zn_;
};

}  // namespace rgeso::robust
