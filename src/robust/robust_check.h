// Robust stability of the RGESO closed loop over the box of disturbance frequencies
// (Section 5.2): value sets (55), zero exclusion (56), mapping theorem (57), with a
// certified coverage of v in [0, inf), box refinement, a certified variation and a
// counter-example search.
//
// Conventions: frequencies in rad/s; the family is Gc(s, w) (54) with every resonance
// frequency w_i in [min_i, max_i] of its Disturbance and zeta_n, zeta_d, omega_o fixed
// (the RGESO retunes its resonances to the ANF's estimates); the nominal member has
// w_i = Disturbance::frequency. "Variation F" is the box w_i in [f_i (1 - F), f_i (1 + F)].
// Margins are distances in the plane of values normalised by the nominal member
// (dimensionless); a pole is stable as in observer/analysis.h.
#pragma once

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "algebra/enum_names.h"
#include "algebra/fields.h"
#include "observer/analysis.h"
#include "observer/spec.h"
#include "robust/hull.h"
#include "robust/value_set.h"

namespace rgeso::robust {

enum class Verdict { robustly_stable, inconclusive, not_robust };
// Its names, in the order messages list them (algebra/enum_names.h: the one table).
inline constexpr EnumName<Verdict> kVerdictNames[] = {{Verdict::robustly_stable, "robustly_stable"}, {Verdict::inconclusive, "inconclusive"}, {Verdict::not_robust, "not_robust"}};
constexpr const auto& enum_names(Verdict) { return kVerdictNames; }
inline std::string to_string(Verdict v) { return enum_name(kVerdictNames, v); }

struct RobustOptions {
  int points_per_decade = 30;        // initial log-spaced frequency grid on [v_lo, v_hi] (refined where needed)
  int max_box_splits = 20000;        // budget of box bisections for one check; 0 = the plain single-hull test (57) alone
  int max_tests = 200000;            // budget of (frequency interval, box) tests for one check
  int max_box_depth = 30;            // bisections of one box along one resonance at most
  double min_interval_rel = 1e-9;    // frequency intervals narrower than this times v are not split further
  double error_safety = 8.0;         // multiplier on the rounding-error estimate that sets the hull tolerance
  int random_members = 256;          // seeded uniformly random members of the box checked for stability
  std::uint64_t seed = 1;            // seed of the random members
  bool certify_variation = true;     // also compute certified_variation (bisection on F)
  double variation_resolution = 0.005;  // bisection stops when the bracket is this narrow
  double variation_max = 0.95;       // largest F tried
  PoleOptions poles;                 // stability tolerance and cross-check of every pole computation
  int jobs = 0;                      // threads (0 = the cores present); results do not depend on it
  bool witness_search = true;        // search the uncovered bands for an unstable member (local search)
  double max_seconds = 0.0;          // wall-time budget of one check, certified variation included (s); 0 = none
  // A wall-clock end set by the caller (e.g. `tune`, whose tuning.max_seconds bounds the
  // whole command); the earlier of it and max_seconds applies. Not a config key.
  std::optional<std::chrono::steady_clock::time_point> deadline;

  // The config keys (section `robust`; min_interval_rel and poles are not keys).
  template <class Archive>
  void visit(Archive& a) {
    a("certified_variation", certify_variation, "compute the certified variation (bisection on F)");
    a("variation_resolution", variation_resolution, "bisection stops when the bracket is this narrow", "1",
      in_left_open(0, 0.5));
    a("variation_max", variation_max, "largest F tried", "1", in_open(0, 1));
    a("points_per_decade", points_per_decade, "initial log-spaced frequency grid (refined where needed)", "",
      in(1, 10000));
    a("max_box_splits", max_box_splits, "box (t-interval) bisections per check (0: the plain single-hull test (57))", "",
      in(0, 1e8));
    a("max_tests", max_tests, "(frequency interval, box) tests per check", "", in(1, 1e9));
    a("max_box_depth", max_box_depth, "bisections of one box at most", "", in(0, 60));
    a("random_members", random_members, "seeded random members of the box checked for stability", "", in(0, 1e7));
    a("seed", seed, "seed of the random members", "", at_least(0));
    a("error_safety", error_safety, "multiplier on the rounding-error estimate that sets the hull tolerance", "",
      at_least(1));
    a("max_seconds", max_seconds,
      "wall-time budget of one check, certified variation included; when it ends the verdict is inconclusive", "s",
      at_least(0).note("0 = no budget"));
  }

