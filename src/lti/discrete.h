// Discrete-time models and the discretisation of continuous ones: the matrix
// exponential, zero-order hold (exact for piecewise-constant inputs) and Tustin with
// optional prewarping. Discrete transfer functions are polynomials in z^-1 stored in
// ascending powers (c[k] multiplies z^-k), with den[0] = 1.
#pragma once

#include <Eigen/Dense>

#include <vector>

#include "algebra/polynomial.h"
#include "lti/frequency_response.h"
#include "lti/state_space.h"

namespace rgeso {

// x[k+1] = A x[k] + B u[k], y[k] = C x[k] + D u[k], sample time T (seconds).
struct DiscreteStateSpace {
  Eigen::MatrixXd A, B, C, D;
  double sample_time = 0.0;
  int states() const { return static_cast<int>(A.rows()); }
  // C (z I - A)^-1 B + D, input column j, output row i.
  cplx transfer(cplx z, int input = 0, int output = 0) const;
  // Every input-output pair at once, C (z I - A)^-1 B + D (outputs x inputs), one LU.
  Eigen::MatrixXcd transfer_matrix(cplx z) const;
  // The response at z = exp(j w T).
  cplx frequency_response(double w, int input = 0, int output = 0) const;
};

// num(z^-1) / den(z^-1), both in ascending powers of z^-1, den[0] = 1.
struct DiscreteTransferFunction {
  Polynomial num, den;
  double sample_time = 0.0;
  // The value at a point z (evaluated in x = z^-1).
  cplx at_z(cplx z) const;
  // The response at z = exp(j w T).
  cplx frequency_response(double w) const;
};

// e^M by scaling and squaring with a Pade approximant (Eigen's MatrixFunctions).
Eigen::MatrixXd matrix_exponential(const Eigen::MatrixXd& M);

// Zero-order hold of x' = A x + B u: A_d = e^{A T}, B_d = int_0^T e^{A s} ds B, from one
// exponential of the augmented matrix [[A, B], [0, 0]] T; C and D unchanged.
DiscreteStateSpace zoh(const StateSpace& sys, double sample_time);

// Zero-order hold of G(s) = num(s) / den(s) (ascending powers of s, proper). The
// denominator is prod_i (1 - e^{p_i T} z^-1) over the poles p_i of G (exact pole map);
// the numerator is interpolated from the ZOH state-space response at deg(den) + 1 points
// of the unit circle, offset from z = +-1 (a discrete Fourier transform, which is
// unitary and so loses no digits).
DiscreteTransferFunction zoh(const Polynomial& num, const Polynomial& den, double sample_time);

// Tustin (bilinear) map s = c (1 - z^-1) / (1 + z^-1), with c = 2 / T, or with
// prewarping at w_p > 0: c = w_p / tan(w_p T / 2), so that G_d(e^{j w_p T}) = G(j w_p)
// exactly. Requires 0 <= w_p < pi / T. num and den in ascending powers of s, proper.
DiscreteTransferFunction tustin(const Polynomial& num, const Polynomial& den, double sample_time,
                                double prewarp_frequency = 0.0);

// The Tustin constant c of the map above (validates T and w_p).
double tustin_constant(double sample_time, double prewarp_frequency = 0.0);

// A state-space realisation of num(z^-1) / den(z^-1) (den[0] != 0): with m the larger
// degree, z^m num / z^m den in the controllable canonical form of z (A the companion
// matrix of the monic z^m den / den[0] with ones on its superdiagonal, B = e_m, D = the
// direct term num[0] / den[0]). States: m.
DiscreteStateSpace realisation(const DiscreteTransferFunction& g);

// The roots in z of p(z^-1) (ascending powers of z^-1): the roots of z^n p(1/z), n = deg p;
// a root at x = z^-1 = 0 of p has no finite z and is not returned.
std::vector<cplx> z_roots(const Polynomial& p);

// Tustin of a state space with the map s = c (z - 1) / (z + 1), c = tustin_constant(T,
// w_p): with M = (I - A / c)^-1, A_d = M (I + A / c), B_d = (2 / c) M B, C_d = C M,
// D_d = D + C M B / c, so that C_d (z I - A_d)^-1 B_d + D_d = G(c (z - 1) / (z + 1)).
// Throws NumericalError when I - A / c is singular (a pole at s = c).
DiscreteStateSpace tustin(const StateSpace& sys, double sample_time, double prewarp_frequency = 0.0);

// The frequency grid of a discrete-time response, [w_lo, pi / T]: make_grid of the
// features below the Nyquist frequency (features at or above it dropped), clipped at
// pi / T, which is always the last point.
std::vector<double> discrete_grid(const std::vector<FrequencyFeature>& features, double sample_time,
                                  const GridOptions& opt = {});

}  // namespace rgeso
