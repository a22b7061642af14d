// What `rgeso-tune simulate` runs (docs/implementation.md, "The adaptive loop in
// simulation"): the duration, how the plant is integrated, the disturbances' schedules,
// the measurement noise, the reference step, the ANF in the loop and the fixed-design
// comparison run. The controller's sampling frequency, method and delay are those of
// the `implementation` section.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "algebra/enum_names.h"
#include "algebra/fields.h"
#include "estimation/anf.h"

namespace rgeso::simulation {

// zoh: the plant discretised exactly by zero-order hold at the controller's T (the
// disturbance is sampled and held with the input); continuous: matrix-exponential
// sub-steps of T / substeps, the control input held over the sample and the
// disturbance held over each sub-step (evaluated at the sub-step's midpoint).
enum class PlantMode { zoh,
                       continuous };
// Its names, in the order messages list them (algebra/enum_names.h: the one table).
inline constexpr EnumName<PlantMode> kPlantModeNames[] = {{PlantMode::zoh, "zoh"}, {PlantMode::continuous, "continuous"}};
constexpr const auto& enum_names(PlantMode) { return kPlantModeNames; }
inline std::string to_string(PlantMode v) { return enum_name(kPlantModeNames, v); }

// How a disturbance's frequency moves between its schedule points: held until the next
// time (step) or linear in time (drift).
enum class Interpolation { step,
                           linear };
// Its names, in the order messages list them (algebra/enum_names.h: the one table).
inline constexpr EnumName<Interpolation> kInterpolationNames[] = {{Interpolation::step, "step"}, {Interpolation::linear, "linear"}};
constexpr const auto& enum_names(Interpolation) { return kInterpolationNames; }
inline std::string to_string(Interpolation v) { return enum_name(kInterpolationNames, v); }

// The controller of the loop: the discrete RGESO controller of the implementation section,
// or Landau's indirect adaptive BSF loop on the bsf section's design (bsf_loop.h).
enum class LoopController { rgeso,
                            bsf };
// Its names, in the order messages list them (algebra/enum_names.h: the one table).
inline constexpr EnumName<LoopController> kLoopControllerNames[] = {{LoopController::rgeso, "rgeso"}, {LoopController::bsf, "bsf"}};
constexpr const auto& enum_names(LoopController) { return kLoopControllerNames; }
inline std::string to_string(LoopController v) { return enum_name(kLoopControllerNames, v); }

// The BSF loop's redesigns: at every ANF sample whose estimate moved (adaptive), or when an
// estimate moved by more than the threshold from the last design's (self-tuning).
enum class BsfRedesign { adaptive,
                         self_tuning };
// Its names, in the order messages list them (algebra/enum_names.h: the one table).
inline constexpr EnumName<BsfRedesign> kBsfRedesignNames[] = {{BsfRedesign::adaptive, "adaptive"}, {BsfRedesign::self_tuning, "self_tuning"}};
constexpr const auto& enum_names(BsfRedesign) { return kBsfRedesignNames; }
inline std::string to_string(BsfRedesign v) { return enum_name(kBsfRedesignNames, v); }

// Above this many samples (duration_s / T) a simulation is refused (bad input): 10^7
// samples of a few doubles each are already ~1 GB of time series.
inline constexpr double kMaxSamples = 1e7;

// One disturbance d_i(t) = amplitude sin(phi_i(t)), phi_i' = w_i(t), phi_i(0) = phase,
// added to the plant input (where G_d^y sees it).
struct DisturbanceSignal {
  double amplitude = 1.0;            // plant-input units
  double phase = 0.0;                // rad; phi_i(0)
  std::vector<double> times;         // s; schedule times, increasing, the first 0 (empty: the nominal frequency)
  std::vector<double> frequencies;   // rad/s; w_i at each time, inside [min, max] of disturbances[i]
  Interpolation interpolation = Interpolation::step;