  // The declared rules (visit), min_interval_rel and poles; throws
  // InvalidArgument("robust.<key>", rule with the value).
  void validate() const;
};

// The result structs below declare their report keys in visit() (io/result_fields.h;
// the report key "robust", docs/robust.md).

// A member of the family with a pole in the closed right half-plane.
struct CounterExample {
  std::vector<double> omega;   // its resonance frequencies, rad/s
  std::vector<cplx> poles;     // closed_loop_poles of that member
  double spectral_abscissa = 0.0;
  std::string source;          // nominal | vertex | random | search
  template <class A>
  void visit(A& a) {
    a("omega", omega, "the unstable member's resonance frequencies", "rad/s");
    a("source", source, "where it was found: nominal, vertex, random or search");
    a("spectral_abscissa", spectral_abscissa, "max Re of its closed-loop poles (>= 0)", "rad/s");
    a("poles", poles, "its closed-loop poles", "rad/s");
  }
};

// Why a frequency band stayed uncovered (docs/robust.md, "Budget rule").
enum class GapCause {
  constant_term,   // [0, v_lo]: the constant terms of the vertices do not share a sign
  leading_terms,   // [v_hi, inf): the leading-term bound never drops below 1/2
  test_budget,     // max_tests interval-box tests used up
  split_budget,    // max_box_splits box bisections used up (0: the plain hull test)
  box_depth,       // max_box_depth bisections of one box along every resonance that could help
  resolution,      // the interval is narrower than min_interval_rel times its frequency
  unstable_member, // not examined: the search found an unstable member nearby first
  time_budget,     // not examined: the wall-time budget (max_seconds or the caller's deadline) ended
};
std::string to_string(GapCause c);

// Adjacent uncovered intervals merged into one band, with every cause met in it.
struct UncoveredBand {
  double from = 0.0, to = 0.0;      // rad/s
  std::vector<GapCause> causes;     // distinct, in the order met
  template <class A>
  void visit(A& a) {
    a("from", from, "adjacent uncovered gaps merged into one band: its lower end", "rad/s");
    a("to", to, "its upper end", "rad/s");
    a("causes", causes, "every cause met in it: constant_term, leading_terms, test_budget, split_budget, box_depth, "
                        "resolution, unstable_member, time_budget (docs/robust.md, \"Budget rule\")");
  }
};

struct Coverage {
  double low_end = 0.0;        // [0, low_end] certified by the constant term
  double high_start = INFINITY;  // [high_start, inf) certified by the leading terms
  std::size_t intervals = 0;   // certified (interval, box) pieces in between
  std::size_t tests = 0;       // (interval, box) tests performed
  int box_splits = 0;          // box bisections used
  int max_depth = 0;           // deepest box bisection
  bool certified = false;      // the whole of [0, inf) is covered
  std::size_t factor_intervals = 0;  // of `intervals`: certified by the factor bound
  std::size_t joint_intervals = 0;   // of `intervals`: certified by the joint bound (the rest by the vertex hull)
  std::vector<std::pair<double, double>> gaps;  // frequency intervals that could not be certified
  std::vector<GapCause> gap_causes;  // why, one per gap
  std::vector<UncoveredBand> uncovered;  // the gaps merged into bands
  // The scalar keys; io adds the gaps (their count and the first of them).
  template <class A>
  void visit(A& a) {
    a("certified", certified, "the whole of [0, inf) is covered: zero exclusion holds at every frequency");
    a("low_end", low_end, "[0, low_end] certified by the constant terms", "rad/s");
    a("high_start", high_start, "[high_start, inf) certified by the leading terms (null: not reached)", "rad/s");
    a("intervals", intervals, "certified (frequency interval, box) pieces in between");
    a("tests", tests, "(frequency interval, box) tests performed");
    a("box_splits", box_splits, "box bisections used");
    a("max_depth", max_depth, "deepest bisection of one box");
    a("factor_intervals", factor_intervals, "of intervals: certified by the factor bound");
    a("joint_intervals", joint_intervals, "of intervals: certified by the joint bound (the rest by the vertex hull)");
  }
};

// The member of the family closest to instability that the check met, as MATLAB's
// robstab reports wcu: the counter-example when there is one, else the critical vertex
// (the vertex value nearest the origin, in the separating direction, at the critical
// frequency of the plain hull).
struct WorstCaseMember {
  std::vector<double> omega;        // its resonance frequencies, rad/s
  double frequency = 0.0;           // rad/s: |Im| of its rightmost pole (counter-example) or the critical frequency
  double spectral_abscissa = 0.0;   // max Re of its closed-loop poles
  std::string source;               // counter_example | critical_vertex
  template <class A>
  void visit(A& a) {
    a("omega", omega, "the member's resonance frequencies", "rad/s");
    a("frequency", frequency, "|Im| of its rightmost pole (counter-example) or the critical frequency", "rad/s");
    a("spectral_abscissa", spectral_abscissa, "max Re of its closed-loop poles", "rad/s");
    a("source", source, "counter_example or critical_vertex");
  }
};

struct RobustResult {
  Verdict verdict = Verdict::inconclusive;
  std::string reason;                 // one sentence: why this verdict
  std::vector<Disturbance> ranges;    // the family's box (53)
  double variation = 0.0;             // the F of the box, or max_i of its relative half-widths
  // Plain hull test (57) on the whole box: smallest signed margin of the origin over
  // the sampled v (negative: some hull contains the origin) and where.
  double min_margin = 0.0;
  double critical_frequency = 0.0;
  double tolerance = 0.0;             // hull tolerance at the critical frequency
  double min_angular_gap = 0.0;       // smallest largest-angular-gap of the vertex values, rad (> pi: excluded)
  double angular_gap_frequency = 0.0;
  bool plain_hull_sufficient = false; // every sampled full-box hull excludes the origin
  bool invariant_degree = false;      // (56): every member has the nominal degree and leading coefficient
  bool nominal_stable = false;
  double nominal_spectral_abscissa = 0.0;
  Coverage coverage;
  std::size_t members_checked = 0;    // pole computations of members (nominal, vertices, random, refinement)
  std::optional<CounterExample> counter_example;
  std::optional<WorstCaseMember> worst_case;  // none for a family without resonances
  std::optional<double> certified_variation;  // largest certified F (when requested)
  int certified_variation_probes = 0;
  bool budget_ended = false;          // the wall-time budget ended before the check (or the variation) was complete
  double seconds = 0.0;

