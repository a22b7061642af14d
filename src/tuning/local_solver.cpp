#include "tuning/local_solver.h"

#include <coin/IpIpoptApplication.hpp>
#include <coin/IpSolveStatistics.hpp>
#include <coin/IpTNLP.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <regex>

#include "algebra/errors.h"

namespace rgeso::tuning {

void FiniteProblem::evaluate(const std::vector<double>& x, std::vector<double>& g, std::vector<double>* jac) const {
  if (external) {
    external(x, g, jac);
    return;
  }
  const std::size_t n = x.size(), m = constraints();
  g.assign(m, 0.0);
  if (jac) jac->assign(m * n, 0.0);
  const ClosedLoop loop = problem->loop(x);
  for (std::size_t j = 0; j < gains.size(); ++j)
    g[j] = Problem::point_gain_db(loop, gains[j], jac ? jac->data() + j * n : nullptr) -
           (gains[j].limit_db - backoff_db);
  for (std::size_t j = 0; j < crossings.size(); ++j) {
    const std::size_t r = gains.size() + j;
    g[r] = Problem::crossing_goal(loop, crossings[j], jac ? jac->data() + r * n : nullptr).g;
  }
  for (std::size_t j = 0; j < members.size(); ++j) {
    const std::size_t r = gains.size() + crossings.size() + j;
    ObserverDesign d = loop.design();
    for (std::size_t i = 0; i < d.resonances.size() && i < members[j].omega.size(); ++i)
      d.resonances[i].omega = members[j].omega[i];
    const ClosedLoop member(loop.structure(), d);
    const Abscissa a = problem->abscissa(member, jac != nullptr);
    g[r] = a.value - members[j].target;
    if (jac) std::copy(a.grad.begin(), a.grad.end(), jac->begin() + static_cast<std::ptrdiff_t>(r * n));
  }
  std::vector<cplx> roots;
  if (pole_peaks || stability) roots = Problem::closed_loop_roots(loop);
  if (pole_peaks) {
    const std::size_t r = gains.size() + crossings.size() + members.size();
    const double v = problem->pole_peak_db(loop, roots, jac ? jac->data() + r * n : nullptr);
    // Without lightly damped poles the constraint is slack; its gradient is zero.
    g[r] = std::isfinite(v) ? v - (problem->hinf_db() - backoff_db) : -100.0;
  }
  if (stability) {
    const Abscissa a = problem->abscissa(loop, roots, jac != nullptr);
    g[m - 1] = a.value - stability_target;
    if (jac) std::copy(a.grad.begin(), a.grad.end(), jac->begin() + static_cast<std::ptrdiff_t>((m - 1) * n));
  }
}

namespace {

using Ipopt::Index;
using Ipopt::Number;

std::string status_name(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded: return "Solve_Succeeded";
    case Ipopt::Solved_To_Acceptable_Level: return "Solved_To_Acceptable_Level";
    case Ipopt::Infeasible_Problem_Detected: return "Infeasible_Problem_Detected";
    case Ipopt::Search_Direction_Becomes_Too_Small: return "Search_Direction_Becomes_Too_Small";
    case Ipopt::Diverging_Iterates: return "Diverging_Iterates";
    case Ipopt::User_Requested_Stop: return "User_Requested_Stop";
    case Ipopt::Feasible_Point_Found: return "Feasible_Point_Found";
    case Ipopt::Maximum_Iterations_Exceeded: return "Maximum_Iterations_Exceeded";
    case Ipopt::Restoration_Failed: return "Restoration_Failed";
    case Ipopt::Error_In_Step_Computation: return "Error_In_Step_Computation";
    case Ipopt::Maximum_CpuTime_Exceeded: return "Maximum_CpuTime_Exceeded";
    case Ipopt::Not_Enough_Degrees_Of_Freedom: return "Not_Enough_Degrees_Of_Freedom";
    case Ipopt::Invalid_Problem_Definition: return "Invalid_Problem_Definition";
    case Ipopt::Invalid_Option: return "Invalid_Option";
    case Ipopt::Invalid_Number_Detected: return "Invalid_Number_Detected";
    case Ipopt::Unrecoverable_Exception: return "Unrecoverable_Exception";
    case Ipopt::NonIpopt_Exception_Thrown: return "NonIpopt_Exception_Thrown";
    case Ipopt::Insufficient_Memory: return "Insufficient_Memory";
    case Ipopt::Internal_Error: return "Internal_Error";
  }
  return "Unknown_Status";
}

// The TNLP: objective x_0 = ln w_o, constraints g(x) <= 0, dense Jacobian. Values and
// Jacobian come from one closed-loop evaluation per new x (cached).
class Tnlp : public Ipopt::TNLP {
 public:
  // slacks = 0: the problem itself. slacks = 1: variables (x, t), min t subject to
  // g_j(x) - t <= 0, t >= 0 (least largest violation). slacks = m: variables
  // (x, t_1..t_m), min sum_j t_j subject to g_j(x) - t_j <= 0, t_j >= 0 (least summed violation).
  Tnlp(const FiniteProblem& fp, std::vector<double> x0, int slacks = 0)
      : fp_(fp), x0_(std::move(x0)), feas_(slacks > 0), ns_(slacks), nx_(static_cast<Index>(x0_.size())) {}

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag, IndexStyleEnum& style) override {
    m = static_cast<Index>(fp_.constraints());
    n = nx_ + ns_;
    nnz_jac_g = nx_ * m + (feas_ ? m : 0);
    nnz_h_lag = nx_ * (nx_ + 1) / 2;
    style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Index n, Number* xl, Number* xu, Index m, Number* gl, Number* gu) override {
    for (Index i = 0; i < nx_; ++i) {
      xl[i] = fp_.lower[static_cast<std::size_t>(i)];
      xu[i] = fp_.upper[static_cast<std::size_t>(i)];
    }
    for (Index i = nx_; i < n; ++i) {
      xl[i] = 0.0;
      xu[i] = 2e19;
    }
    for (Index j = 0; j < m; ++j) {
      gl[j] = -2e19;
      gu[j] = 0.0;
    }
    return true;
  }
  bool get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number*, Number*, Index, bool init_lambda,
                          Number*) override {
    if (!init_x || init_z || init_lambda) return false;
    for (Index i = 0; i < nx_; ++i) x[i] = x0_[static_cast<std::size_t>(i)];
    if (n > nx_) {
      std::vector<double> g;
      try {
        fp_.evaluate(x0_, g, nullptr);
      } catch (const std::exception&) {
        g.assign(static_cast<std::size_t>(n - nx_), 1e6);
      }
      double gmax = 0.0;
      for (double v : g) gmax = std::max(gmax, std::isfinite(v) ? v : 1e6);
      for (Index j = 0; j < ns_; ++j) {
        const double v = ns_ == 1 ? gmax : g[static_cast<std::size_t>(j)];
        x[nx_ + j] = std::max(0.0, std::isfinite(v) ? v : 1e6) + 1.0;
      }
    }
    return true;
  }
  bool eval_f(Index n, const Number* x, bool, Number& f) override {
    f = feas_ ? 0.0 : x[0];
    for (Index i = nx_; feas_ && i < n; ++i) f += x[i];
    return true;
  }
  bool eval_grad_f(Index n, const Number*, bool, Number* g) override {
    for (Index i = 0; i < n; ++i) g[i] = feas_ ? (i >= nx_ ? 1.0 : 0.0) : (i == 0 ? 1.0 : 0.0);
    return true;
  }
  bool eval_g(Index, const Number* x, bool new_x, Index m, Number* g) override {
    if (!update(nx_, x, new_x)) return false;
    for (Index j = 0; j < m; ++j) g[j] = g_[static_cast<std::size_t>(j)] - (feas_ ? x[nx_ + (ns_ == 1 ? 0 : j)] : 0.0);
    return true;
  }
  bool eval_jac_g(Index n, const Number* x, bool new_x, Index m, Index, Index* iRow, Index* jCol,
                  Number* values) override {
    // Dense in x; the slack t_j (feasibility mode) enters row j only, with -1.
    (void)n;
    if (!values) {
      Index k = 0;
      for (Index j = 0; j < m; ++j)
        for (Index i = 0; i < nx_; ++i, ++k) {
          iRow[k] = j;
          jCol[k] = i;
        }
      for (Index j = 0; feas_ && j < m; ++j, ++k) {
        iRow[k] = j;
        jCol[k] = nx_ + (ns_ == 1 ? 0 : j);
      }
      return true;
    }
    if (!update(nx_, x, new_x)) return false;
    std::copy(jac_.begin(), jac_.end(), values);
    for (Index j = 0; feas_ && j < m; ++j) values[nx_ * m + j] = -1.0;
    return true;
  }
  // Hessian of the Lagrangian: the objective is linear, so H = sum_j lambda_j grad^2 g_j,
  // from central differences of the exact Jacobian (2n evaluations of the constraints
  // with non-negligible multipliers), symmetrised.
  bool eval_h(Index n, const Number* x, bool, Number, Index m, const Number* lambda, bool, Index, Index* iRow,
              Index* jCol, Number* values) override {
    n = nx_;  // t enters linearly: its Hessian rows are zero
    if (!values) {
      for (Index i = 0, k = 0; i < n; ++i)
        for (Index j = 0; j <= i; ++j, ++k) {
          iRow[k] = i;
          jCol[k] = j;
        }
      return true;
    }
    const std::size_t N = static_cast<std::size_t>(n), M = static_cast<std::size_t>(m);
    if (fp_.external) return false;  // limited-memory mode (FiniteProblem::external)
    // Only constraints with a multiplier above 1e-10 of the largest contribute: at an
    // interior-point iterate the inactive ones carry multipliers ~ mu / slack.
    double lmax = 0.0;
    for (std::size_t j = 0; j < M; ++j) lmax = std::max(lmax, std::abs(lambda[j]));
    FiniteProblem sub = fp_;
    sub.gains.clear();
    std::vector<double> lam;
    for (std::size_t j = 0; j < fp_.gains.size(); ++j)
      if (std::abs(lambda[j]) > 1e-10 * lmax) {
        sub.gains.push_back(fp_.gains[j]);
        lam.push_back(lambda[j]);
      }
    std::size_t r = fp_.gains.size();
    sub.crossings.clear();
    for (std::size_t j = 0; j < fp_.crossings.size(); ++j, ++r)
      if (std::abs(lambda[r]) > 1e-10 * lmax) {
        sub.crossings.push_back(fp_.crossings[j]);
        lam.push_back(lambda[r]);
      }
    sub.members.clear();
    for (std::size_t j = 0; j < fp_.members.size(); ++j, ++r)
      if (std::abs(lambda[r]) > 1e-10 * lmax) {
        sub.members.push_back(fp_.members[j]);
        lam.push_back(lambda[r]);
      }
    sub.pole_peaks = fp_.pole_peaks && std::abs(lambda[r]) > 1e-10 * lmax;
    if (fp_.pole_peaks) {
      if (sub.pole_peaks) lam.push_back(lambda[r]);
      ++r;
    }
    sub.stability = fp_.stability && std::abs(lambda[r]) > 1e-10 * lmax;
    if (sub.stability) lam.push_back(lambda[r]);
    const std::size_t Ms = lam.size();
    std::vector<double> H(N * N, 0.0), g, jp, jm;
    for (std::size_t i = 0; i < N && Ms > 0; ++i) {
      std::vector<double> xp(x, x + n), xm(x, x + n);
      const double h = 1e-5 * std::max(1.0, std::abs(x[i]));
      xp[i] += h;
      xm[i] -= h;
      try {
        sub.evaluate(xp, g, &jp);
        sub.evaluate(xm, g, &jm);
      } catch (const std::exception&) {
        return false;
      }
      evaluations_ += 2;
      for (std::size_t k = 0; k < N; ++k) {
        double s = 0.0;
        for (std::size_t j = 0; j < Ms; ++j) s += lam[j] * (jp[j * N + k] - jm[j * N + k]);
        H[i * N + k] = s / (2.0 * h);
      }
    }
    for (Index i = 0, k = 0; i < n; ++i)
      for (Index j = 0; j <= i; ++j, ++k) {
        const double v = 0.5 * (H[static_cast<std::size_t>(i) * N + static_cast<std::size_t>(j)] +
                                H[static_cast<std::size_t>(j) * N + static_cast<std::size_t>(i)]);
        if (!std::isfinite(v)) return false;
        values[k] = v;
      }
    return true;
  }
  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number*, const Number*, Index,
                         const Number*, const Number*, Number, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    final_x_.assign(x, x + std::min(n, nx_));
  }

  bool intermediate_callback(Ipopt::AlgorithmMode, Index iter, Number obj_value, Number, Number, Number, Number,
                             Number, Number, Number, Index, const Ipopt::IpoptData*,
                             Ipopt::IpoptCalculatedQuantities*) override {
    if (std::chrono::steady_clock::now() >= deadline_) return false;  // wall-time budget (max_cpu_time is CPU time)
    if (stop_ && stop_()) return false;                               // the caller's stop (TuningOptions::stop)
    return feas_ || !(iter >= fp_.abandon_after && obj_value > fp_.abandon_above);
  }
  // The wall-clock end of this solve: Ipopt stops (User_Requested_Stop) at the next iteration after it.
  void set_wall_budget(double seconds) {
    deadline_ = std::chrono::steady_clock::now() +
                std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(seconds));
  }

  void set_stop(std::function<bool()> stop) { stop_ = std::move(stop); }

  int evaluations() const { return evaluations_; }
  const std::vector<double>& final_x() const { return final_x_; }

 private:
  bool update(Index n, const Number* x, bool new_x) {
    std::vector<double> xv(x, x + n);
    if (!new_x && have_ && xv == x_) return true;
    try {
      fp_.evaluate(xv, g_, &jac_);
    } catch (const std::exception&) {
      have_ = false;
      return false;  // Ipopt backtracks on a failed evaluation
    }
    ++evaluations_;
    for (double v : g_)
      if (!std::isfinite(v)) return false;
    for (double v : jac_)
      if (!std::isfinite(v)) return false;
    x_ = std::move(xv);
    have_ = true;
    return true;
  }

  const FiniteProblem& fp_;
  std::vector<double> x0_, x_, g_, jac_, final_x_;
  bool feas_ = false;
  Index ns_ = 0, nx_ = 0;
  bool have_ = false;
  int evaluations_ = 0;
  std::chrono::steady_clock::time_point deadline_ = std::chrono::steady_clock::time_point::max();
  std::function<bool()> stop_;
};

