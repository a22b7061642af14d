#include "io/analysis_result.h"

#include <cmath>

#include "observer/warnings.h"

namespace rgeso::io {

DesignResult design_result(const ClosedLoop& loop) {
  DesignResult d;
  const LoopStructure& s = loop.structure();
  d.observer = s.observer;
  d.omega_o = loop.design().omega_o;
  for (const auto& r : loop.design().resonances) {
    d.zeta_n.push_back(r.zeta_n);
    d.zeta_d.push_back(r.zeta_d);
    d.resonance_frequencies.push_back(r.omega);
    d.resonant_peak_db.push_back(20.0 * std::log10(r.zeta_n / r.zeta_d));  // 20 log10 k_ir (8)
  }
  d.controller_gains = s.k;
  const auto& l = loop.observer_gains();
  d.observer_gains.assign(l.begin() + 1, l.end());
  d.state_feedback = s.feedback;
  d.reference = s.reference;
  d.plant_states = s.n_o;
  d.disturbance_states = s.m;
  return d;
}

std::vector<ConstraintResult> constraint_results(const std::vector<ConstraintValue>& cs) {
  std::vector<ConstraintResult> out;
  for (const ConstraintValue& c : cs) {
    ConstraintResult r;
    r.name = c.kind;
    if (c.index >= 0) r.index = c.index;
    if (at_frequency(c.kind)) r.frequency = c.frequency;
    (c.in_db ? r.value_db : r.value) = c.value;
    (c.in_db ? r.limit_db : r.limit) = c.limit;
    r.satisfied = c.satisfied;
    r.active = c.active;
    r.violation = c.violation;
    out.push_back(r);
  }
  return out;
}

AnalysisResult analysis_result(const ClosedLoop& loop, const LoopAnalysis& a, const std::vector<ConstraintValue>& cs) {
  AnalysisResult r;
  r.design = design_result(loop);
  r.closed_loop = a.poles;
  r.margins.margins = a.margins;
  r.margins.modulus_margin = 1.0 / a.sensitivity_peak.gain;
  r.margins.sensitivity_peak_db = 20.0 * std::log10(a.sensitivity_peak.gain);
  r.margins.sensitivity_peak_frequency = a.sensitivity_peak.frequency;
  r.margins.disk_margin = a.disk_margin;
  // A peak at w -> inf (the limit, docs/margins.md) has an infinite frequency: null.
  r.hinf.gdy_peak_db = 20.0 * std::log10(a.gdy_peak.gain);
  r.hinf.frequency = a.gdy_peak.frequency;
  r.warnings = robustness_warnings(a);
  r.constraints = constraint_results(cs);
  r.spec_met = all_satisfied(cs);
  return r;
}

}  // namespace rgeso::io
