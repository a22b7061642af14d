// The sampled-data loop (docs/implementation.md): the plant discretised exactly by
// zero-order hold, u[k] reaching it (K + f) T later (K = delay_samples whole samples
// outside the plant, the fraction f inside its ZOH), the discrete controller in
// the loop; margins with the loop broken at the plant input, closed-loop poles in z,
// G_d^y up to the Nyquist frequency and the constraints of the spec in discrete time.
#pragma once

#include <optional>
#include <vector>

#include "implementation/controller.h"
#include "observer/analysis.h"
#include "observer/spec.h"

namespace rgeso::implementation {

// ZOH of Gp with outputs y, y', ..., y^(q-1) (s^j Np / Dp, built in the time unit T).
// With a fraction f in (0, 1) of a sample of input delay (the held input switches at
// k T + f T), exact by state augmentation: the two sub-intervals' ZOH and the previous
// input as one more state (docs/implementation.md). Throws InvalidArgument when a
// measured derivative of the plant is improper or f is outside [0, 1).
DiscreteStateSpace plant_zoh(const LoopStructure& st, double sample_time, double fraction = 0.0);
// The continuous plant of plant_zoh with outputs y, ..., y^(q-1), in the time unit T (its
// zoh(p, h) is the map over h T, in the same state coordinates for every h).
StateSpace plant_continuous(const LoopStructure& st, double sample_time);

// The discrete controller's responses at z: u = C_r(z) r + sum_j C_j(z) y^(j), from the
// blocks (core, sections, reference, the observer's delay z^-K), not the assembled state
// space. Element 0 is C_r, element 1 + j is C_j.
std::vector<cplx> controller_response(const DiscreteController& c, cplx z);

struct SampledLoop {
  const DiscreteController* controller = nullptr;
  DiscreteStateSpace plant;
  // L(z) = -z^-K sum_j C_j(z) P_j(z), broken at the plant input (negative feedback: L = C_F Gp
  // in continuous time).
  cplx loop(double w) const;
  cplx gdy(double w) const;          // y / d for d added at the plant input: P_0 / (1 + L)
  cplx sensitivity(double w) const;  // 1 / (1 + L)
  // The closed loop (r = 0): states (controller, plant, plant-side delay u[k-1..k-K]).
  Eigen::MatrixXd closed_loop_matrix() const;
};

SampledLoop sampled_loop(const DiscreteController& c, const LoopStructure& st);

// The closed-loop poles of a sampled loop: z from the eigenvalues of its delta-operator
// matrix (closed_loop_matrix() - I) / T, each (z = 0 left out) as s = ln(z) / T, the
// abscissa max Re s, the spectral radius and stability as analyse_sampled judges them.
struct SampledPoles {
  std::vector<cplx> z;
  ClosedLoopPoles s;  // poles, spectral_abscissa (-inf with none), stable
  double spectral_radius = 0.0;
};
SampledPoles sampled_poles(const SampledLoop& loop);

struct SampledAnalysis {
  std::vector<cplx> poles;       // eigenvalues of the closed-loop matrix (z), from its delta form
  double spectral_radius = 0.0;  // max |z|
  bool stable = false;           // every pole: Re ln(z) / T < -1e-9 max(1, |ln(z) / T|) (as continuous poles)
  // The analysis in the form the spec's constraint evaluation reads: poles as
  // s = ln(z) / T (z = 0 left out), abscissa ln(spectral radius) / T, margins of L(z),
  // ||G_d^y||, ||S|| and the disk margin (from |S - 1/2|) over [0, pi / T].
  LoopAnalysis analysis;
  std::vector<ConstraintValue> constraints;  // empty without a spec
  // The report keys of its closed loop (io/result_fields.h); the margins, peaks and
  // constraints are written beside it by the report.
  template <class A>
  void visit(A& a) {
    a("stable", stable, "every pole z has Re ln(z) / T < 0 (to the tolerance of docs/implementation.md)");
    a("spectral_radius", spectral_radius, "max |z| over the closed-loop poles (stable: < 1)");
    a("spectral_abscissa_equivalent", analysis.poles.spectral_abscissa, "ln(spectral radius) / T, as a continuous max Re p",
      "rad/s");
    a("poles", poles, "the closed-loop poles z, from the delta form of the closed-loop matrix");
  }
};

// `continuous` is the analysis of `loop` (its features seed the grid). The constraints of
// `spec` (when given) are evaluated by the spec's own evaluation on the discrete analysis,
// with S_i and P_i re-evaluated on the discrete G_d^y at their frequencies.
SampledAnalysis analyse_sampled(const ClosedLoop& loop, const LoopAnalysis& continuous, const DiscreteController& c,
                                const Spec* spec = nullptr, const std::vector<double>& design_frequencies = {},
                                const GridOptions& grid_options = {});

}  // namespace rgeso::implementation
