// Every change of a disturbance's frequency and how the loop followed it (docs/implementation.md,
// "Every change"). Frequencies in rad/s, times in s, traces sampled at t_k = k T.
//
// Definitions (the report's simulation.disturbances[i].changes[]):
// - a change is a step (the schedule's value jumps at time_s; with interpolation step) or a
//   ramp (the value moves linearly from time_s to end_s; interpolation linear); a first
//   frequency other than the one the estimator starts from is a step at 0.
// - its interval runs from time_s up to the next change's time_s (excluded) or the run's end.
// - in band at sample k: |w_use[k] - w_true[k]| <= tolerance * w_true[k].
// - settled: the interval's last sample is in band. settling_time_s = t[k*] - time_s, k* the
//   first sample of the interval from which every sample to the interval's end is in band
//   ("within the tolerance and staying there"); none when not settled.
// - max_lag (ramps only): max over the samples of [time_s, end_s] of
//   |w_use - w_true| / w_true (a fraction, like the tolerance).
// - attenuation_db (when settled): 20 log10(RMS residual / RMS d) over [t[k*], interval end].
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "algebra/enum_names.h"
#include "simulation/options.h"

namespace rgeso::simulation {

enum class ChangeKind { step,
                        ramp };
// Its names, in the order messages list them (algebra/enum_names.h: the one table).
inline constexpr EnumName<ChangeKind> kChangeKindNames[] = {{ChangeKind::step, "step"}, {ChangeKind::ramp, "ramp"}};
constexpr const auto& enum_names(ChangeKind) { return kChangeKindNames; }
inline std::string to_string(ChangeKind v) { return enum_name(kChangeKindNames, v); }

struct Change {
  double time_s = 0.0;  // s; when the true frequency starts to move
  double end_s = 0.0;   // s; when it stops (time_s for a step)
  double from = 0.0;    // rad/s
  double to = 0.0;      // rad/s
  ChangeKind kind = ChangeKind::step;

  // Its report keys (io/result_fields.h).
  template <class A>
  void visit(A& a) {
    a("time_s", time_s, "when the true frequency starts to move", "s");
    a("end_s", end_s, "when it stops (time_s for a step)", "s");
    a("from", from, "the true frequency before", "rad/s");
    a("to", to, "after", "rad/s");
    a("kind", kind, "step or ramp");
  }
};

// The changes of a schedule, in time order; `start_frequency` is the frequency the
// estimator (and the controller) start from.
std::vector<Change> schedule_changes(const DisturbanceSignal& s, double start_frequency);

struct ChangeFigures {
  Change change;
  bool settled = false;
  std::optional<double> settling_time_s;  // s, from change.time_s
  std::optional<double> max_lag;          // 1; ramps only
  std::optional<double> attenuation_db;   // dB; when settled

  // Its report keys (the report's simulation.disturbances[i].changes[i]): the change's, then
  // the figures.
  template <class A>
  void visit(A& a) {
    a.flatten(change);
    a("settling_time_s", settling_time_s,
      "from time_s until the frequency in use stays within the settling band (null when not settled before the next "
      "change)",
      "s");
    a("settled", settled, "in the band at the end of the change's interval");
    a("max_lag", max_lag, "ramps: the worst |w_use - w_true| / w_true over the ramp (null for steps)");
    a("attenuation_db", attenuation_db,
      "20 log10(RMS residual / RMS d) from settling to the next change (null when not settled)", "dB");
  }
};

// The figures of each change (see the definitions above) from traces of equal length:
// sample times t, the true frequency, the frequency in use, the residual and the
// disturbance at the plant input. Throws InvalidArgument on traces of unequal length.
std::vector<ChangeFigures> measure_changes(const std::vector<Change>& changes, const std::vector<double>& t,
                                           const std::vector<double>& true_frequency,
                                           const std::vector<double>& in_use, const std::vector<double>& residual,
                                           const std::vector<double>& disturbance, double tolerance);

}  // namespace rgeso::simulation
