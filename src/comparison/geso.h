// Comparison of the RGESO with the GESO_1..4 of (62) (Piao et al. 2024, Sec. 6.3):
// GESO bandwidths from (66), margins and f_s (Table 6), noise amplification of G_n^u
// (Fig. 8) and the G_r^y bandwidth (Fig. 7).
//
// Conventions: rad/s, dB (20 log10), degrees; noise enters on the measured y (and, through
// y' = s y, on y'), so |G_n^u| grows like |K s| at high frequency: its asymptotic gain is
// reported as the gain of G_n^u / s.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "observer/analysis.h"
#include "observer/loop.h"
#include "observer/spec.h"

namespace rgeso::comparison {

// GESO_i of (62): i = 1 (n_o 0, m 1), 2 (1, 1), 3 (1, 2), 4 (1, 3).
struct GesoOrder {
  std::string name;
  int n_o = 0, m = 1;
};
std::vector<GesoOrder> paper_geso_orders();

constexpr double kNoiseBandMax = 1e5;  // rad/s: upper end of the band of the noise peak (Fig. 8)

// |G_n^u| at one frequency.
struct NoiseGain {
  double frequency = 0;  // rad/s
  double gain_db = 0;

  template <class A>
  void visit(A& a) {
    a("frequency", frequency, "w", "rad/s");
    a("gain_db", gain_db, "|G_n^u(jw)|", "dB");
  }
};

// The control effort's response to measurement noise, |G_n^u| (Fig. 8).
struct NoiseFigures {
  std::vector<NoiseGain> gain_db;   // at 1e3, 1e4, 1e5 rad/s
  double peak_db = 0;               // max |G_n^u| over (0, band_max]
  double peak_frequency = 0;
  double band_max = kNoiseBandMax;  // rad/s
  double derivative_gain_db = 0;    // 20 log10 lim |G_n^u(jw)| / w

  template <class A>
  void visit(A& a) {
    a.list("gain_db", gain_db, "|G_n^u| at 1e3, 1e4, 1e5 rad/s");
    a("peak_db", peak_db, "max |G_n^u| over (0, band_max]", "dB");
    a("peak_frequency", peak_frequency, "where", "rad/s");
    a("band_max", band_max, "upper end of the band of the peak", "rad/s");
    a("derivative_gain_db", derivative_gain_db, "20 log10 lim |G_n^u(jw)| / w", "dB");
  }
};

struct Comparison {
  std::string observer;  // GESO_1 .. GESO_4, RGESO
  LoopStructure structure;
  ObserverDesign design;
  LoopAnalysis analysis;                                 // poles, margins (Table 6), ||G_d^y||_inf
  double gdy_at_compare_db = 0;                          // |G_d^y| at the comparison frequency (66)
  double gry_bandwidth = 0;                              // rad/s, first w with |G_r^y| = |G_r^y(0)| - 3 dB (Fig. 7)
  NoiseFigures noise;                                    // |G_n^u| (Fig. 8)

  // Its report keys (io/result_fields.h) beside the margins and ||G_d^y||_inf in dB,
  // which io writes.
  template <class A>
  void visit(A& a) {
    a("observer", observer, "GESO_1 .. GESO_4 or RGESO");
    a("type", structure.observer, "geso or rgeso");
    a("plant_states", structure.n_o, "n_o");
    a("disturbance_states", structure.m, "m");
    a("omega_o", design.omega_o, "w_o (the GESOs': from (66))", "rad/s");
    a("stable", analysis.poles.stable, "every closed-loop pole in Re p < 0");
    a("spectral_abscissa", analysis.poles.spectral_abscissa, "max Re p", "rad/s");
    a("gdy_at_compare_db", gdy_at_compare_db, "|G_d^y| at comparison_frequency", "dB");
    a("gry_bandwidth", gry_bandwidth, "first w with |G_r^y| = |G_r^y(0)| - 3 dB (Fig. 7)", "rad/s");
    a.section("noise", noise, "|G_n^u|, the noise-to-input response (Fig. 8)");
  }
};

struct CompareResult {
  double compare_frequency = 0;     // w of (66): the largest disturbance frequency (range max)
  double compare_limit_db = 0;      // S of that disturbance
  std::vector<Comparison> entries;  // GESO_1..4, then RGESO

  // The report keys `compare` writes beside `comparison` (the entries): where the
  // observers are compared.
  template <class A>
  void visit(A& a) {
    a("comparison_frequency", compare_frequency, "where the observers' G_d^y are compared", "rad/s");
    a("comparison_limit_db", compare_limit_db, "the attenuation they are held to there", "dB");
  }
};

// The highest GESO bandwidth (66) is solved for.
constexpr double kMaxGesoBandwidth = 1e10;  // rad/s

// Bandwidth w_o of a GESO with `geso` structure solving (66) |G_d^y(j w)| = limit_db:
// the smallest w_o >= 1 rad/s from which the attenuation holds (log scan + Brent);
// nullopt when none up to kMaxGesoBandwidth.
std::optional<double> reachable_geso_bandwidth(const LoopStructure& geso, double w, double limit_db);
// The same, throwing NumericalError when there is none.
double geso_bandwidth(const LoopStructure& geso, double w, double limit_db);

// `rgeso` is the RGESO loop (tuned or the config's design); the GESOs share its plant,
// b0, n, q and gains. Needs a spec with attenuation_db.
CompareResult compare_observers(const ClosedLoop& rgeso, const std::vector<Disturbance>& disturbances,
                                const Spec& spec);

// The per-observer figures of any loop (used by compare_observers).
Comparison describe(const std::string& name, const ClosedLoop& loop, double compare_frequency);

}  // namespace rgeso::comparison
