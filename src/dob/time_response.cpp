#include "dob/time_response.h"

#include <cmath>
#include <limits>

#include "algebra/errors.h"
#include "algebra/linalg.h"
#include "dob/loop_analysis.h"
#include "lti/discrete.h"

namespace rgeso::dob {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The first non-zero Markov parameter of (A, b, c): its value and order k.
double markov(const Matrix& A, const Vector& b, const RowVector& c, int& k) {
  Vector v = b;
  for (k = 0; k < A.rows(); ++k) {
    const double m = c * v;
    if (std::abs(m) > 1e-10 * c.norm() * v.norm()) return m;
    v = A * v;
  }
  return 0.0;
}

double rms(const std::vector<double>& x) {
  if (x.empty()) return kNaN;
  double s = 0.0;
  for (double v : x) s += v * v;
  return std::sqrt(s / static_cast<double>(x.size()));
}

double peak(const std::vector<double>& x) {
  if (x.empty()) return kNaN;
  double s = 0.0;
  for (double v : x) s = std::max(s, std::abs(v));
  return s;
}

}  // namespace

TimeResponse time_response(const DobDesign& d, const ControllerOptions& controller, const TimeResponseOptions& o) {
  const std::string f = "dob.simulation";
  const Plant tp = make_plant(o.plant, field_path(f, "plant"), d.rank_tolerance);
  if (tp.m() != d.plant.m())
    throw InvalidArgument(field_path(f, "plant.B"), "must have " + std::to_string(d.plant.m()) + " columns (as plant.state_space.B)");
  if (tp.l() != d.plant.l())
    throw InvalidArgument(field_path(f, "plant.C"), "must have " + std::to_string(d.plant.l()) + " rows (as plant.state_space.C)");
  const bool velocity = !o.velocity_true.empty() || !o.velocity_estimate.empty();
  if (velocity && static_cast<int>(o.velocity_true.size()) != tp.n())
    throw InvalidArgument(field_path(f, "velocity_true"), "must have the true plant's " + std::to_string(tp.n()) + " entries");
  if (velocity && static_cast<int>(o.velocity_estimate.size()) != d.plant.n())
    throw InvalidArgument(field_path(f, "velocity_estimate"), "must have n = " + std::to_string(d.plant.n()) + " entries");
  if (o.disturbance.amplitudes.size() != d.model.omega.size())
    throw InvalidArgument(field_path(f, "disturbance.amplitudes"), "must have one entry per omega (" +
                                                                       std::to_string(d.model.omega.size()) + "), got " +
                                                                       std::to_string(o.disturbance.amplitudes.size()));
  const double h = o.step;
  const long long start_steps = std::llround(o.disturbance.start / h);
  if (std::abs(static_cast<double>(start_steps) * h - o.disturbance.start) > 1e-9 * std::max(h, o.disturbance.start))
    throw InvalidArgument(field_path(f, "disturbance.start"), "must be a whole number of steps (" + format_value(h) + " s)");
  const long long steps = std::llround(o.duration / h);
  if (steps > 20000000) throw InvalidArgument(field_path(f, "step"), "gives more than 2e7 steps over the duration");
  const long long recorded = steps / o.record_every + 1;
  if (static_cast<double>(recorded) > kMaxRecordedSteps)
    throw InvalidArgument(field_path(f, "record_every"),
                          "keeps " + std::to_string(recorded) + " of the " + std::to_string(steps) +
                              " steps, more than the budget of " + format_value(kMaxRecordedSteps) +
                              " recorded steps of a run (the rows of dob_traces.csv per method); needs at least " +
                              std::to_string((steps + static_cast<long long>(kMaxRecordedSteps) - 2) /
                                             (static_cast<long long>(kMaxRecordedSteps) - 1)));

  const NominalGains g = nominal_gains(d.plant, controller, d.rank_tolerance);
  TimeResponse result;
  result.step = h;
  {
    int k_true = 0, k_nom = 0;
    const double mt = markov(tp.A, tp.B.col(0), tp.C.row(g.tracked_output), k_true);
    const double mn = markov(d.plant.A, d.plant.B.col(0), d.plant.C.row(g.tracked_output), k_nom);
    result.true_b_ratio = (k_true == k_nom && mn != 0.0) ? mt / mn : kNaN;
  }
  Matrix Ax;
  RowVector Cx;
  harmonic_generator(d.model.omega, Ax, Cx);
  const int p = static_cast<int>(Ax.rows());
  Vector chi0 = Vector::Zero(p);
  chi0(0) = o.disturbance.bias;
  for (std::size_t k = 0; k < d.model.omega.size(); ++k) chi0(2 + 2 * static_cast<int>(k)) = o.disturbance.amplitudes[k];
  // chi = [d_0; s_1; c_1; ...] with s_k(0) = 0, c_k(0) = a_k: s_k = a_k sin(w_k (t - start)).
  for (std::size_t k = 0; k < d.model.omega.size(); ++k) {
    const int i = 1 + 2 * static_cast<int>(k);
    chi0(i) = 0.0;
    chi0(i + 1) = o.disturbance.amplitudes[k];
  }

  const std::string fo = field_path(f, "observer_pole");
  const std::vector<ObserverController> observers = {prop_observer(d), pio_observer(d.plant, o.observer_pole, fo),
                                                     fm_observer(d.plant, d.model.omega, o.observer_pole, fo)};
  for (const ObserverController& obs : observers) {
    const ControlledLoop c = controlled_loop(tp, g, obs);
    const int N = static_cast<int>(c.A.rows()), np = c.plant_states, no = c.observer_states;
    // z = [x_cl; chi; r]: one autonomous system.
    Matrix Z = Matrix::Zero(N + p + 1, N + p + 1);
    Z.topLeftCorner(N, N) = c.A;
    Z.block(0, N, N, p) = c.Bd * Cx;
    Z.block(0, N + p, N, 1) = c.Br;
    Z.block(N, N, p, p) = Ax;
    // States from 1e-3 (the integrator) to 1e9 (the filter's): the exponential of the
    // balanced matrix (exact power-of-two similarity) keeps the small ones accurate.
    Vector scale;
    const Matrix Zb = balance(Z * h, &scale);
    const Matrix Phi = scale.asDiagonal() * matrix_exponential(Zb) * scale.cwiseInverse().asDiagonal();
    Vector z = Vector::Zero(N + p + 1);
    z(N + p) = o.reference;
    TimeResponseRun run;
    run.method = obs.method;
    run.observer_order = obs.order();
    run.stable = true;
    for (const cplx& pole : eigenvalues_balanced(c.A))
      if (!(pole.real() < -1e-9 * std::max(1.0, std::abs(pole)))) run.stable = false;
    if (!run.stable) {
      // An unstable loop is an answer, not a trace: its metrics stay NaN.
      run.peak_error = run.rms_error = run.peak_velocity_error = run.rms_velocity_error = kNaN;
      run.harmonic_residual.assign(d.model.omega.size(), kNaN);
      result.runs.push_back(std::move(run));
      continue;
    }
    const RowVector vt = velocity ? RowVector(Eigen::Map<const RowVector>(o.velocity_true.data(), tp.n())) : RowVector();
    const RowVector ve =
        velocity ? RowVector(Eigen::Map<const RowVector>(o.velocity_estimate.data(), d.plant.n())) : RowVector();
    const RowVector Gx = -g.K * obs.Cx - obs.Cd, Gy = -g.K * obs.Dx - obs.Dd;
    std::vector<double> err, verr;
    std::vector<double> t_after;
    for (long long k = 0; k <= steps; ++k) {
      if (k == start_steps) z.segment(N, p) = chi0;
      const double t = static_cast<double>(k) * h;
      const Vector xp = z.head(np), xo = z.segment(np, no);
      const Vector y = tp.C * xp;
      const double e = y(g.tracked_output) - o.reference;
      const Vector xhat = obs.Cx * xo + obs.Dx * y;
      const double dh = (obs.Cd * xo + obs.Dd * y)(0);
      double vel = kNaN, vel_hat = kNaN;
      if (velocity) {
        vel = vt * xp;
        vel_hat = ve * xhat;
      }
      if (k >= start_steps) {
        err.push_back(e);
        t_after.push_back(t);
        if (velocity) verr.push_back(vel_hat - vel);
      }
      if (k % o.record_every == 0) {
        run.t.push_back(t);
        run.y.push_back(y(g.tracked_output));
        run.velocity.push_back(vel);
        run.velocity_estimate.push_back(vel_hat);
        run.d_hat.push_back(dh);
        run.u.push_back((Gx * xo + Gy * y)(0) + g.k0 * z(np + no));
      }
      if (!z.allFinite()) throw NumericalError("dob simulation: the state of the " + to_string(obs.method) + " loop is not finite at t = " + format_value(t));
      z = Phi * z;
    }
    run.peak_error = peak(err);
    run.rms_error = rms(err);
    run.peak_velocity_error = velocity ? peak(verr) : kNaN;
    run.rms_velocity_error = velocity ? rms(verr) : kNaN;
    // Fourier amplitude over whole periods in the second half of [start, duration].
    const double t0 = o.disturbance.start + 0.5 * (o.duration - o.disturbance.start);
    for (double w : d.model.omega) {
      const double period = 2.0 * M_PI / w;
      const double periods = std::floor((o.duration - t0) / period + 1e-9);
      if (periods < 1.0 || err.empty()) {
        run.harmonic_residual.push_back(kNaN);
        continue;
      }
      const double t_end = o.duration, t_begin = t_end - periods * period;
      cplx acc = 0.0;
      std::size_t count = 0;
      for (std::size_t i = 0; i < t_after.size(); ++i) {
        if (t_after[i] < t_begin - 1e-12 || t_after[i] >= t_end - 0.5 * h) continue;
        acc += err[i] * std::exp(cplx(0.0, -w * t_after[i]));
        ++count;
      }
      run.harmonic_residual.push_back(count > 0 ? 2.0 * std::abs(acc) / static_cast<double>(count) : kNaN);
    }
    result.runs.push_back(std::move(run));
  }
  return result;
}

}  // namespace rgeso::dob
