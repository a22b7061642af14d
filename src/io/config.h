// The config of rgeso-tune (docs/config.md): JSON text read through the visit() lists of
// ConfigForm (what the user wrote) and turned into the library's structs. Errors are
// ConfigError naming the JSON pointer of the offending key and the rule.
#pragma once

#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "bsf/design.h"
#include "dob/options.h"
#include "estimation/monte_carlo.h"
#include "implementation/options.h"
#include "io/bsf_config.h"
#include "io/dob_config.h"
#include "io/json_reader.h"
#include "io/robust_config.h"
#include "table/options.h"
#include "io/tradeoff_config.h"
#include "observer/loop.h"
#include "observer/spec.h"
#include "simulation/options.h"
#include "tuning/options.h"

namespace rgeso::io {

struct TablePlan;  // io/table_config.h

struct DesignInput {
  double omega_o = 0.0;
  std::vector<double> zeta_n, zeta_d;  // empty for geso

  template <class Archive>
  void visit(Archive& a) {
    a("omega_o", omega_o, "w_o", "rad/s", above(0).required());
    a("zeta_n", zeta_n, "zeta_n of (7), one per disturbance (rgeso only)", "rad/s", above(0).non_empty());
    a("zeta_d", zeta_d, "zeta_d of (7), one per disturbance (rgeso only)", "rad/s", above(0).non_empty());
  }
};

struct PlantForm {
  std::vector<double> num, den;  // descending powers of s
  template <class Archive>
  void visit(Archive& a) {
    a("num", num, "numerator of the true plant Gp = num/den, descending powers of s; leading coefficient non-zero",
      "", any_value().required().non_empty());
    a("den", den, "denominator, descending powers of s; deg num <= deg den", "", any_value().required().non_empty());
  }
};

struct ControllerForm {
  std::optional<std::vector<double>> gains;  // k_1..k_n of (19), or:
  std::optional<double> bandwidth, damping;  // (47)
  ReferencePath reference = ReferencePath::derivatives;
  StateFeedback state_feedback = StateFeedback::measured;
  template <class Archive>
  void visit(Archive& a) {
    a("gains", gains, "k_1..k_n of (19) (or bandwidth)");
    a("bandwidth", bandwidth, "w_c of (47): n = 2: k1 = w_c^2, k2 = 2 damping w_c; other n: every pole at -w_c", "rad/s",
      above(0));
    a("damping", damping, "zeta of (47), required with bandwidth when n = 2 (only then)", "1", above(0));
    a("reference", reference, "reference path: r, ..., r^(n-1) with k_1..k_n, or k_1 r only (docs/model.md)");
    a("state_feedback", state_feedback,
      "where (19) takes x_hat from: measured y^(i-1) for i <= q, or the observer (docs/model.md)");
  }
};

struct ObserverForm {
  ObserverType type = ObserverType::rgeso;
  int plant_states = 0;        // n_o
  int disturbance_states = 1;  // m
  template <class Archive>
  void visit(Archive& a) {
    a("type", type, "observer (9) with or without the resonant term", "", any_value().required());
    a("plant_states", plant_states, "n_o, with n - q <= n_o <= n", "", any_value().required());
    a("disturbance_states", disturbance_states, "m", "", in(1, 8).note("an integer from 1 to 8").required());
  }
};

// The config as written (every key; the sections of other commands kept as JSON).
struct ConfigForm {  // NOLINT(bugprone-exception-escape): implicit members of a struct holding nlohmann::json (its noexcept destructor's assertion path)
  std::string name, description;
  PlantForm plant;
  double b0 = 0.0;
  int relative_order = 0, measured_derivatives = 0;
  ControllerForm controller;
  ObserverForm observer;
  std::vector<Disturbance> disturbances;
  std::optional<Spec> spec;
  std::optional<DesignInput> design;
  json robust, tuning, anf, bsf, table, implementation, tradeoff, dob, simulation;

