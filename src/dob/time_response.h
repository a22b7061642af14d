// The comparison of Section 4.2.3 (Figs 4-6): the true plant under the nominal control
// (37) with each observer of Table 2 (prop, pio, fm_obs), a constant reference and the
// disturbance d(t) = bias + sum_k a_k sin(omega_k (t - start)) switched on at `start`.
// The closed loop and the disturbance generator form one autonomous linear system,
// stepped exactly by its matrix exponential at the fixed step (lti/discrete.h): no
// integration error, only rounding. Times in s.
#pragma once

#include <vector>

#include "dob/controllers.h"

namespace rgeso::dob {

struct TimeResponseRun {
  Method method = Method::prop;
  int observer_order = 0;
  bool stable = false;                                              // the closed loop with the true plant
  std::vector<double> t, y, velocity, velocity_estimate, d_hat, u;  // every record_every-th step
  // After the disturbance starts (t >= start), e = y_t - reference:
  double peak_error = 0.0, rms_error = 0.0;
  // Velocity estimate error (NaN without velocity rows).
  double peak_velocity_error = 0.0, rms_velocity_error = 0.0;
  // |e| at each omega_k: the amplitude of e's Fourier component over the whole periods of
  // omega_k in the second half of [start, duration] (NaN when no whole period fits).
  std::vector<double> harmonic_residual;
  template <class A>
  void visit(A& a) {  // report keys (io/result_fields.h); not the traces
    a("method", method, "the controller simulated (prop, pio, fm_obs)");
    a("observer_order", observer_order, "its observer's order");
    a("stable", stable, "the closed loop with the true plant is stable");
    a("peak_error", peak_error, "max |y_t - reference| after the disturbance starts");
    a("rms_error", rms_error, "its RMS");
    a("peak_velocity_error", peak_velocity_error, "max velocity-estimate error (null without velocity rows)");
    a("rms_velocity_error", rms_velocity_error, "its RMS");
    a("harmonic_residual", harmonic_residual, "|e| at each omega_k (null when no whole period fits)");
  }
};

struct TimeResponse {
  double step = 0.0;
  std::vector<TimeResponseRun> runs;  // prop, pio, fm_obs
  // b / b_hat of the true plant against the nominal one: the ratio of the first non-zero
  // Markov parameters C_t A^k B of the tracked output (NaN when they differ in k).
  double true_b_ratio = 0.0;
  template <class A>
  void visit(A& a) {  // report keys (io/result_fields.h)
    a("step", step, "the integration step", "s");
    a("true_b_ratio", true_b_ratio, "b / b_hat of the true plant (null when the Markov parameters differ in k)");
    a.list("runs", runs, "one per controller");
  }
};

// InvalidArgument at dob.simulation.* for a true plant of other sizes, rows of the wrong
// length, a start that is not a whole number of steps, or an amplitude list that does
// not match omega.
TimeResponse time_response(const DobDesign& design, const ControllerOptions& controller, const TimeResponseOptions& o);

}  // namespace rgeso::dob