  template <class Archive>
  void visit(Archive& a) {
    a("amplitude", amplitude, "amplitude of d_i, added to the plant input", "plant input", at_least(0));
    a("phase", phase, "phase phi_i(0)", "rad", any_value());
    a("times", times, "schedule times, increasing from 0 (empty: constant nominal frequency)", "s", at_least(0));
    a("frequencies", frequencies, "w_i at each schedule time, inside the disturbance's [min, max]", "rad/s", above(0));
    a("interpolation", interpolation, "step: w_i held until the next time; linear: a drift between the points");
  }
};

struct SimulationOptions {
  LoopController controller = LoopController::rgeso;  // the loop simulated
  double duration_s = 1.0;                    // s; simulated time
  PlantMode plant = PlantMode::zoh;           // plant integration
  int substeps = 20;                          // continuous: sub-steps per sample
  std::vector<DisturbanceSignal> disturbances;  // one per disturbance of the config (empty: nominal, amplitude 1)
  double noise_std = 0.0;                     // standard deviation of white noise added to the measured y
  std::uint64_t seed = 1;                     // noise generator seed
  double reference_time = 0.0;                // s; time of the reference step
  double reference_value = 0.0;               // value of the reference after the step
  bool anf = true;                            // estimate the frequencies and retune the sections
  estimation::Method anf_method = estimation::Method::rlm;  // estimator (parameters: the `anf` section)
  bool supervision = true;                    // clamp the estimates into [min, max] (46)
  double retune_threshold = 1e-6;             // relative change of an estimate that calls set_frequency
  BsfRedesign redesign = BsfRedesign::adaptive;  // controller bsf: when the YK redesign runs
  double redesign_threshold = 0.002;          // 1; controller bsf, self_tuning: relative move that redesigns
  bool fixed_comparison = true;               // also run the fixed (design-frequency) controller
  double window_s = 0.0;                      // s; attenuation window at the end (0: the last 20 % of the run)
  double settling_tolerance = 0.01;           // 1; settling band: |w_in_use - w| <= tolerance w

  template <class Archive>
  void visit(Archive& a) {
    a("controller", controller,
      "rgeso: the discrete controller of the implementation section; bsf: Landau's indirect adaptive BSF loop on "
      "the bsf section's design (its f_s)");
    a("duration_s", duration_s, "simulated time; at most 1e7 samples of the controller's T", "s",
      above(0).required());
    a("plant", plant, "zoh: exact ZOH at T; continuous: matrix-exponential sub-steps with the input held");
    a("substeps", substeps, "continuous plant: sub-steps per sample", "", in(1, 1000).note("an integer from 1 to 1000"));
    a.list("disturbances", disturbances, "one per disturbance of the config, in its order (empty: nominal, amplitude 1)");
    a("noise_std", noise_std, "standard deviation of the white noise on the measured y", "y", at_least(0));
    a("seed", seed, "seed of the noise generator (splitmix64 + Box-Muller)", "", at_least(0));
    a.group("reference", "the reference step", [&](auto& g) {
      g("time", reference_time, "time of the step", "s", at_least(0));
      g("value", reference_value, "value after the step", "y", any_value());
    });
    a.group("anf", "the frequency estimator in the loop (its parameters: the config's anf section)", [&](auto& g) {
      g("enabled", anf, "estimate the frequencies from the observer's disturbance estimate and retune");
      g("method", anf_method, "estimator");
      g("supervision", supervision,
        "the ANF's supervision (46) inside [min, max]; the frequency applied to the controller is clamped to it always");
      g("retune_threshold", retune_threshold, "relative change of an estimate that calls set_frequency", "1",
        at_least(0));
      g("redesign", redesign,
        "controller bsf: adaptive = a YK redesign at every ANF sample whose estimate moved; self_tuning = when one "
        "moved by more than redesign_threshold");
      g("redesign_threshold", redesign_threshold, "controller bsf, self_tuning: relative move of an estimate that "
        "redesigns", "1", above(0));
    });
    a("fixed_comparison", fixed_comparison, "also run the controller fixed at the design frequencies");
    a("window_s", window_s, "attenuation window at the end of the run; 0: the last 20 %", "s", at_least(0));
    a("settling_tolerance", settling_tolerance, "settling band of a frequency estimate, relative to the true frequency",
      "1", in_open(0, 1));
  }

  // The declared rules; throws InvalidArgument("simulation.<key>", rule).
  void validate() const { check_fields(*this, "simulation"); }
};

}  // namespace rgeso::simulation
