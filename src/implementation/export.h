// The whole export (docs/implementation.md): the sampling frequency (given, or the
// lowest that meets the goals), the discrete controller, its sampled-data analysis next
// to the continuous one, the float re-analysis and the test vectors.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "implementation/controller.h"
#include "implementation/sampled_data.h"

namespace rgeso::implementation {

// What the sampled-data loop must keep: stability and every constraint the continuous
// loop meets (a constraint the continuous design already fails is reported, not
// required).
struct Requirements {
  const Spec* spec = nullptr;
  std::vector<double> design_frequencies;
};

struct Degradation {
  std::vector<std::string> failed;  // requirements the continuous loop meets and the sampled one does not
  bool ok() const { return failed.empty(); }
};

// Compares the sampled analysis with the continuous one (stable, each constraint by kind
// and index).
Degradation compare(const LoopAnalysis& continuous, const std::vector<ConstraintValue>& continuous_constraints,
                    const SampledAnalysis& sampled);

// The lowest frequency below which the sampling may not go: the Nyquist frequency must
// lie above every resonance, disturbance maximum and constraint frequency (rad/s).
double highest_required_frequency(const ClosedLoop& loop, const std::vector<Disturbance>& disturbances,
                                  const std::vector<ConstraintValue>& constraints);

struct SearchResult {
  bool found = false;                  // false: nothing up to the top of the scan passes
  double sampling_frequency_hz = 0.0;  // lowest found (the top of the scan when not found)
  double highest_failing_hz = 0.0;     // the failing end of the final bracket (0: the first f_s passed)
  double lower_bound_hz = 0.0;         // the Nyquist bound highest_required_frequency / pi
  int evaluations = 0;
  template <class A>
  void visit(A& a) {  // report keys (io/result_fields.h)
    a("found", found, "a rate up to the top of the scan meets the requirements");
    a("lower_bound_hz", lower_bound_hz, "the Nyquist bound: the highest required frequency / pi", "Hz");
    a("highest_tried_hz", sampling_frequency_hz, "the lowest passing f_s found (the top of the scan when none)", "Hz");
    a("highest_failing_hz", highest_failing_hz, "the failing end of the final bracket (0: the first f_s passed)", "Hz");
    a("evaluations", evaluations, "sampled-data analyses the search ran");
  }
};

// The lowest f_s (Hz) at which the sampled loop passes (compare().ok()): a geometric scan
// upwards from 1.01 x the Nyquist bound with ratio 1.1 to the first passing f_s, then
// bisection (in log f) between it and the last failing one to 0.5 %. When nothing up to
// max(1000 x the bound, 100 x W_c / pi) passes, found is false (an answer, not an error).
// With a delay in seconds (options.delay_s) the top is at most the f_s where the delay is
// 100 samples.
SearchResult minimum_sampling_frequency(const ClosedLoop& loop, const LoopAnalysis& continuous,
                                        const std::vector<ConstraintValue>& continuous_constraints,
                                        const std::vector<Disturbance>& disturbances,
                                        const ImplementationOptions& options, const Requirements& req);

// The tool's double-precision run of the assembled controller on a step of r (y = 0), a
// chirp on y (r = 0; 1 rad/s to 0.8 pi / T, derivatives analytic) and a multisine on y
// at the resonance frequencies and 3 more; each from zero state, `samples` long.
struct TestVectors {
  std::vector<std::string> signal;  // "step", "chirp", "multisine" per row
  std::vector<int> k;
  Eigen::MatrixXd inputs;  // r, y, ..., y^(q-1)
  Eigen::VectorXd u;
  Eigen::VectorXd f_hat;  // the observer's f_hat (assemble_f_hat) on the same inputs
};
TestVectors test_vectors(const DiscreteController& c, int samples = 1000);

// Where the float coefficients move a section's resonance: the centre frequency
// acos(-a1 / (1 + a2)) / T of each section in double and float (rad/s).
struct SectionShift {
  int index = 0;
  double omega = 0.0, centre_double = 0.0, centre_float = 0.0;
  template <class A>
  void visit(A& a) {  // report keys (io/result_fields.h)
    a("index", index, "the resonance, 0-based");
    a("omega", omega, "its w_i", "rad/s");
    a("centre_double", centre_double, "the section's centre frequency with double coefficients", "rad/s");
    a("centre_float", centre_float, "with the coefficients rounded to float", "rad/s");
  }
};
std::vector<SectionShift> float_section_shifts(const DiscreteController& c);

}  // namespace rgeso::implementation
