// The options of the low-order DOB (the config section "dob", docs/dob.md), declared
// once through visit(): the harmonic model (omega, tau, alpha), the estimator pole R,
// the rank tolerance, and the optional nominal controller and simulation of the
// DC-motor study (Section 4.2). Units: rad/s, s; the plant is in plant.state_space.
#pragma once

#include <optional>
#include <vector>

#include "algebra/fields.h"
#include "dob/plant.h"

namespace rgeso::dob {

// A rule for a number that must be negative.
inline Rule negative() {
  Rule r;
  r.hi = 0.0;
  r.hi_open = true;
  return r;
}

// The nominal control (37): u_r = -K x_hat + k_0 int (r - y_t) dt with y_t one measured
// output; K and k_0 place the poles of the nominal loop with its integrator at the roots
// of gamma(s), the product of the given factors (degree n + 1). Single-input plants.
struct ControllerOptions {
  std::vector<std::vector<double>> characteristic;  // factors of gamma(s), descending powers
  int tracked_output = 0;                           // index of y_t in y

  template <class Archive>
  void visit(Archive& a) {
    a("characteristic", characteristic,
      "gamma(s) of (38) as a list of factors, each in descending powers of s (product of degree n + 1, Hurwitz)", "",
      any_value().required().non_empty());
    a("tracked_output", tracked_output, "index of the measured output that follows the reference (0 = y_1)", "",
      at_least(0));
  }
};

// d(t) = bias + sum_k amplitudes[k] sin(omega_k (t - start)) for t >= start, 0 before.
struct DisturbanceSignal {
  double bias = 0.5;                    // d_0
  std::vector<double> amplitudes{1.0};  // one per omega
  double start = 0.6;                   // s

  template <class Archive>
  void visit(Archive& a) {
    a("bias", bias, "constant part d_0 of d(t)");
    a("amplitudes", amplitudes, "sine amplitude at each omega (one per omega)");
    a("start", start, "time the disturbance is switched on", "s", at_least(0));
  }
};

// The comparison of Section 4.2.3: the true plant driven by the nominal control with the
// proposed DOB (prop), the PIO (42) and the full-model observer (43).
// The most steps a time-response run records (steps / record_every + 1): each is a row
// of dob_traces.csv per method and a point of its plots.
inline constexpr double kMaxRecordedSteps = 100000;

struct TimeResponseOptions {
  StateSpaceForm plant;                   // the true plant (same u, d and y as the nominal one)
  std::vector<double> velocity_true;      // row of the true plant's state giving the velocity
  std::vector<double> velocity_estimate;  // row of the nominal state x giving the velocity
  double reference = 5.0;                 // theta* (constant)
  double duration = 1.2;                  // s
  double step = 1e-5;                     // s, the fixed step
  int record_every = 10;                  // store every k-th step
  double observer_pole = -1000.0;         // every pole of the PIO and FM-Obs. observers
  DisturbanceSignal disturbance;

  template <class Archive>
  void visit(Archive& a) {
    a.section("plant", plant, "the true plant {A, B, C, F} (same u, d, y as plant.state_space)",
              any_value().required());
    a("velocity_true", velocity_true, "row r with velocity = r x_true (empty: no velocity error)");
    a("velocity_estimate", velocity_estimate, "row r with velocity estimate = r x_hat (nominal coordinates)");
    a("reference", reference, "constant reference of the tracked output (theta* = 5)");
    a("duration", duration, "simulated time", "s", above(0));
    a("step", step, "fixed step of the exact (matrix-exponential) discretisation", "s", above(0));
    a("record_every", record_every, "store every k-th step in the traces", "", in(1, 1000000));
    a("observer_pole", observer_pole, "every pole of the PIO (42) and FM-Obs. (43) observers", "rad/s", negative());
    a.section("disturbance", disturbance, "d(t) of the simulation");
  }
};

struct DobOptions {
  std::vector<double> omega;     // rad/s, one per harmonic (empty: bias only)
  double tau = 0.0;              // s, (5)
  std::vector<double> alpha;     // alpha_0 .. alpha_{p-1} (empty: (lambda + 1)^p)
  std::optional<double> R;       // R = R I_w (default -1 / tau)
  double rank_tolerance = 1e-9;  // relative SVD tolerance of every rank decision
  std::optional<ControllerOptions> controller;
  std::optional<TimeResponseOptions> simulation;

  template <class Archive>
  void visit(Archive& a) {
    a.per_disturbance("omega", omega,
                      "harmonic frequencies of d (a number or a list; [] = bias only); model order p = 2 N + 1",
                      "rad/s", above(0).distinct());
    a("tau", tau, "tau of (5)", "s", above(0).required());
    a("alpha", alpha, "alpha_0 .. alpha_{p-1} of (5), lambda^p + ... + alpha_0 Hurwitz (default: (lambda + 1)^p)", "",
      above(0));
    a("R", R, "R = R I_w of (15b): the number R, or the w x w matrix R I_w (default -1 / tau, Section 3.2)", "1/s",
      negative().identity_form());
    a("rank_tolerance", rank_tolerance, "singular values below this times the largest count as zero", "",
      in_open(0, 1));
    a.section("controller", controller, "nominal control (37)-(38), for the loop analysis and the simulation");
    a.section("simulation", simulation, "the comparison of Section 4.2.3 (needs controller)");
  }
  void validate() const { check_fields(*this, "dob"); }
};

}  // namespace rgeso::dob
