// The ANF of src/estimation exported at the controller's sample time
// (docs/implementation.md, "The ANF in C"): the estimator the config's `anf` section
// chooses, its coefficients, C99 code that runs it sample for sample as the C++
// estimator does, and the C++ estimator's own run on a test signal (anf_vectors.csv).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "estimation/anf.h"
#include "estimation/monte_carlo.h"
#include "implementation/options.h"

namespace rgeso::implementation {

struct AnfExport {
  estimation::Method method = estimation::Method::rlm;
  estimation::AnfOptions options;      // sample_time = the controller's T; options.supervision set
  std::vector<double> omega_initial;   // rad/s; initial estimates: the disturbances' nominal frequencies
  estimation::FrequencyBounds bounds;  // rad/s; supervision bounds (46): the disturbances' min, max
  std::vector<double> amplitudes;      // 1; m_i of the test signal (the section's amplitudes, else 1)
  std::uint64_t seed = 1;              // the test signal's noise seed (anf.seed)
};

// The estimator of a parsed `anf` section (its sample_time already the controller's T):
// the first of anf.methods; supervision on when anf.supervision lists true (the bounds
// come from the disturbances); initial estimates the disturbances' nominal frequencies
// (the campaign's initial_fraction is a Monte Carlo setting, not used here).
AnfExport anf_export(const estimation::CampaignOptions& campaign);

// The C++ estimator (make_estimator) on v[k] = sum_i m_i sin(phi_i[k]) + n[k]: each
// frequency at omega_initial[i] for the first half, then stepped to the middle of the
// upper half of its range, omega_i + (omega_i^+ - omega_i) / 2 (of the lower half when
// omega_i^+ = omega_i), phases continuous; n white Gaussian (NoiseGenerator(seed)) at
// SNR 10 dB (total sinusoid power over noise power). estimates[k] = frequencies() after
// sample k (rad/s, folded, estimator order), truth[k] the true frequencies at k.
struct AnfVectors {
  std::vector<double> v;
  std::vector<std::vector<double>> estimates, truth;
};
AnfVectors anf_vectors(const AnfExport& a, std::size_t samples = 4000);

// anf.h / anf.c: C99, no dependency but <math.h>; `<prefix>anf_real` double or float;
// <prefix>anf_init, <prefix>anf_step(ctx, v, omega) (v: the controller's f_hat of the
// same sample; omega: the N estimates in rad/s, ready for <prefix>controller_set_frequency),
// <prefix>anf_frequencies, <prefix>anf_set_adaptation. The arithmetic is the C++
// estimator's, operation for operation (prefilter, (24)-(46) or A(33)-(38)).
struct GeneratedAnf {
  std::string header;  // anf.h
  std::string source;  // anf.c
};
GeneratedAnf generate_anf_code(const AnfExport& a, Precision precision, const std::string& prefix = "rgeso_");

}  // namespace rgeso::implementation