  // The scalar keys (the ones the table reads back from a point report); io adds the
  // box, the cover, its bands and the two members (io/robust_report.h).
  template <class A>
  void visit(A& a) {
    a("verdict", verdict, "robustly_stable, inconclusive or not_robust");
    a("reason", reason, "one sentence: why this verdict");
    a("variation", variation, "the F of the box (53), or the largest relative half-width of its ranges");
    a("certified_variation", certified_variation, "the largest certified F (null unless requested or none)");
    a("certified_variation_probes", certified_variation_probes, "checks the search for it ran");
    a("min_margin", min_margin, "the plain hull test (57) on the whole box: smallest signed margin of the origin");
    a("critical_frequency", critical_frequency, "where", "rad/s");
    a("tolerance", tolerance, "the hull tolerance there");
    a("min_angular_gap_rad", min_angular_gap, "smallest largest angular gap of the vertex values (> pi: excluded)", "rad");
    a("angular_gap_frequency", angular_gap_frequency, "where", "rad/s");
    a("plain_hull_sufficient", plain_hull_sufficient, "every sampled full-box hull excludes the origin");
    a("invariant_degree", invariant_degree, "(56): every member has the nominal degree and leading coefficient");
    a("nominal_stable", nominal_stable, "the nominal member is stable");
    a("nominal_spectral_abscissa", nominal_spectral_abscissa, "its max Re p", "rad/s");
    a("members_checked", members_checked, "pole computations of members");
    a("budget_ended", budget_ended, "the time budget ended before the check was complete");
    a("seconds", seconds, "wall time", "s");
  }
};

// The wall-clock end of a check started at t0: the earlier of opt.deadline and
// t0 + opt.max_seconds (max_seconds > 0); none when neither is set.
std::optional<std::chrono::steady_clock::time_point> check_deadline(const RobustOptions& opt,
                                                                    std::chrono::steady_clock::time_point t0);
// True when `deadline` is set and has passed.
bool expired(const std::optional<std::chrono::steady_clock::time_point>& deadline);

// The box of `disturbances` with every range replaced by f_i (1 -+ F), 0 <= F < 1.
std::vector<Disturbance> with_variation(const std::vector<Disturbance>& disturbances, double F);

// The check on the family of `loop` (zeta_n, zeta_d, omega_o of its design) over the
// ranges of `disturbances` (one per resonance of the loop). Throws InvalidArgument for
// bad options or ranges, NumericalError when a pole computation cannot be trusted.
RobustResult check_family(const ClosedLoop& loop, const std::vector<Disturbance>& disturbances,
                          const RobustOptions& opt = {});

// Largest F in [0, variation_max] (bisection to variation_resolution) for which the
// +-F box about the nominal frequencies is certified robustly stable. `known_good`
// (certified) and `known_bad` (not certified) tighten the initial bracket.
struct VariationResult {
  double value = 0.0;
  int probes = 0;
  bool budget_ended = false;  // the wall-time budget ended before the bisection did (value: the last certified F)
};
VariationResult certified_variation(const ClosedLoop& loop, const std::vector<double>& nominal, const RobustOptions& opt,
                                    double known_good = 0.0, double known_bad = -1.0);

// The full-box value set at given frequencies (plots, CSV): normalised vertex values,
// their hull and the origin's signed margin and tolerance.
struct ValueSetSample {
  double v = 0.0;
  std::vector<cplx> values;
  Hull hull;
  double margin = 0.0;
  double tolerance = 0.0;
  double angular_gap = 0.0;
};
std::vector<ValueSetSample> value_set_samples(const ClosedLoop& loop, const std::vector<Disturbance>& disturbances,
                                              const std::vector<double>& frequencies, double error_safety = 8.0);

}  // namespace rgeso::robust
