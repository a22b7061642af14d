// solve_sqp (local_solver.h): NLopt's LD_SLSQP on a FiniteProblem. Only this file and
// global_phase.cpp include NLopt.
#include <nlopt.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "tuning/local_solver.h"
#include "tuning/nlopt_status.h"

namespace rgeso::tuning {

namespace {

struct SqpContext {
  const FiniteProblem* fp;
  int evaluations = 0;
  bool failed = false;  // an evaluation threw or gave a non-finite value
};

double objective(unsigned n, const double* x, double* grad, void*) {
  if (grad) {
    std::fill(grad, grad + n, 0.0);
    grad[0] = 1.0;
  }
  return x[0];
}

void constraints(unsigned m, double* result, unsigned n, const double* x, double* grad, void* data) {
  auto* c = static_cast<SqpContext*>(data);
  std::vector<double> xv(x, x + n), g, jac;
  try {
    c->fp->evaluate(xv, g, grad ? &jac : nullptr);
  } catch (const std::exception&) {
    c->failed = true;
    throw nlopt::forced_stop();
  }
  ++c->evaluations;
  for (unsigned j = 0; j < m; ++j) {
    if (!std::isfinite(g[j])) {
      c->failed = true;
      throw nlopt::forced_stop();
    }
    result[j] = g[j];
  }
  if (grad) std::copy(jac.begin(), jac.end(), grad);
}

}  // namespace

LocalResult solve_sqp(const FiniteProblem& fp, const std::vector<double>& x0, const TuningOptions& opt,
                      double max_seconds, bool derivative_free) {
  const unsigned n = static_cast<unsigned>(x0.size());
  const std::size_t m = fp.constraints();
  nlopt::opt o(derivative_free ? nlopt::LN_COBYLA : nlopt::LD_SLSQP, n);
  SqpContext ctx{&fp};
  o.set_min_objective(objective, nullptr);
  o.set_lower_bounds(fp.lower);
  o.set_upper_bounds(fp.upper);
  o.add_inequality_mconstraint(constraints, &ctx, std::vector<double>(m, 1e-9));
  o.set_xtol_abs(derivative_free ? 1e-7 : 1e-10);
  o.set_ftol_abs(1e-12);
  if (derivative_free) o.set_initial_step(0.05);
  o.set_maxeval(opt.max_iterations);
  o.set_maxtime(std::max(1e-3, max_seconds));
  std::vector<double> x = x0;
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = std::clamp(x[i], fp.lower[i], fp.upper[i]);
  nlopt::result r = nlopt::FAILURE;
  double f = 0.0;
  try {
    r = o.optimize(x, f);
  } catch (const nlopt::roundoff_limited&) {
    r = nlopt::ROUNDOFF_LIMITED;
  } catch (const nlopt::forced_stop&) {
    r = nlopt::FORCED_STOP;
  } catch (const std::exception&) {
    r = nlopt::FAILURE;
  }
  LocalResult lr;
  lr.code = static_cast<int>(r);
  lr.status = nlopt_status(r);
  lr.converged = r == nlopt::SUCCESS || r == nlopt::FTOL_REACHED || r == nlopt::XTOL_REACHED;
  lr.iterations = ctx.evaluations;
  lr.evaluations = ctx.evaluations;
  if (!ctx.failed || r != nlopt::FORCED_STOP) {
    lr.x = x;
    std::vector<double> g;
    try {
      fp.evaluate(x, g, nullptr);
      lr.max_constraint = g.empty() ? 0.0 : *std::max_element(g.begin(), g.end());
    } catch (const std::exception&) {
      lr.x.clear();
    }
  }
  return lr;
}

}  // namespace rgeso::tuning
