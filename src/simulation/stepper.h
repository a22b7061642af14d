// The discrete RGESO controller run sample by sample (docs/implementation.md, "The
// adaptive loop in simulation"): the C++ twin of the generated controller_step and
// controller_set_frequency (core, one transposed-direct-form-II section per resonance,
// reference taps, the observer's delay line, the per-sample 2 x 2 loop), plus the
// observer's disturbance estimate f_hat that the ANF is fed with.
//
// f_hat = Q (s^n y - b0 u_a) with Q = (N_L + R) / (D_L + R) (docs/model.md). With
// eta = (s^n y - b0 u_a - rho) / D_L and rho = R eta (the controller's blocks),
// eta = e / (D_L + R) for e = s^n y - b0 u_a, hence f_hat = N_L eta + rho, where N_L is
// the part of D_L = (s + w_o)^(n_o+m) of degree below m. N_L eta is one more proper
// filter over D_L on the core's inputs (y, ..., y^(q-1), u_a, rho) (its degree is
// n - q + m <= n_o + m, the validity condition of the structure), discretised with the
// controller's method.
#pragma once

#include <cstddef>
#include <vector>

#include "implementation/controller.h"
#include "observer/loop.h"

namespace rgeso::simulation {

class ControllerStepper {
 public:
  // `c` is discretise(loop, ...) of the same loop.
  ControllerStepper(const ClosedLoop& loop, implementation::DiscreteController c);

  // One sample: r[k] and y[k], ..., y^(q-1)[k] (q values); returns u[k].
  double step(double r, const double* y);
  // Moves resonance i to w (rad/s), zeta_n and zeta_d kept: section i (and the predictor's
  // taps) recomputed by implementation::set_frequency (the closed forms of the generated
  // set_frequency), the state kept.
  // Throws InvalidArgument for i or w out of range.
  void set_frequency(std::size_t i, double w);

  // Of the last step: f_hat / b0 (the disturbance estimate in plant-input units), eta, rho.
  double disturbance_estimate() const { return fhat_ / c_.b0; }
  const implementation::DiscreteController& controller() const { return c_; }
  // Zero state, coefficients kept.
  void reset();

 private:
  void loop_coefficients();

  implementation::DiscreteController c_;
  DiscreteStateSpace nl_;  // N_L eta: inputs (y_0..y_{q-1}, u_a, rho), one output
  double dR_ = 0, m11_ = 1, m12_ = 0, m21_ = 0, m22_ = 1, det_ = 1;
  Eigen::VectorXd x_, xn_, w_;  // core state, scratch, core input
  Eigen::VectorXd xf_;          // state of nl_
  std::vector<double> s1_, s2_, r_past_, u_past_, v_past_;
  double fhat_ = 0.0;
};

}  // namespace rgeso::simulation
