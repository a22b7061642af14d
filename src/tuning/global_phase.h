// Global phase of the tuner, all NLopt: independent runs of a derivative-free global
// search (default GN_CRS2_LM, controlled random search with local mutation) minimise
// an exact-penalty merit of (52) over the box; the best distinct points they visited
// are polished by LD_SLSQP on the finite problem (exact gradients, cheap iterations);
// the best polished points become Ipopt's starting points. No NLopt type appears
// here: only global_phase.cpp includes NLopt.
//
// Conventions: see problem.h (x in ln units, gains in dB).
#pragma once

#include <chrono>
#include <string>
#include <vector>

#include "tuning/local_solver.h"
#include "tuning/options.h"
#include "tuning/problem.h"

namespace rgeso::tuning {

// merit(x) = x_0 + penalty_per_db * sum_j max(0, g_j(x)) over S_i, P_i, M (on a fixed
// frequency set and at the lightly damped poles) and the stability constraint (1 rad/s
// of abscissa counted as 1 dB).
class Merit {
 public:
  Merit(const Problem& problem, std::vector<double> hinf_frequencies, double stability_target, double penalty_per_db);
  struct Value {
    double merit = 0.0;
    double violation = 0.0;  // sum of violations (dB, rad/s for stability)
  };
  // With a finite `bound`, the evaluation stops as soon as the merit is known to be at
  // least the bound (the violation found so far pushes it there): the value returned is
  // then that partial merit, >= bound, with a violation > 0, and not the whole merit.
  Value operator()(const std::vector<double>& x, double bound = INFINITY) const;

 private:
  // The violation sum at x, stopped (returned partial, > 0) once the merit reaches bound.
  double violation(const std::vector<double>& x, double bound) const;

  const Problem& problem_;
  std::vector<double> hinf_;
  double stability_target_, penalty_;
};

struct Candidate {
  std::vector<double> x;
  double merit = 0.0;
  double violation = 0.0;
};

struct GlobalResult {
  int code = 0;               // nlopt::result of the run (MAXEVAL_REACHED = 5 is the normal end)
  std::string status;         // its name
  int evaluations = 0;
  double seconds = 0.0;
  std::vector<Candidate> candidates;  // the best merits, pairwise >= start_separation apart
  int polished = 0;           // SLSQP polishes run
  std::vector<int> polish_codes;  // nlopt::result of each
};

// Adds c to `set` unless the set holds `most` points already or one within `separation`
// (inf-norm, ln units) of c.
void add_distinct(std::vector<Candidate>& set, const Candidate& c, int most, double separation);

// The structured starts (docs/tuning.md, "The structured phase"): every assignment of one
// role family per resonance (zeta_n at zeta_max, 3 w_i or 1e-3 w_i; resonant peak 30,
// 1e3 or the deepest the box allows), each at the lowest rung of a 12-rung w_o ladder
// meeting the merit's constraints (else its least-merit rung), in assignment order,
// while tuning.role_evaluations merit evaluations and tuning.max_seconds (from t0) last.
// Without resonances (a GESO) every rung of the ladder is a start.
// Deterministic: independent of tuning.seed. `evaluations` gets the merit evaluations.
std::vector<Candidate> role_family_starts(const Problem& problem, const Merit& merit, const std::vector<double>& lower,
                                          const std::vector<double>& upper, const TuningOptions& opt,
                                          std::chrono::steady_clock::time_point t0, int& evaluations);

// `extra` points (e.g. the config's design) are evaluated first and compete as candidates.
// `finite` (its gains, stability and pole-peak settings) is the problem SLSQP polishes on.
GlobalResult global_phase(const Problem& problem, const Merit& merit, const FiniteProblem& finite,
                          const std::vector<double>& lower, const std::vector<double>& upper,
                          const std::vector<std::vector<double>>& extra, const TuningOptions& opt);

}  // namespace rgeso::tuning
