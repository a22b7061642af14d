#include "implementation/export.h"

#include <cmath>

#include "algebra/errors.h"
#include "implementation/codegen.h"

namespace rgeso::implementation {

namespace {
constexpr double kPi = 3.14159265358979323846;

std::string name_of(const ConstraintValue& c) {
  return to_string(c.kind) + (c.index >= 0 ? "[" + std::to_string(c.index) + "]" : "");
}
}  // namespace

Degradation compare(const LoopAnalysis& cont, const std::vector<ConstraintValue>& continuous_constraints, const SampledAnalysis& s) {
  Degradation d;
  if (cont.poles.stable && !s.stable) d.failed.push_back("stability");
  for (const ConstraintValue& c : continuous_constraints) {
    if (!c.satisfied || c.kind == ConstraintKind::stability) continue;  // stability: from the poles above
    for (const ConstraintValue& x : s.constraints)
      if (x.kind == c.kind && x.index == c.index && !x.satisfied) d.failed.push_back(name_of(x));
  }
  return d;
}

double highest_required_frequency(const ClosedLoop& loop, const std::vector<Disturbance>& dist,
                                  const std::vector<ConstraintValue>& constraints) {
  double w = 0.0;
  for (const Disturbance& d : dist) w = std::max({w, d.frequency, d.max});
  for (const Resonance& r : loop.design().resonances) w = std::max(w, r.omega);
  for (const ConstraintValue& c : constraints)
    // A goal without a frequency (a gain margin with no phase crossing: infinite) bounds nothing.
    if (at_frequency(c.kind) && c.kind != ConstraintKind::hinf && std::isfinite(c.frequency)) w = std::max(w, c.frequency);
  return w;
}

SearchResult minimum_sampling_frequency(const ClosedLoop& loop, const LoopAnalysis& cont,
                                        const std::vector<ConstraintValue>& continuous_constraints, const std::vector<Disturbance>& dist,
                                        const ImplementationOptions& opt, const Requirements& req) {
  SearchResult r;
  const double wmax = highest_required_frequency(loop, dist, continuous_constraints);
  r.lower_bound_hz = wmax / kPi;
  auto passes = [&](double fs) {
    ++r.evaluations;
    const DiscreteController c = discretise(loop, 1.0 / fs, opt);
    const SampledAnalysis s = analyse_sampled(loop, cont, c, req.spec, req.design_frequencies);
    return compare(cont, continuous_constraints, s).ok();
  };
  const double wc = cont.margins.crossover_frequency.value_or(wmax);
  double top = std::max(1000.0 * r.lower_bound_hz, 100.0 * wc / kPi);
  // A delay given in seconds grows in samples with f_s: the scan stops where it reaches the
  // 100 samples a controller may delay.
  if (opt.delay_s && *opt.delay_s > 0) top = std::min(top, 100.0 / *opt.delay_s);
  double lo = 1.01 * r.lower_bound_hz, hi = lo;
  if (!passes(hi)) {
    for (;;) {
      lo = hi;
      hi *= 1.1;
      if (hi > top) {
        r.sampling_frequency_hz = lo;
        return r;
      }
      if (passes(hi)) break;
    }
    while (hi / lo > 1.005) {
      const double mid = std::sqrt(lo * hi);
      (passes(mid) ? hi : lo) = mid;
    }
  }
  r.found = true;
  r.sampling_frequency_hz = hi;
  r.highest_failing_hz = hi == lo ? 0.0 : lo;
  return r;
}

TestVectors test_vectors(const DiscreteController& c, int samples) {
  const int q = c.q;
  const double T = c.sample_time;
  TestVectors v;
  v.inputs = Eigen::MatrixXd::Zero(3 * samples, 1 + q);
  v.u.resize(3 * samples);
  v.f_hat.resize(3 * samples);
  const DiscreteStateSpace fh = assemble_f_hat(c);
  std::vector<double> freqs;
  for (const Resonance& r : c.resonances) freqs.push_back(r.omega);
  for (double f : {0.05, 0.2, 0.6}) freqs.push_back(f * kPi / T);
  const double w0 = 1.0, w1 = 0.8 * kPi / T, dur = samples * T;
  for (int block = 0; block < 3; ++block) {
    Eigen::MatrixXd in = Eigen::MatrixXd::Zero(samples, 1 + q);
    for (int k = 0; k < samples; ++k) {
      const double t = k * T;
      if (block == 0) {
        in(k, 0) = 1.0;
      } else if (block == 1) {
        // y = sin(phi), phi = w0 t + (w1 - w0) t^2 / (2 dur); derivatives by the chain rule.
        const double phi = w0 * t + (w1 - w0) * t * t / (2 * dur), dphi = w0 + (w1 - w0) * t / dur,
                     ddphi = (w1 - w0) / dur;
        const double y[3] = {std::sin(phi), dphi * std::cos(phi), ddphi * std::cos(phi) - dphi * dphi * std::sin(phi)};
        for (int j = 0; j < q && j < 3; ++j) in(k, 1 + j) = 1e-3 * y[j];
      } else {
        for (double w : freqs) {
          double wj = 1.0;
          for (int j = 0; j < q; ++j, wj *= w) in(k, 1 + j) += 1e-3 * wj * std::sin(w * t + j * kPi / 2 + w);
        }
      }
    }
    const Eigen::MatrixXd out = simulate(c.assembled, in), fout = simulate(fh, in);
    for (int k = 0; k < samples; ++k) {
      v.signal.push_back(block == 0 ? "step" : block == 1 ? "chirp"
                                                          : "multisine");
      v.k.push_back(k);
      v.inputs.row(block * samples + k) = in.row(k);
      v.u(block * samples + k) = out(k, 0);
      v.f_hat(block * samples + k) = fout(k, 0);
    }
  }
  return v;
}

std::vector<SectionShift> float_section_shifts(const DiscreteController& c) {
  const DiscreteController f = rounded_to_float(c);
  std::vector<SectionShift> out;
  auto centre = [&](const Section& s) {
    const double x = -s.a1 / (1.0 + s.a2);
    return std::acos(std::max(-1.0, std::min(1.0, x))) / c.sample_time;
  };
  for (std::size_t i = 0; i < c.sections.size(); ++i)
    out.push_back({static_cast<int>(i), c.resonances[i].omega, centre(c.sections[i]), centre(f.sections[i])});
  return out;
}

}  // namespace rgeso::implementation