  template <class Archive>
  void visit(Archive& a) {
    a("name", name, "title of the reports (default: the config path)");
    a("description", description, "free text");
    a.section("plant", plant, "the true plant, used for analysis", any_value().required());
    a("b0", b0, "nominal input gain of (1), non-zero", "", any_value().required());
    a("relative_order", relative_order, "n of (1)", "", in(1, 8).note("an integer from 1 to 8").required());
    a("measured_derivatives", measured_derivatives, "q: y, ..., y^(q-1) are measured; 1 <= q <= n", "",
      any_value().required());
    a.section("controller", controller, "gains, or bandwidth (+ damping)", any_value().required());
    a.section("observer", observer, "the observer's structure", any_value().required());
    a.list("disturbances", disturbances, "one per narrow-band component (rgeso: at least one)");
    a.section("spec", spec, "the constraints of (52) (tune)");
    a.section("design", design, "a design to analyse (margins, robust-check) or to start tuning from");
    a.template opaque<workflow::RobustRunOptions>("robust", robust, "robust-check options (docs/robust.md)");
    a.template opaque<tuning::TuningOptions>("tuning", tuning, "tuning options (docs/tuning.md)");
    a.template opaque<estimation::CampaignOptions>("anf", anf, "adaptive notch filter campaign (docs/anf.md)");
    a.template opaque<bsf::BsfOptions>("bsf", bsf, "band-stop-filter design (docs/bsf.md)");
    a.template opaque<table::TableOptions>("table", table, "gain table over an operating grid (docs/batch.md)");
    a.template opaque<implementation::ImplementationOptions>("implementation", implementation,
                                                             "discrete controller export (docs/implementation.md); with `sampling_frequency_hz`, `tune` tunes on the sampled-data loop (docs/digital.md)");
    a.template opaque<workflow::TradeoffOptions>("tradeoff", tradeoff, "trade-off sweep of one spec goal (docs/tuning.md)");
    a.template opaque<dob::DobOptions>("dob", dob, "low-order DOB beside the RGESO (compare --methods dob, docs/compare.md)");
    a.template opaque<simulation::SimulationOptions>("simulation", simulation,
                                                     "the adaptive loop in simulation (docs/implementation.md)");
  }
};

struct Config {  // NOLINT(bugprone-exception-escape): implicit members of a struct holding nlohmann::json (its noexcept destructor's assertion path)
  ConfigForm form;                     // as written
  std::string name;
  LoopStructure loop;                  // plant, b0, n, q, gains, observer structure
  std::vector<Disturbance> disturbances;
  std::optional<Spec> spec;            // lists expanded to one value per disturbance
  std::optional<DesignInput> design;
  // The sections of the commands, each parsed once by parse_config (docs/config.md: a
  // config is valid or not as a whole). An absent section gives the defaults, or nullopt
  // where the section's presence matters (form.<key> is null then).
  workflow::RobustRunOptions robust;
  tuning::TuningOptions tuning;
  std::optional<estimation::CampaignOptions> anf;  // frequencies and bounds from the disturbances
  std::optional<estimation::CampaignOptions> anf_as_written;  // before the prefilter's defaults (io/anf_config.h)
  std::optional<BsfSetup> bsf;                     // options and the plant by ZOH at bsf's f_s
  implementation::ImplementationOptions implementation;
  workflow::TradeoffOptions tradeoff;
  std::optional<CompareDobSetup> dob;  // compare --methods dob
  std::optional<simulation::SimulationOptions> simulation;
  std::shared_ptr<const TablePlan> table;  // the table section's plan (null without one)

  // The section a command needs: ConfigError at its pointer without it.
  const BsfSetup& bsf_section() const;
  const CompareDobSetup& dob_section() const;
  const simulation::SimulationOptions& simulation_section() const;
  const TablePlan& table_plan() const;
  // The anf section's options, or the defaults with the disturbances' frequencies and
  // ranges without one (ConfigError at /disturbances without disturbances).
  estimation::CampaignOptions anf_options() const;
  // The anf section's options with the ANF at sample time T (the prefilter edges the
  // section leaves to the ranges set at T); nullopt without an anf section.
  std::optional<estimation::CampaignOptions> anf_at_sample_time(double T) const;

