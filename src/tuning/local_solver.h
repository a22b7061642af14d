// One local solve of the finite form of (52) by Ipopt (interior point, exact first
// derivatives, limited-memory Hessian), and Ipopt's derivative checker on the same
// problem. No Ipopt type appears here: only local_solver.cpp includes Ipopt.
//
// Conventions: see problem.h (x in ln units, gains in dB, constraints g <= 0).
#pragma once

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "tuning/options.h"
#include "tuning/problem.h"

namespace rgeso::tuning {

// The finite problem one Ipopt solve sees: min x_0 subject to the box, every
// gain point (at its limit minus the backoff), every crossing goal and, optionally, max Re p <= stability_target.
struct FiniteProblem {
  const Problem* problem = nullptr;
  std::vector<GainPoint> gains;     // S_i, P_i, the current H-inf set and the modulus/disk-margin points
  std::vector<CrossingGoal> crossings;  // PM, GM, DM goals at the current crossings (rows after the gains)
  // Robust goal: members of the frequency box (their resonance frequencies) whose
  // closed loop must have max Re p <= target (rows after the crossings).
  struct Member {
    std::vector<double> omega;  // rad/s, one per resonance
    double target = 0.0;        // rad/s
  };
  std::vector<Member> members;
  double backoff_db = 0.0;          // each gain limit is limit_db - backoff_db
  bool stability = true;
  bool pole_peaks = false;          // add the constraint pole_peak_db <= hinf limit - backoff
  double stability_target = 0.0;    // rad/s (= -(stability_margin + stability_backoff))
  std::vector<double> lower, upper; // box in x
  // Abandon the solve (User_Requested_Stop) when, after `abandon_after` iterations, the
  // objective x_0 is still above `abandon_above` (an incumbent it cannot beat).
  double abandon_above = INFINITY;
  int abandon_after = 8;

  // A problem whose constraints another area evaluates (the sampled-data loop of
  // digital/): when set, evaluate() is this function with `external_rows` constraints,
  // and of the fields above only lower, upper and the abandon rule apply. Ipopt solves
  // it with its limited-memory Hessian (no second derivatives are asked for).
  using External = std::function<void(const std::vector<double>& x, std::vector<double>& g, std::vector<double>* jac)>;
  External external;
  std::size_t external_rows = 0;

  // Constraint values g (size gains + stability) and, when jac != nullptr, the dense
  // row-major Jacobian (rows = constraints, columns = x).
  void evaluate(const std::vector<double>& x, std::vector<double>& g, std::vector<double>* jac) const;
  std::size_t constraints() const {
    if (external) return external_rows;
    return gains.size() + crossings.size() + members.size() + (pole_peaks ? 1 : 0) + (stability ? 1 : 0);
  }
};

struct LocalResult {
  int code = 0;               // Ipopt ApplicationReturnStatus
  std::string status;         // its name, e.g. Solve_Succeeded
  bool converged = false;     // Solve_Succeeded or Solved_To_Acceptable_Level
  int iterations = 0;
  int evaluations = 0;        // closed-loop evaluations (new x) made by this solve
  std::vector<double> x;      // last iterate (empty when Ipopt returned none)
  double max_constraint = 0;  // max_j g_j at x (internal limits)
};

LocalResult solve_local(const FiniteProblem& fp, const std::vector<double>& x0, const TuningOptions& opt,
                        double max_seconds);

// The least-violating point of the finite problem over the box: min t subject to
// g_j(x) <= t, t >= 0, then from there min sum_j t_j subject to g_j(x) <= t_j, t_j >= 0
// (kept when it converges). Converged with max_constraint > 0: the finite problem is
// locally infeasible there. At least 500 iterations per solve.
LocalResult minimise_violation(const FiniteProblem& fp, const std::vector<double>& x0, const TuningOptions& opt,
                               double max_seconds);

// The same finite problem (min x_0 subject to the box and g(x) <= 0) by NLopt's SLSQP
// (sequential quadratic programming with a BFGS Hessian of the Lagrangian): for an
// external problem with few variables and Jacobians by differences, where Ipopt's
// limited-memory mode needs hundreds of iterations. At most opt.max_iterations
// evaluations; converged for NLopt's SUCCESS, FTOL_REACHED or XTOL_REACHED. An
// evaluation that throws or is not finite stops the solve (x empty when it was the last).
// derivative_free: NLopt's COBYLA instead (linear models of the constraints from values
// only, no Jacobian asked for; initial step 0.05, x tolerance 1e-7 in ln units).
LocalResult solve_sqp(const FiniteProblem& fp, const std::vector<double>& x0, const TuningOptions& opt,
                      double max_seconds, bool derivative_free = false);

struct DerivativeCheck {
  int code = 0;               // Ipopt ApplicationReturnStatus of the run
  bool ran = false;           // the checker's summary line was found
  int errors = -1;            // mismatches the checker reported (0 = none)
  std::string log;            // the checker's output
};

// Runs Ipopt's `derivative_test first-order` at x (no iterations) and parses its verdict.
DerivativeCheck check_derivatives(const FiniteProblem& fp, const std::vector<double>& x, double perturbation = 1e-7,
                                  double tolerance = 1e-4);

}  // namespace rgeso::tuning
