// The specification of the tuning problem (52) and the evaluation of each of its
// constraints for a given closed loop. Limits in dB (20 log10), frequencies in rad/s.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "algebra/enum_names.h"
#include "algebra/fields.h"
#include "observer/analysis.h"

namespace rgeso {

enum class DesignFrequencies { nominal, max };
// Its names, in the order messages list them (algebra/enum_names.h: the one table).
inline constexpr EnumName<DesignFrequencies> kDesignFrequenciesNames[] = {{DesignFrequencies::nominal, "nominal"}, {DesignFrequencies::max, "max"}};
constexpr const auto& enum_names(DesignFrequencies) { return kDesignFrequenciesNames; }
inline std::string to_string(DesignFrequencies v) { return enum_name(kDesignFrequenciesNames, v); }

struct Disturbance {
  double frequency = 0.0;  // nominal w_i, rad/s
  double min = 0.0;        // lower end of its range, rad/s
  double max = 0.0;        // upper end, rad/s

  // Config keys of disturbances[i]; min, max absent (0 here) mean the frequency.
  template <class Archive>
  void visit(Archive& a) {
    a("frequency", frequency, "nominal w_i", "rad/s", above(0).required());
    a("min", min, "lower end of its range (default: frequency); min <= frequency", "rad/s", above(0));
    a("max", max, "upper end of its range (default: frequency); frequency <= max", "rad/s", above(0));
  }
};

// Constraints of (52). Empty per-disturbance lists are not imposed.
struct Spec {
  double omega_min = 0.0;                  // w_l: w_o >= w_l, rad/s
  std::vector<double> attenuation_db;      // S_i: |G_d^y(j w_i)| <= S_i
  std::vector<double> band_db;             // P_i: |G_d^y(j w_i (1 -+ gamma_i))| <= P_i
  std::vector<double> band_fraction;       // gamma_i
  std::optional<double> hinf_db;           // M: ||G_d^y||_inf <= M
  DesignFrequencies design_frequencies = DesignFrequencies::nominal;
  double zeta_min = 1e-3;                  // bounds on zeta_n, zeta_d (rad/s)
  double zeta_max = 1e6;
  double stability_margin = 0.0;           // Re p <= -stability_margin
  // Goals beyond (52) (docs/tuning.md, "Goals"); absent = not imposed.
  std::optional<double> phase_margin_min_deg;  // every gain crossing: PM >= this (deg)
  std::optional<double> gain_margin_min_db;    // every phase crossing: |GM_k| >= this (dB)
  std::optional<double> modulus_margin_min;    // min over w of |1 + L(jw)| >= this
  std::optional<double> delay_margin_min_s;    // delay margin >= this (s)
  std::optional<double> disk_margin_min;       // symmetric disk margin alpha >= this
  // robust_variation: certified robustly_stable for w_i in [w_i (1 - F), w_i (1 + F)];
  // with robust_ranges the disturbances' [min, max] instead (config: "ranges").
  std::optional<double> robust_variation;
  bool robust_ranges = false;

  // A robustness goal is imposed (the key robust_variation is present).
  bool has_robust_goal() const { return robust_variation.has_value() || robust_ranges; }
  // Any margin goal is imposed.
  bool has_margin_goal() const {
    return phase_margin_min_deg || gain_margin_min_db || modulus_margin_min || delay_margin_min_s || disk_margin_min;
  }

  // Config keys of `spec`; a per-disturbance entry is one number (every disturbance) or N.
  template <class Archive>
  void visit(Archive& a) {
    a("omega_min", omega_min, "w_l: w_o >= w_l", "rad/s", above(0).required());
    a.per_disturbance("attenuation_db", attenuation_db, "S_i: |G_d^y(j w_i)| <= S_i", "dB");
    a.per_disturbance("band_db", band_db, "P_i at w_i (1 -+ gamma_i); with band_fraction", "dB");
    a.per_disturbance("band_fraction", band_fraction, "gamma_i; with band_db", "1",
                      in_open(0, 1).note("0 < gamma < 1"));
    a("hinf_db", hinf_db, "M: ||G_d^y||_inf <= M", "dB");
    a("design_frequencies", design_frequencies,
      "where the resonances sit and S_i, P_i are evaluated: the nominal frequencies or the max ends of the ranges");
    a("zeta_min", zeta_min, "lower bound of zeta_n, zeta_d", "rad/s", above(0));
    a("zeta_max", zeta_max, "upper bound of zeta_n, zeta_d, above zeta_min", "rad/s", above(0));
    a("stability_margin", stability_margin, "closed-loop poles must satisfy Re p <= -stability_margin", "rad/s",
      at_least(0));
    a("phase_margin_min_deg", phase_margin_min_deg, "every gain crossing has PM >= value", "deg",
      in_open(0, 180).note("a PM of 180 deg or more is no crossing's"));
    a("gain_margin_min_db", gain_margin_min_db,
      "every phase crossing has |GM_k| >= value (gain increase and reduction)", "dB", above(0));
    a("modulus_margin_min", modulus_margin_min, "min over w of |1 + L(jw)| >= value", "1",
      in_left_open(0, 1).note("|1 + L| -> 1 as w -> inf for a strictly proper L"));
    a("delay_margin_min_s", delay_margin_min_s, "delay margin (min_k PM_k / W_k) >= value", "s", above(0));
    a("disk_margin_min", disk_margin_min, "symmetric disk margin alpha = 1/||S - 1/2||_inf >= value", "1",
      in_left_open(0, 2).note("|S - 1/2| -> 1/2 as w -> inf for a strictly proper L"));
    a("robust_variation", robust_variation,
      "certified robustly_stable for every w_i in [w_i (1 - F), w_i (1 + F)]; or the string \"ranges\" (the "
      "disturbances' min/max)",
      "1", in_open(0, 1));
  }

