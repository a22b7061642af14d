// The DOB-compensated loop (u = u_r - d_hat with the nominal control (37)) analysed with
// the tool's machinery: closed-loop poles, the margins at the plant input
// (lti/frequency_response.h), the disturbance-to-output response G_d^y and the
// controller's order. For the proposed DOB (analyse_dob_loop) and for any of the
// observers of controllers.h (analyse_observer_loop). Frequencies in rad/s.
#pragma once

#include <vector>

#include "dob/controllers.h"
#include "lti/frequency_response.h"

namespace rgeso::dob {

// The closed loop of a true plant (x_p' = A_p x_p + B_p u + F_p d, y = C_p x_p) with an
// observer-based controller: state [x_p; x_o; q] (q the integral of r - y_t), inputs r
// and d, output y_t.
struct ControlledLoop {
  Matrix A;
  Vector Br, Bd;
  RowVector Cy;
  // The loop broken at the plant input: v -> u_c (the controller's output with the plant
  // and the observer driven by v); L(s) = -u_c / v, so the closed loop is 1 / (1 + L).
  StateSpace open_at_input;
  int plant_states = 0, observer_states = 0;
};

ControlledLoop controlled_loop(const Plant& true_plant, const NominalGains& gains, const ObserverController& obs);

struct DobLoopAnalysis {
  Method method = Method::prop;
  std::vector<cplx> poles;  // closed-loop poles
  bool stable = false;      // every pole with Re p < -1e-9 max(1, |p|)
  double spectral_abscissa = 0.0;
  Margins margins;                       // of L at the plant input
  Response loop;                         // L(j w) at the plant input
  Response gdy;                          // G_d^y(j w): d -> y_t
  std::vector<Sample> gdy_samples;       // on the analysis grid (adaptive)
  Peak gdy_peak;                         // sup_w |G_d^y(j w)|
  std::vector<double> gdy_at_harmonics;  // |G_d^y(j omega_k)| (ratio; 0 for a perfect internal model)
  double gdy_dc = 0.0;                   // |G_d^y(0)|
  int observer_order = 0;
  int controller_order = 0;  // observer + the integrator of (37)
  NominalGains gains;
  // The report keys of its closed loop (io/result_fields.h); the rest is written beside
  // them by the report.
  template <class A>
  void visit(A& a) {
    a("stable", stable, "every pole with Re p < -1e-9 max(1, |p|)");
    a("spectral_abscissa", spectral_abscissa, "max Re p", "rad/s");
    a("poles", poles, "the closed-loop poles", "rad/s");
  }
};

// The loop of an observer-based controller designed on `nominal` and closed around
// `true_plant` (the nominal plant when null). `omega` (rad/s): the harmonics at which
// G_d^y is reported and which the frequency grid holds.
DobLoopAnalysis analyse_observer_loop(const Plant& nominal, const Plant* true_plant, const NominalGains& gains,
                                      const ObserverController& obs, const std::vector<double>& omega);

// The proposed DOB's loop: nominal_gains(design.plant, controller) with prop_observer.
DobLoopAnalysis analyse_dob_loop(const DobDesign& design, const ControllerOptions& controller,
                                 const Plant* true_plant = nullptr);

}  // namespace rgeso::dob
