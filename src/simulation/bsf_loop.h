// Landau's indirect adaptive BSF loop in simulation (Airimitoaie and Landau 2014, Figs. 1-2;
// docs/implementation.md, "The indirect adaptive BSF loop"): the plant z^-d B / A (the BSF's
// discretisation, input disturbance held over each sample like `simulate`'s zoh plant), the
// RST controller u = -(R / S) y of src/bsf, an ANF fed the disturbance observer
// w = A y - z^-d B u (= z^-d B d: the disturbance, filtered by the plant's numerator), and
// a Youla-Kucera redesign (bsf::yk_design, the central controller kept) at the estimated
// frequencies at every sample (adaptive) or when an estimate moved by more than a
// threshold from the last design's (self-tuning).
// Conventions: src/bsf (ascending powers of z^-1), rad/s, s; attenuation over the window
// = 10 log10(sum_i |y at w_i|^2 / sum_i |d at w_i|^2), amplitudes by least squares on
// sin, cos and a quadratic in time at the final true frequencies (the closed loop keeps
// the plant's slow pole, whose transient would swamp an RMS figure).
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "bsf/design.h"
#include "estimation/anf.h"
#include "observer/spec.h"
#include "simulation/changes.h"
#include "simulation/options.h"

namespace rgeso::simulation {

struct BsfLoopRun {
  std::vector<double> y, u;
  std::vector<std::vector<double>> frequency;  // per disturbance: the BSF frequency in use at k
  std::size_t redesigns = 0;
  double redesign_time_us = 0.0;               // mean wall time of one YK redesign
  double attenuation_db = 0.0;                 // over the window, from the amplitudes at w_i
  bsf::RstController controller;               // the last one in use
  std::vector<double> final_frequency;
};

struct BsfLoopResult {
  double sample_time = 0.0;
  std::vector<double> t, disturbance;
  std::vector<std::vector<double>> true_frequency;
  double window_start = 0.0;
  BsfLoopRun adaptive, fixed;                  // fixed: the design at the config's frequencies throughout
  std::vector<std::vector<ChangeFigures>> changes;  // adaptive run
};

// `o` is the bsf section with `frequencies` = the design frequencies (the start) and
// `highest`; `l` is simulate's options (controller bsf: duration, disturbances, noise,
// seed, redesign and its threshold, the ANF's method and supervision, window, settling
// tolerance); the ANF's sample time is replaced by the plant's. Throws InvalidArgument for
// schedules as simulate's check() does, NumericalError when the loop diverges.
BsfLoopResult simulate_bsf(const bsf::DiscretePlant& plant, const bsf::BsfOptions& o,
                           const std::vector<Disturbance>& ranges, const SimulationOptions& l,
                           const estimation::AnfOptions& anf);

}  // namespace rgeso::simulation
