// The adaptive loop in simulation (docs/implementation.md, "The adaptive loop in
// simulation"): plant (exact ZOH or matrix-exponential sub-steps), the discrete
// controller (ControllerStepper), disturbances whose frequencies step or drift inside
// their ranges at the plant input, noise on the measured y, a reference step, and the ANF
// fed with the observer's disturbance estimate calling set_frequency.
//
// Definitions (the report's figures):
// - residual e_d[k] = y[k] - y_r[k], y_r the response of the fixed design to the reference
//   alone (no disturbance, no noise): what the disturbances and the noise leave in y.
// - attenuation over the window [t_end - W, t_end] (W = window_s, or 20 % of the run):
//   20 log10(RMS e_d / RMS d) with d = sum_i d_i the disturbance at the plant input; for
//   one steady sinusoid and a fixed design this is 20 log10 |G_d^y(e^{j w T})|.
// - settling time of estimate i: from the last change of its true frequency (the last
//   schedule time) to the first sample after which the frequency in use stays within
//   settling_tolerance * w_i(t) of the true one until the end; none when the last sample
//   is outside the band.
// - every change (step or ramp) of each true frequency: simulation/changes.h.
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <vector>

#include "estimation/anf.h"
#include "implementation/controller.h"
#include "observer/loop.h"
#include "observer/spec.h"
#include "simulation/changes.h"
#include "simulation/options.h"

namespace rgeso::simulation {

// w_i(t) and phi_i(t) = phase + int_0^t w_i of a disturbance signal (nominal: the
// frequency when the schedule is empty).
double schedule_frequency(const DisturbanceSignal& s, double nominal, double t);
double schedule_phase(const DisturbanceSignal& s, double nominal, double t);
// The time of the last change of w_i (0 for a constant frequency).
double last_change(const DisturbanceSignal& s);

// The disturbances' schedules (both controllers): a list of the wrong length, times and
// frequencies of different lengths, not increasing, not from 0, a frequency outside
// [min, max] of its disturbance. Throws InvalidArgument naming simulation.disturbances.<i>.
void check_schedules(const SimulationOptions& o, const std::vector<Disturbance>& ranges);

// Throws InvalidArgument naming simulation.<key> (or implementation.sampling_frequency_hz)
// for: more than kMaxSamples samples (duration_s), a disturbance list of the wrong length,
// a schedule with times and frequencies of different lengths, not increasing, not from 0,
// a frequency outside [min, max] of its disturbance, a window longer than the run, a
// Nyquist frequency pi / T at or below a disturbance's max, and a loop whose resonances
// are not one per disturbance.
// and an ANF sample time whose Nyquist frequency is at or below a disturbance's max.
void check(const SimulationOptions& o, const std::vector<Disturbance>& ranges, const ClosedLoop& loop, double sample_time,
           const estimation::AnfOptions& anf);

// The ANF runs every M = max(1, round(anf.sample_time / T)) controller samples (its dT =
// M T), fed the mean of the disturbance estimate over those M samples (an
// integrate-and-dump: the notch widths (1 - gamma) / dT of Table 1 need a dT far above a
// servo's T); the sections are retuned after each of its updates.
std::size_t anf_decimation(const estimation::AnfOptions& anf, double sample_time);

// The disturbances at the samples t_k = k T, k = 0 .. n - 1: t, their sum d and the true
// frequency of each (true_frequency[i][k]) from the signals' schedules about the ranges'
// nominal frequencies.
void sample_disturbances(const std::vector<DisturbanceSignal>& signals, const std::vector<Disturbance>& ranges,
                         double T, std::size_t n, std::vector<double>& t, std::vector<double>& d,
                         std::vector<std::vector<double>>& true_frequency);

// The first sample of the measuring window: the last window_s seconds (0: the last fifth
// of duration_s), at least one sample, of n samples at T.
std::size_t window_first_sample(std::size_t n, double window_s, double duration_s, double T);

// The loop's frequency estimator: `method` with `anf` run at `sample_time` (its own
// supervision flag replaced by `supervision`), started at `start` [rad/s] and supervised
// within the ranges' [min, max].
std::unique_ptr<estimation::FrequencyEstimator> loop_estimator(estimation::Method method, estimation::AnfOptions anf,
                                                               double sample_time, bool supervision,
                                                               const std::vector<double>& start,
                                                               const std::vector<Disturbance>& ranges);

struct Run {
  std::vector<double> y, u;                     // true y[k] (no noise), u[k]
  std::vector<double> residual;                 // y - y_r
  std::vector<double> disturbance_estimate;     // f_hat[k] / b0
  std::vector<std::vector<double>> frequency;   // per resonance: the frequency in use at k
  std::size_t retunes = 0;                      // set_frequency calls
  double rms_residual = 0.0;                    // over the window
  double attenuation_db = 0.0;                  // 20 log10(rms_residual / rms_disturbance)
  std::vector<std::optional<double>> settling_time;  // s, per disturbance (adaptive run)
  std::vector<double> final_frequency;          // the frequency in use at the end
};

struct Result {
  double sample_time = 0.0;
  std::size_t samples = 0;
  std::vector<double> t, r, disturbance;        // d[k] = sum_i d_i(kT)
  std::vector<std::vector<double>> true_frequency;  // per disturbance
  std::vector<double> change_time;              // per disturbance: last change of w_i
  double window_start = 0.0, window_end = 0.0;  // s
  double rms_disturbance = 0.0;                 // over the window
  std::optional<Run> adaptive;                  // with the ANF (anf.enabled)
  std::optional<Run> fixed;                     // the design's frequencies throughout
  // rms_residual(adaptive) / rms_residual(fixed), when both ran.
  std::optional<double> residual_ratio;
  // Per disturbance, every change of its frequency and how the adaptive run followed it
  // (simulation/changes.h; empty without the adaptive run).
  std::vector<std::vector<ChangeFigures>> changes;
  // Every estimate settled before window_start and every change settled (adaptive run).
  bool settled_before_window = false;
};

// The estimator's parameters come in `anf` (its dT: anf_decimation; supervision and
// bounds are set here from `o` and `ranges`). check() first.
Result simulate(const ClosedLoop& loop, const implementation::DiscreteController& controller,
                const std::vector<Disturbance>& ranges, const SimulationOptions& o,
                const estimation::AnfOptions& anf);

}  // namespace rgeso::simulation