// Collects everything Ipopt prints into a string (derivative checker output).
class StringJournal : public Ipopt::Journal {
 public:
  StringJournal() : Ipopt::Journal("rgeso-capture", Ipopt::J_ITERSUMMARY) {}
  std::string text;

 protected:
  void PrintImpl(Ipopt::EJournalCategory, Ipopt::EJournalLevel, const char* str) override { text += str; }
  void PrintfImpl(Ipopt::EJournalCategory, Ipopt::EJournalLevel, const char* fmt, va_list ap) override {
    char buf[4096];
    std::vsnprintf(buf, sizeof buf, fmt, ap);
    text += buf;
  }
  void FlushBufferImpl() override {}
};

Ipopt::SmartPtr<Ipopt::IpoptApplication> make_app(const TuningOptions& opt, double max_seconds) {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  auto o = app->Options();
  o->SetIntegerValue("print_level", 0);
  o->SetStringValue("sb", "yes");  // no banner
  o->SetStringValue("hessian_approximation", opt.exact_hessian ? "exact" : "limited-memory");
  o->SetStringValue("mu_strategy", "adaptive");
  o->SetNumericValue("tol", opt.tolerance);
  o->SetNumericValue("acceptable_tol", opt.acceptable_tolerance);
  o->SetIntegerValue("max_iter", opt.max_iterations);
  o->SetNumericValue("max_cpu_time", std::max(1e-3, max_seconds));
  o->SetNumericValue("constr_viol_tol", 1e-6);
  o->SetNumericValue("bound_relax_factor", 0.0);  // the box of (52) holds exactly
  // Every start is a warm start (a polished global-phase point or the previous exchange
  // round): keep it where it is instead of pushing it into the interior.
  o->SetNumericValue("bound_push", 1e-6);
  o->SetNumericValue("bound_frac", 1e-6);
  o->SetNumericValue("mu_init", 1e-3);
  return app;
}

}  // namespace

