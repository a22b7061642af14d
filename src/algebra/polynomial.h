// Real polynomials in one variable.
// Convention: coefficients are stored in ASCENDING powers, c[k] multiplies s^k
// (configs use descending powers, as MATLAB/Octave; convert with from_descending).
#pragma once

#include <complex>
#include <vector>

namespace rgeso {

using cplx = std::complex<double>;

class Polynomial {
 public:
  Polynomial() = default;
  explicit Polynomial(std::vector<double> ascending);
  static Polynomial from_descending(const std::vector<double>& descending);
  static Polynomial constant(double c) { return Polynomial({c}); }
  static Polynomial monomial(int power, double c = 1.0);
  // prod_k (s - r_k) for the given roots (complex roots must come in conjugate pairs).
  static Polynomial from_roots(const std::vector<cplx>& roots, double leading = 1.0);

  // Degree after dropping exact trailing zeros; -1 for the zero polynomial.
  int degree() const;
  bool is_zero() const { return degree() < 0; }
  double leading() const;
  const std::vector<double>& coefficients() const { return c_; }
  std::vector<double> descending() const;
  double operator[](int k) const { return k < static_cast<int>(c_.size()) ? c_[static_cast<std::size_t>(k)] : 0.0; }

  // Horner evaluation. Only for low-degree factors or as a cross-check: quantities
  // reported in dB come from factored/structured evaluation (docs/numerics.md).
  cplx operator()(cplx s) const;
  double operator()(double s) const;
  // p(j w) in real arithmetic: Horner in -w^2 on the even and odd coefficients.
  cplx at_jw(double w) const;
  // Value and derivative at s.
  void eval_with_derivative(cplx s, cplx& p, cplx& dp) const;

  Polynomial derivative() const;
  // p(alpha t) as a polynomial in t.
  Polynomial scaled(double alpha) const;
  Polynomial shifted_up(int k) const;  // s^k p(s)

  Polynomial operator+(const Polynomial& o) const;
  Polynomial operator-(const Polynomial& o) const;
  Polynomial operator*(const Polynomial& o) const;
  Polynomial operator*(double a) const;
  Polynomial& operator+=(const Polynomial& o);

  // All complex roots, each repeated root as many times as its multiplicity: eigenvalues
  // of the balanced companion matrix of the polynomial in the scaled variable t = s/alpha
  // (alpha from the coefficient magnitudes), each polished by Newton steps that are
  // accepted only when they reduce |p|; then repeated roots are recognised
  // (root_clusters) and returned as one polished value each, real when the cluster is
  // closed under conjugation. Throws NumericalError when the eigen solver fails.
  std::vector<cplx> roots() const;

  // The distinct roots with their multiplicities. A group of nearby computed roots is
  // taken for one root of multiplicity k when its spread is explained by rounding: the
  // roots of p + dp with |dp| at the evaluation error of p lie within
  // (k! |dp| / |p^(k)(c)|)^(1/k) of a k-fold root c. The centroid c (accurate where the
  // single roots are not: the errors of a k-fold root cancel in the mean) is polished by
  // Newton steps on p^(k-1), which has c as a simple root.
  struct RootCluster {
    cplx value;
    int multiplicity = 1;
  };
  std::vector<RootCluster> root_clusters() const;

  // r refined by Newton steps on p evaluated in extended precision (long double), each
  // accepted only when it reduces |p|: for a simple root, within a few units of double's
  // rounding of the root of p itself (the approximation inclusion_radii certifies best).
  cplx polished_root(cplx r) const;

  // Isolating radii of approximations z_1..z_N of the N = degree roots (pairwise
  // distinct): the disk |s - z_i| <= r_i holds exactly one root, or r_i = +inf when no
  // disk is found. From Gerschgorin's theorem on diag(z) - W 1^T (its characteristic
  // polynomial is p / leading) with the Weierstrass corrections W_i = p(z_i) / (leading
  // prod_{j != i} (z_i - z_j)), row and column i scaled by t (t = N - 1, else 1): a disk
  // of radius |W_i| (1 + (N - 1) / t) about z_i disjoint from the others' radii
  // |W_k| (N - 1 + t) holds one root. |p(z_i)| is bounded above for its rounding (evaluated
  // in extended precision) and the
  // products are taken in logarithms (no overflow for roots many decades apart). +inf
  // for every root when z does not have N distinct finite entries.
  std::vector<double> inclusion_radii(const std::vector<cplx>& z) const;

 private:
  void trim();
  std::vector<double> c_;
};

// Multiplies out prod_i p_i.
Polynomial product(const std::vector<Polynomial>& factors);

}  // namespace rgeso
