#include "dob/loop_analysis.h"

#include <algorithm>
#include <cmath>

#include "algebra/errors.h"
#include "algebra/linalg.h"

namespace rgeso::dob {
namespace {

// (s I - A)^-1 b at s, one output row c.
cplx response(const Matrix& A, const Vector& b, const RowVector& c, cplx s) {
  const Eigen::MatrixXcd M = s * Eigen::MatrixXcd::Identity(A.rows(), A.cols()) - A.cast<cplx>();
  const Eigen::VectorXcd x = M.partialPivLu().solve(b.cast<cplx>());
  return (c.cast<cplx>() * x)(0);
}

void add_features(const std::vector<cplx>& roots, std::vector<FrequencyFeature>& f) {
  for (const cplx& r : roots)
    if (std::abs(r) > 1e-9) f.push_back({std::abs(r), std::abs(r.real())});
}

}  // namespace

ControlledLoop controlled_loop(const Plant& true_plant, const NominalGains& g, const ObserverController& o) {
  const int np = true_plant.n(), no = o.order(), N = np + no + 1;
  if (true_plant.m() != 1) throw InvalidArgument("dob.simulation.plant.B", "must have one input (one column)");
  if (true_plant.l() != static_cast<int>(o.By.cols()))
    throw InvalidArgument("dob.simulation.plant.C", "must have as many outputs as the nominal plant (" +
                                                        std::to_string(o.By.cols()) + ")");
  // u = Gx x_o + Gy y + k0 q.
  const RowVector Gx = -g.K * o.Cx - o.Cd;
  const RowVector Gy = -g.K * o.Dx - o.Dd;
  const Vector b = true_plant.B.col(0);
  ControlledLoop c;
  c.plant_states = np;
  c.observer_states = no;
  c.A = Matrix::Zero(N, N);
  c.A.block(0, 0, np, np) = true_plant.A + b * Gy * true_plant.C;
  c.A.block(0, np, np, no) = b * Gx;
  c.A.block(0, np + no, np, 1) = b * g.k0;
  c.A.block(np, 0, no, np) = o.By * true_plant.C + o.Bu.col(0) * Gy * true_plant.C;
  c.A.block(np, np, no, no) = o.A + o.Bu.col(0) * Gx;
  c.A.block(np, np + no, no, 1) = o.Bu.col(0) * g.k0;
  c.A.block(np + no, 0, 1, np) = -true_plant.C.row(g.tracked_output);
  c.Br = Vector::Zero(N);
  c.Br(np + no) = 1.0;
  c.Bd = Vector::Zero(N);
  c.Bd.head(np) = true_plant.F;
  c.Cy = RowVector::Zero(N);
  c.Cy.head(np) = true_plant.C.row(g.tracked_output);
  // Open at the plant input v: x_p' = A_p x_p + b v, x_o' = A_o x_o + Bu v + By y, q' = -y_t.
  Matrix Ao = Matrix::Zero(N, N);
  Ao.block(0, 0, np, np) = true_plant.A;
  Ao.block(np, 0, no, np) = o.By * true_plant.C;
  Ao.block(np, np, no, no) = o.A;
  Ao.block(np + no, 0, 1, np) = -true_plant.C.row(g.tracked_output);
  Matrix Bo = Matrix::Zero(N, 1);
  Bo.block(0, 0, np, 1) = b;
  Bo.block(np, 0, no, 1) = o.Bu.col(0);
  Matrix Co = Matrix::Zero(1, N);
  Co.block(0, 0, 1, np) = Gy * true_plant.C;
  Co.block(0, np, 1, no) = Gx;
  Co(0, np + no) = g.k0;
  c.open_at_input = StateSpace{Ao, Bo, Co, Matrix::Zero(1, 1)};
  return c;
}

DobLoopAnalysis analyse_observer_loop(const Plant& nominal, const Plant* true_plant, const NominalGains& gains,
                                      const ObserverController& obs, const std::vector<double>& omega) {
  const Plant& tp = true_plant ? *true_plant : nominal;
  const ControlledLoop c = controlled_loop(tp, gains, obs);
  DobLoopAnalysis a;
  a.method = obs.method;
  a.gains = gains;
  a.observer_order = obs.order();
  a.controller_order = obs.order() + 1;
  a.poles = eigenvalues_balanced(c.A);
  a.stable = true;
  a.spectral_abscissa = -std::numeric_limits<double>::infinity();
  for (const cplx& p : a.poles) {
    a.spectral_abscissa = std::max(a.spectral_abscissa, p.real());
    if (!(p.real() < -1e-9 * std::max(1.0, std::abs(p)))) a.stable = false;
  }
  const Matrix A = c.A;
  const Vector Bd = c.Bd;
  const RowVector Cy = c.Cy;
  a.gdy = [A, Bd, Cy](double w) { return response(A, Bd, Cy, cplx(0.0, w)); };
  const StateSpace open = c.open_at_input;
  a.loop = [open](double w) { return -open.transfer(cplx(0.0, w)); };

  std::vector<FrequencyFeature> features;
  add_features(a.poles, features);
  add_features(eigenvalues_balanced(open.A), features);
  for (double w : omega) features.push_back({w, 0.0});
  if (features.empty()) features.push_back({1.0, 0.0});
  const std::vector<double> grid = make_grid(features);
  a.margins = compute_margins(a.loop, sample_adaptive(a.loop, grid));
  a.gdy_samples = sample_adaptive(a.gdy, grid);
  a.gdy_peak = peak_gain(a.gdy, a.gdy_samples, 0.0);
  for (double w : omega) a.gdy_at_harmonics.push_back(std::abs(a.gdy(w)));
  a.gdy_dc = a.stable ? std::abs(response(A, Bd, Cy, cplx(0.0, 0.0))) : std::numeric_limits<double>::quiet_NaN();
  return a;
}

DobLoopAnalysis analyse_dob_loop(const DobDesign& design, const ControllerOptions& controller,
                                 const Plant* true_plant) {
  const NominalGains g = nominal_gains(design.plant, controller, design.rank_tolerance);
  return analyse_observer_loop(design.plant, true_plant, g, prop_observer(design), design.model.omega);
}

}  // namespace rgeso::dob