  // Frequencies of the resonances and of S_i, P_i (spec.design_frequencies; nominal
  // without a spec).
  std::vector<double> resonance_frequencies() const;
  // The ClosedLoop of `design` (requires a design; ConfigError at /design otherwise).
  ClosedLoop closed_loop_of_design() const;
  // ClosedLoop of any observer design for this config's structure.
  ClosedLoop closed_loop(const DesignInput& d) const;
  ClosedLoop closed_loop(const DesignInput& d, const std::vector<double>& resonance_omegas) const;
};

// The ranges the numerics support (docs/config.md, "Supported ranges"), enforced by
// parse_config before any computation; a value outside is bad input (exit 2) naming the
// key and the range. They are necessary, not sufficient: a loop inside them can still be
// too ill-conditioned, which the analysis reports as a numerical failure (exit 3).
struct SupportedRanges {
  static constexpr double frequency_min = 1e-3;  // rad/s: disturbances, omega_o, bandwidth, omega_min
  static constexpr double frequency_max = 1e7;
  static constexpr double zeta_min = 1e-6;       // rad/s: design.zeta_n, zeta_d, spec.zeta_min, zeta_max
  static constexpr double zeta_max = 1e7;
  static constexpr double coefficient_max = 1e40;  // |plant.num|, |plant.den|, |b0| (and |b0| >= 1e-40)
  static constexpr double gain_max = 1e60;         // |controller.gains|
  static constexpr double damping_max = 1e3;       // controller.damping
  // |controller poles| (roots of s^n + k_n s^(n-1) + ... + k_1 from controller.gains) <= frequency_max.
  // b0 against the plant: |num[0] / den[0] / b0| in [1 / b0_mismatch_max, b0_mismatch_max]
  // when the plant's relative degree is relative_order (its gain at high frequency is then
  // num[0] / den[0], what b0 models).
  static constexpr double b0_mismatch_max = 1e6;
  static constexpr double root_min = 1e-6;         // rad/s: |plant poles and zeros| (or 0)
  static constexpr double root_max = 1e8;
  static constexpr int plant_order_max = 8;        // degree of plant.den
  static constexpr int disturbances_max = 11;      // N
  // The config's design: no closed-loop pole faster than this (rad/s), judged by the
  // lower bound max_k (|c_{N-k} / c_N| / C(N, k))^(1/k) of the largest root of the
  // characteristic polynomial (Vieta). A relative_order above the plant's relative degree
  // can put poles many decades beyond every other (issue 27: 1e18 rad/s beside poles of
  // 1e2 rad/s), where no pole of the slow part can be certified.
  static constexpr double closed_loop_pole_max = 1e9;
  // The design's controller C_F: no pole or zero faster than this (rad/s), by the same
  // bound on its numerator and denominator. The analysis grid reaches past them, and
  // near 1e16 rad/s the loop's response leaves double's range (issue 27's sweeps: exit 3
  // from 2e15 up; every loop with a bound up to 9e14 analysed).
  static constexpr double controller_root_max = 1e15;
};

// The lower bound above on the largest root magnitude of p (degree >= 1), in logarithms
// (no overflow); +inf when a coefficient is not finite.
double largest_root_lower_bound(const Polynomial& p);

// Parses and validates the config text.
Config parse_config(const std::string& text);

// The config as parse_config reads it back: every key with its value after parsing
// (defaults filled in, per-disturbance lists expanded); the robust, tuning and anf
// sections, when present, parsed and written in full.
json config_json(const Config& c);

// The JSON Schema (draft 2020-12) of the whole config, from the same declarations.
json config_schema();

// The disturbances with their ranges resolved: absent min, max (0) are the frequency,
// and min <= frequency <= max (ConfigError at /disturbances/i/min or /max otherwise).
std::vector<Disturbance> disturbance_ranges(std::vector<Disturbance> given);

}  // namespace rgeso::io