namespace {

LocalResult run(const FiniteProblem& fp, const std::vector<double>& x0, const TuningOptions& opt, double max_seconds,
                int slacks) {
  LocalResult r;
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = make_app(opt, max_seconds);
  // An external problem gives no Hessian (FiniteProblem::external).
  if (fp.external) app->Options()->SetStringValue("hessian_approximation", "limited-memory");
  Ipopt::ApplicationReturnStatus s = app->Initialize();
  if (s != Ipopt::Solve_Succeeded) throw NumericalError("tuning: Ipopt failed to initialise (" + status_name(s) + ")");
  // Start inside the box (Ipopt would push it there anyway).
  std::vector<double> xs = x0;
  for (std::size_t i = 0; i < xs.size(); ++i) xs[i] = std::min(std::max(xs[i], fp.lower[i]), fp.upper[i]);
  Ipopt::SmartPtr<Tnlp> nlp = new Tnlp(fp, xs, slacks);
  nlp->set_wall_budget(std::max(1e-3, max_seconds));
  nlp->set_stop(opt.stop);
  s = app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(Ipopt::GetRawPtr(nlp)));
  r.code = static_cast<int>(s);
  r.status = status_name(s);
  r.converged = s == Ipopt::Solve_Succeeded || s == Ipopt::Solved_To_Acceptable_Level;
  r.evaluations = nlp->evaluations();
  if (Ipopt::IsValid(app->Statistics())) r.iterations = app->Statistics()->IterationCount();
  r.x = nlp->final_x();
  if (!r.x.empty()) {
    std::vector<double> g;
    try {
      fp.evaluate(r.x, g, nullptr);
      r.max_constraint = g.empty() ? 0.0 : *std::max_element(g.begin(), g.end());
    } catch (const std::exception&) {
      r.max_constraint = INFINITY;
    }
  }
  return r;
}

}  // namespace