  // The declared rules (visit), lists of length N, band_db with band_fraction and
  // zeta_max > zeta_min; throws InvalidArgument("spec.<key>", rule).
  void validate(std::size_t n_disturbances) const;
};

// The frequencies at which the resonances are placed and S_i, P_i are evaluated.
std::vector<double> design_frequencies(const std::vector<Disturbance>& d, DesignFrequencies which);

// A constraint counts as satisfied within this tolerance and as active within it.
constexpr double kConstraintToleranceDb = 0.01;
constexpr double kConstraintToleranceRel = 1e-6;

// Every kind of constraint the spec imposes, with its name in reports and whether it is
// evaluated at a frequency (ConstraintValue::frequency means something). Adding a kind
// is one line here: the enum, to_string and from_string follow from this list.
#define RGESO_CONSTRAINT_KINDS(X)                                                        \
  X(attenuation, true)  /* S_i: |G_d^y(j w_i)| <= S_i (52) */                           \
  X(band_low, true)     /* P_i at w_i (1 - gamma_i) (52) */                             \
  X(band_high, true)    /* P_i at w_i (1 + gamma_i) (52) */                             \
  X(hinf, true)         /* M: ||G_d^y||_inf <= M (52), at the peak frequency */        \
  X(omega_min, false)   /* w_o >= w_l (52) */                                           \
  X(stability, false)   /* max Re p <= -stability_margin */                           \
  X(phase_margin, true)   /* smallest PM over the gain crossings >= limit (deg) */     \
  X(gain_margin, true)    /* smallest |GM_k| over the phase crossings >= limit (dB) */ \
  X(modulus_margin, true) /* min |1 + L| >= limit */                                   \
  X(delay_margin, true)   /* min_k PM_k / W_k >= limit (s) */                          \
  X(disk_margin, true)    /* alpha = 1/||S - 1/2||_inf >= limit */                     \
  X(robust, false)        /* value-set certificate over the variation box */

enum class ConstraintKind {
#define RGESO_CONSTRAINT_KIND_ENUM(kind, at_frequency) kind,
  RGESO_CONSTRAINT_KINDS(RGESO_CONSTRAINT_KIND_ENUM)
#undef RGESO_CONSTRAINT_KIND_ENUM
};
// The kind's name in report.json and report.md (the enumerator's name).
// Its names (algebra/enum_names.h), from the list above.
inline constexpr EnumName<ConstraintKind> kConstraintKindNames[] = {
#define RGESO_CONSTRAINT_KIND_NAME(kind, at_frequency) {ConstraintKind::kind, #kind},
    RGESO_CONSTRAINT_KINDS(RGESO_CONSTRAINT_KIND_NAME)
#undef RGESO_CONSTRAINT_KIND_NAME
};
constexpr const auto& enum_names(ConstraintKind) { return kConstraintKindNames; }
inline std::string to_string(ConstraintKind k) { return enum_name(kConstraintKindNames, k); }
// Throws InvalidArgument("constraint", ...) for a name that is no kind.
ConstraintKind constraint_kind_from_string(const std::string& name);
// True when the constraint is evaluated at a frequency (false: omega_min, stability).
bool at_frequency(ConstraintKind k);

struct ConstraintValue {
  ConstraintKind kind = ConstraintKind::attenuation;
  int index = -1;       // disturbance index, -1 when not per disturbance
  double frequency = 0; // where it is evaluated (rad/s); hinf: the peak; unused (0) unless at_frequency(kind)
  double value = 0;     // dB for gain constraints, rad/s for omega_min, max Re p for stability;
                        // margins: deg, dB, 1, s, 1 (+inf when no crossing exists); robust: 1 certified, 0 not
  double limit = 0;
  bool in_db = true;
  bool satisfied = false;
  bool active = false;
  double violation = 0; // max(0, value - limit) (for omega_min: max(0, limit - value))
};

// Evaluates every constraint of `spec` that applies, from a completed analysis: (52) and
// the margin goals from the real margins (every crossing of `analysis.margins`, the
// sensitivity and disk-margin peaks). The robust goal is not evaluated here (the robust
// check is its own area): see robust_constraint.
std::vector<ConstraintValue> evaluate_constraints(const ClosedLoop& loop, const LoopAnalysis& analysis,
                                                  const Spec& spec, const std::vector<double>& design_freqs);

bool all_satisfied(const std::vector<ConstraintValue>& c);

// The `robust` entry: satisfied when the certificate holds; value 1 (certified) or 0,
// limit 1; `frequency` the critical frequency of the check.
ConstraintValue robust_constraint(bool certified, double critical_frequency);

// The margin goals as evaluate_constraints computes them (the smallest margin over every
// crossing for phase/gain/delay), each with the frequency where it binds.
std::vector<ConstraintValue> margin_constraints(const LoopAnalysis& analysis, const Spec& spec);

// One constraint value <= limit (value >= limit with at_least), satisfied and active
// within kConstraintToleranceDb (dB) or kConstraintToleranceRel relative, as
// evaluate_constraints judges it (used to re-evaluate a gain on another response).
ConstraintValue constraint_bound(ConstraintKind kind, int index, double frequency, double value, double limit,
                                 bool in_db, bool at_least = false);

}  // namespace rgeso
