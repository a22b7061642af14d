// Frequency grids, adaptive sampling, peaks and stability margins of a frequency
// response given as a callable w -> G(jw). Frequencies in rad/s, phases in degrees in
// results (radians inside), gains as ratios unless a name ends in _db.
#pragma once

#include <functional>
#include <optional>
#include <vector>

#include "algebra/polynomial.h"

namespace rgeso {

using Response = std::function<cplx(double)>;

// Where a response has structure: a natural frequency and, for a complex pair, the
// half-width of its resonance (|Re p| of the pole or zero; 0 for a corner).
struct FrequencyFeature {
  double omega = 0.0;
  double halfwidth = 0.0;
};

// Relative damping halfwidth/omega up to which a pair counts as lightly damped: its
// resonance is narrow enough (at most ~0.6 omega wide) to need points of its own.
constexpr double kLightDamping = 0.3;
inline bool lightly_damped(const FrequencyFeature& f) {
  return f.halfwidth > 0.0 && f.halfwidth <= kLightDamping * f.omega;
}

// Grid points closer than this (relative) are one point: two copies of one natural
// frequency an ulp apart would otherwise defeat the three-point peak test.
constexpr double kGridMergeTolerance = 1e-10;

struct GridOptions {
  int points_per_decade = 50;     // base log-spaced density
  double decades_beyond = 2.0;    // the grid spans [min feature, max feature] widened by this many decades
  double max_phase_step_deg = 10.0;  // adaptive refinement: max phase change between neighbours
  double max_gain_step_db = 1.0;     // adaptive refinement: max gain change between neighbours
  int max_points = 200000;        // refinement budget (exceeding it throws NumericalError)
};

// Log-spaced base grid over the features' span widened by decades_beyond, plus each
// feature's natural frequency w (and w (1 +- 0.05)), plus a dense local grid around
// every lightly damped feature; no point outside the base grid's span; points closer
// than kGridMergeTolerance merged.
std::vector<double> make_grid(const std::vector<FrequencyFeature>& features, const GridOptions& opt = {});

struct Sample {
  double w;
  cplx g;
};

// Evaluates g on the grid and bisects (in log w) every interval whose phase or gain
// changes more than the options allow, so that no crossing or peak hides between points.
std::vector<Sample> sample_adaptive(const Response& g, const std::vector<double>& grid, const GridOptions& opt = {});

struct Peak {
  double gain = 0.0;        // max |G(jw)| (ratio)
  double frequency = 0.0;   // rad/s where it occurs (0 or +inf allowed for limits)
  double grid_max = 0.0;    // largest sampled |G|; never exceeds `gain`
};

// Supremum of |G(jw)| over w in [0, inf): samples closer than kGridMergeTolerance are
// taken as one; every bracket (w_{i-1}, w_{i+1}) whose interior sample is not lower than
// its ends (to a relative 1e-12) is refined by Brent's maximiser in log w; the ends use
// G(0), the last sample and, when given, the limit |G(j inf)| (frequency +inf when that
// limit is the supremum).
Peak peak_gain(const Response& g, const std::vector<Sample>& samples, std::optional<double> at_infinity = {});

// The result structs below declare their report keys in visit() (io/result_fields.h).
struct GainCrossing {
  double frequency = 0.0;        // rad/s, |L| = 1
  double phase_margin_deg = 0.0; // 180 + arg L, wrapped into (-180, 180]
  bool tangential = false;       // |L| touches 1 without crossing
  template <class A>
  void visit(A& a) {
    a("frequency", frequency, "where |L| = 1", "rad/s");
    a("phase_margin_deg", phase_margin_deg, "180 + arg L, wrapped into (-180, 180]", "deg");
    a("tangential", tangential, "|L| touches 1 without crossing");
  }
};

struct PhaseCrossing {
  double frequency = 0.0;      // rad/s, L on the negative real axis
  double gain_margin_db = 0.0; // -20 log10 |L|
  bool tangential = false;
  template <class A>
  void visit(A& a) {
    a("frequency", frequency, "where L is on the negative real axis", "rad/s");
    a("gain_margin_db", gain_margin_db, "-20 log10 |L|", "dB");
    a("tangential", tangential, "L touches the negative real axis without crossing");
  }
};

struct Margins {
  std::vector<GainCrossing> gain_crossings;
  std::vector<PhaseCrossing> phase_crossings;
  // Reported values (MATLAB's conventions, docs/margins.md); empty when undefined.
  std::optional<double> gain_margin_db;         // phase crossing whose GM is nearest 0 dB
  std::optional<double> gain_margin_frequency;
  std::optional<double> phase_margin_deg;       // gain crossing with the smallest |PM|
  std::optional<double> crossover_frequency;    // W_c of that crossing
  std::optional<double> delay_margin_s;         // min_k PM_k / W_k with PM_k in [0, 360)
  std::optional<double> sampling_frequency_hz;  // W_c / pi ("Shannon" f_s of the paper)
  template <class A>
  void visit(A& a) {
    a("gain_margin_db", gain_margin_db, "the phase crossing's GM nearest 0 dB (null = infinite: no phase crossing)", "dB");
    a("gain_margin_frequency", gain_margin_frequency, "where", "rad/s");
    a("phase_margin_deg", phase_margin_deg, "the gain crossing's PM of smallest magnitude (null: no gain crossing)", "deg");
    a("crossover_frequency", crossover_frequency, "W_c of that crossing", "rad/s");
    a("delay_margin_s", delay_margin_s, "min over the gain crossings of PM_k / W_k, PM_k in [0, 360)", "s");
    a("sampling_frequency_hz", sampling_frequency_hz, "W_c / pi, the paper's sampling rule", "Hz");
    a.list("gain_crossings", gain_crossings, "every gain crossing (docs/margins.md)");
    a.list("phase_crossings", phase_crossings, "every phase crossing");
  }
};

// Symmetric disk margin (docs/margins.md): alpha = 1/||S - 1/2||_inf with S = 1/(1 + L).
// The loop stays stable for every multiplicative perturbation f = (1 + alpha d/2)/(1 - alpha d/2),
// |d| <= 1, in particular for the real gains [gain_low, gain_high] and the phases +-phase.
struct DiskMargin {
  double alpha = 0.0;
  double gain_low_db = 0.0;   // 20 log10 (1 - alpha/2)/(1 + alpha/2); -inf when alpha >= 2 (to 1e-12)
  double gain_high_db = 0.0;  // 20 log10 (1 + alpha/2)/(1 - alpha/2); +inf when alpha >= 2
  double phase_deg = 0.0;     // 2 atan(alpha/2)
  double frequency = 0.0;     // rad/s where |S - 1/2| peaks (0 or +inf for its limits)
  template <class A>
  void visit(A& a) {
    a("alpha", alpha, "1/||S - 1/2||_inf, the symmetric disk margin (0 for an unstable loop)");
    a("gain_low_db", gain_low_db, "lower end of the gains it tolerates (null = infinite, alpha >= 2)", "dB");
    a("gain_high_db", gain_high_db, "upper end (null = infinite, alpha >= 2)", "dB");
    a("phase_deg", phase_deg, "the phases it tolerates, 2 atan(alpha/2)", "deg");
    a("frequency", frequency, "where |S - 1/2| peaks (null: the limit at infinity)", "rad/s");
  }
};

// The gain interval and phase of a disk margin alpha >= 0 (a = 0: no margin, 0 dB, 0 deg).
DiskMargin disk_margin_from_alpha(double alpha, double frequency);

// alpha from the peak of |S(jw) - 1/2| over [0, inf): S sampled adaptively on `grid`, the
// peak refined as by peak_gain; `at_infinity` is lim |S(jw) - 1/2| as w -> inf (1/2 for
// a strictly proper L). Meaningful for a stable closed loop only (the caller's check).
DiskMargin disk_margin(const Response& sensitivity, const std::vector<double>& grid, double at_infinity,
                       const GridOptions& opt = {});

// L(s) ~ gain s^(-integrators) as s -> 0 (integrators < 0: zeros at the origin).
struct LowFrequencyAsymptote {
  int integrators = 0;
  double gain = 1.0;  // real, non-zero
};

// All crossings of the loop response, each refined to full precision (Brent on
// log|L| and on sin(arg L) in log w), from adaptive samples. A run of samples on an
// event (|L| = 1, or sin arg L = 0) that touches either end of the samples is not a
// crossing. With `low`, the samples are first extended downwards (by decades) until the
// lowest one is in the asymptotic regime of L and on the asymptote's side of |L| = 1, so
// that no crossing can lie below it (docs/margins.md); throws NumericalError when 12
// decades do not suffice.
Margins compute_margins(const Response& loop, const std::vector<Sample>& samples,
                        const LowFrequencyAsymptote* low = nullptr);

}  // namespace rgeso