LocalResult solve_local(const FiniteProblem& fp, const std::vector<double>& x0, const TuningOptions& opt,
                        double max_seconds) {
  return run(fp, x0, opt, max_seconds, 0);
}

LocalResult minimise_violation(const FiniteProblem& fp, const std::vector<double>& x0, const TuningOptions& opt,
                               double max_seconds) {
  TuningOptions o = opt;
  o.max_iterations = std::max(opt.max_iterations, 500);
  // Least largest violation first (converges reliably), then, from there, least summed
  // violation, kept when it converges: the reported point should not trade a small
  // violation elsewhere for the unavoidable one.
  const auto t0 = std::chrono::steady_clock::now();
  LocalResult mm = run(fp, x0, o, max_seconds, 1);
  if (!mm.converged || mm.x.empty() || mm.max_constraint <= 1e-6) return mm;
  const double left = max_seconds - std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (left <= 0.0) return mm;
  LocalResult l1 = run(fp, mm.x, o, left, static_cast<int>(fp.constraints()));
  l1.iterations += mm.iterations;
  l1.evaluations += mm.evaluations;
  if (!l1.converged || l1.x.empty()) {
    mm.iterations = l1.iterations;
    mm.evaluations = l1.evaluations;
    return mm;
  }
  return l1;
}

DerivativeCheck check_derivatives(const FiniteProblem& fp, const std::vector<double>& x, double perturbation,
                                  double tolerance) {
  DerivativeCheck c;
  TuningOptions opt;
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = make_app(opt, 60.0);
  auto o = app->Options();
  o->SetStringValue("derivative_test", "first-order");
  o->SetNumericValue("derivative_test_perturbation", perturbation);
  o->SetNumericValue("derivative_test_tol", tolerance);
  o->SetStringValue("derivative_test_print_all", "no");
  o->SetIntegerValue("max_iter", 0);
  StringJournal* j = new StringJournal();
  Ipopt::SmartPtr<Ipopt::Journal> jp(j);
  j->SetAllPrintLevels(Ipopt::J_ITERSUMMARY);
  app->Jnlst()->AddJournal(jp);
  if (app->Initialize() != Ipopt::Solve_Succeeded) throw NumericalError("tuning: Ipopt failed to initialise");
  Ipopt::SmartPtr<Tnlp> nlp = new Tnlp(fp, x);
  c.code = static_cast<int>(app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(Ipopt::GetRawPtr(nlp))));
  c.log = j->text;
  if (c.log.find("No errors detected by derivative checker") != std::string::npos) {
    c.ran = true;
    c.errors = 0;
  } else {
    std::smatch m;
    if (std::regex_search(c.log, m, std::regex("Derivative checker detected ([0-9]+) error"))) {
      c.ran = true;
      c.errors = std::stoi(m[1].str());
    }
  }
  return c;
}

}  // namespace rgeso::tuning
