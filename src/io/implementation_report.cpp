#include "io/implementation_report.h"

#include <cmath>
#include <sstream>

#include "estimation/prefilter.h"
#include "io/format.h"

namespace rgeso::io {

namespace {

using implementation::DiscreteController;

// ",x" at 17 significant digits (test vectors that a double reads back exactly).
void put_exact(std::ostream& o, double x) { o << ',' << format_number(x, "%.17g"); }

json matrix_json(const Eigen::MatrixXd& M) { return ResultWriter::value(rows_of(M)); }

std::vector<std::vector<double>> sections_of(const DiscreteController& c) {
  std::vector<std::vector<double>> a;
  for (const auto& s : c.sections) a.push_back({s.b0, s.b1, s.b2, s.a1, s.a2});
  return a;
}

std::vector<std::vector<double>> delta_sections_of(const DiscreteController& c) {
  std::vector<std::vector<double>> a;
  for (const auto& r : c.resonances) {
    const auto d = implementation::resonant_delta_section(c.method, c.sample_time, r);
    a.push_back({d.g0, d.g1, d.g2, d.d1, d.d2});
  }
  return a;
}

ContinuousLoopResult continuous_result(const LoopAnalysis& a, const std::vector<ConstraintValue>& cs) {
  return {a, 20.0 * std::log10(a.gdy_peak.gain), 1.0 / a.sensitivity_peak.gain, constraint_results(cs)};
}

std::string fmt(const std::optional<double>& v, const char* f = "%.4g") { return v ? format_number(*v, f) : "-"; }

std::string diff(const std::optional<double>& d, const std::optional<double>& c, const char* f = "%+.3g") {
  return d && c ? format_number(*d - *c, f) : "-";
}

std::optional<double> db_of(const Peak& p) { return 20.0 * std::log10(p.gain); }

}  // namespace

std::vector<std::string> float_warnings(const workflow::ExportRun& f) {
  std::vector<std::string> w;
  if (!f.rounded) return w;
  for (const auto& s : f.shifts) {
    const double rel = std::abs(s.centre_float - s.centre_double) / s.omega;
    if (rel > 1e-4)
      w.push_back("float coefficients move resonance " + std::to_string(s.index) + " (" + format_number(s.omega) +
                  " rad/s): section centre " + format_number(s.centre_double, "%.8g") + " -> " +
                  format_number(s.centre_float, "%.8g") + " rad/s (" + format_number(100 * rel, "%.3g") + " %)");
  }
  const Margins& a = f.sampled.analysis.margins;
  const Margins& b = f.rounded->analysis.margins;
  if (a.gain_margin_db.has_value() != b.gain_margin_db.has_value() ||
      (a.gain_margin_db && std::abs(*a.gain_margin_db - *b.gain_margin_db) > 0.1))
    w.push_back("float coefficients move the gain margin: " + fmt(a.gain_margin_db) + " -> " + fmt(b.gain_margin_db) + " dB");
  if (a.phase_margin_deg.has_value() != b.phase_margin_deg.has_value() ||
      (a.phase_margin_deg && std::abs(*a.phase_margin_deg - *b.phase_margin_deg) > 0.1))
    w.push_back("float coefficients move the phase margin: " + fmt(a.phase_margin_deg) + " -> " + fmt(b.phase_margin_deg) +
                " deg");
  for (std::size_t i = 0; i < f.sampled.constraints.size() && i < f.rounded->constraints.size(); ++i) {
    const ConstraintValue &x = f.sampled.constraints[i], &y = f.rounded->constraints[i];
    if (x.in_db && std::abs(x.value - y.value) > 0.1)
      w.push_back("float coefficients move " + to_string(x.kind) + (x.index >= 0 ? "[" + std::to_string(x.index) + "]" : "") +
                  ": " + format_number(x.value, "%.5g") + " -> " + format_number(y.value, "%.5g") + " dB");
  }
  if (f.sampled.stable && !f.rounded->stable) w.push_back("float coefficients make the sampled-data loop unstable");
  return w;
}

ImplementationResult implementation_result(const workflow::ExportRun& f) {
  const DiscreteController& c = f.controller;
  const implementation::SampledAnalysis& d = f.sampled;
  ImplementationResult r;
  r.run = f;
  r.sampling_frequency_hz = *f.options.sampling_frequency_hz;
  r.delay_s = (c.delay_samples + c.delay_fraction) * c.sample_time;
  r.sections = sections_of(c);
  r.delta_sections = delta_sections_of(c);
  r.state_space = state_space_rows(c.assembled);
  r.gdy_peak_db = 20.0 * std::log10(d.analysis.gdy_peak.gain);
  r.modulus_margin = 1.0 / d.analysis.sensitivity_peak.gain;
  r.constraints = constraint_results(d.constraints);
  r.continuous = continuous_result(f.continuous, f.continuous_constraints);
  if (f.search)
    r.minimum_sampling_frequency_hz =
        f.search->found ? std::optional<double>(f.search->sampling_frequency_hz) : std::nullopt;
  if (f.rounded)
    r.rounded = RoundedResult{*f.rounded, constraint_results(f.rounded->constraints), f.rounded_degradation.failed, f.shifts};
  if (f.anf) r.anf = AnfFilesResult{*f.anf, f.anf->omega_initial.size(), {"anf.h", "anf.c", "anf.json", "anf_vectors.csv"}};
  return r;
}

json implementation_json(const workflow::ExportRun& f) { return write_result(implementation_result(f)); }

std::string implementation_markdown(const workflow::ExportRun& f) {
  const Margins& mc = f.continuous.margins;
  const Margins& md = f.sampled.analysis.margins;
  std::ostringstream o;
  o << "## Sampled-data loop\n\n"
    << "f_s = " << format_number(*f.options.sampling_frequency_hz, "%.6g") << " Hz (T = "
    << format_number(f.controller.sample_time, "%.6g") << " s), method `" << implementation::to_string(f.options.method)
    << "`, computation delay " << format_number(f.controller.delay_samples + f.controller.delay_fraction, "%.6g")
    << " sample(s), compensation `" << implementation::to_string(f.controller.compensation) << "`, precision `"
    << implementation::to_string(f.options.precision) << "`.";
  if (f.search && !f.search->found)
    o << " **No f_s up to " << format_number(f.search->sampling_frequency_hz, "%.5g")
      << " Hz meets the requirements** (search, " << f.search->evaluations
      << " evaluations); the figures below are at that f_s. The continuous rule W_c/pi gives "
      << fmt(mc.sampling_frequency_hz, "%.5g") << " Hz.";
  if (f.search && f.search->found)
    o << " Lowest f_s meeting the requirements (search, " << f.search->evaluations
      << " evaluations): " << format_number(f.search->sampling_frequency_hz, "%.5g") << " Hz; the continuous rule W_c/pi gives "
      << fmt(mc.sampling_frequency_hz, "%.5g") << " Hz; the Nyquist bound " << format_number(f.search->lower_bound_hz, "%.5g")
      << " Hz.";
  o << "\n\n| | continuous | sampled | change |\n|---|---|---|---|\n"
    << "| gain margin (dB) | " << fmt(mc.gain_margin_db) << " | " << fmt(md.gain_margin_db) << " | "
    << diff(md.gain_margin_db, mc.gain_margin_db) << " |\n"
    << "| phase margin (deg) | " << fmt(mc.phase_margin_deg) << " | " << fmt(md.phase_margin_deg) << " | "
    << diff(md.phase_margin_deg, mc.phase_margin_deg) << " |\n"
    << "| crossover W_c (rad/s) | " << fmt(mc.crossover_frequency) << " | " << fmt(md.crossover_frequency) << " | "
    << diff(md.crossover_frequency, mc.crossover_frequency) << " |\n"
    << "| delay margin (ms) | " << fmt(mc.delay_margin_s ? std::optional<double>(1e3 * *mc.delay_margin_s) : std::nullopt)
    << " | " << fmt(md.delay_margin_s ? std::optional<double>(1e3 * *md.delay_margin_s) : std::nullopt) << " | - |\n"
    << "| ||G_d^y||_inf (dB) | " << fmt(db_of(f.continuous.gdy_peak)) << " | " << fmt(db_of(f.sampled.analysis.gdy_peak))
    << " | " << diff(db_of(f.sampled.analysis.gdy_peak), db_of(f.continuous.gdy_peak)) << " |\n"
    << "| stable | " << (f.continuous.poles.stable ? "yes" : "no") << " | " << (f.sampled.stable ? "yes" : "no")
    << " (spectral radius " << format_number(f.sampled.spectral_radius, "%.9g") << ") | |\n";
  for (std::size_t i = 0; i < f.sampled.constraints.size(); ++i) {
    const ConstraintValue& d = f.sampled.constraints[i];
    if (!d.in_db) continue;
    const ConstraintValue* c = nullptr;
    for (const auto& x : f.continuous_constraints)
      if (x.kind == d.kind && x.index == d.index) c = &x;
    o << "| " << to_string(d.kind) << (d.index >= 0 ? "[" + std::to_string(d.index) + "]" : "") << " (dB, limit "
      << format_number(d.limit, "%.4g") << ") | " << (c ? format_number(c->value, "%.4g") : "-") << " | "
      << format_number(d.value, "%.4g") << (d.satisfied ? "" : " **fails**") << " | "
      << (c ? format_number(d.value - c->value, "%+.3g") : "-") << " |\n";
  }
  o << "\n";
  if (f.degradation.ok())
    o << "The sampled-data loop keeps every requirement the continuous loop meets.\n";
  else {
    o << "**The sampled-data loop fails what the continuous loop meets:**";
    for (const auto& s : f.degradation.failed) o << " " << s;
    o << ".\n";
  }
  if (!f.warnings.empty()) {
    o << "\nWarnings:\n\n";
    for (const auto& w : f.warnings) o << "- " << w << "\n";
  }
  o << "\nFiles: controller.h, controller.c (C99), controller.json, controller.m, test_vectors.csv.\n";
  return o.str();
}

std::string implementation_summary(const workflow::ExportRun& f) {
  const Margins& md = f.sampled.analysis.margins;
  std::ostringstream o;
  o << "export: f_s " << format_number(*f.options.sampling_frequency_hz, "%.6g") << " Hz, "
    << implementation::to_string(f.options.method) << ", delay "
    << format_number(f.controller.delay_samples + f.controller.delay_fraction, "%.6g") << ", compensation "
    << implementation::to_string(f.controller.compensation) << ": "
    << (f.sampled.stable ? "stable" : "UNSTABLE") << " (spectral radius " << format_number(f.sampled.spectral_radius, "%.9g")
    << "), GM " << fmt(md.gain_margin_db) << " dB, PM " << fmt(md.phase_margin_deg) << " deg\n";
  if (f.search && !f.search->found)
    o << "no f_s up to " << format_number(f.search->sampling_frequency_hz, "%.5g") << " Hz meets the requirements\n";
  if (f.search && f.search->found)
    o << "lowest f_s meeting the requirements: " << format_number(f.search->sampling_frequency_hz, "%.5g")
      << " Hz (continuous rule W_c/pi: " << fmt(f.continuous.margins.sampling_frequency_hz, "%.5g") << " Hz)\n";
  for (const auto& s : f.degradation.failed) o << "fails (continuous meets it): " << s << "\n";
  for (const auto& w : f.warnings) o << "warning: " << w << "\n";
  return o.str();
}

json controller_json(const DiscreteController& c, implementation::Precision precision, implementation::SectionForm form) {
  json res = json::array();
  const auto f_hat = implementation::assemble_f_hat(c);
  for (std::size_t i = 0; i < c.sections.size(); ++i) {
    const auto& s = c.sections[i];
    const auto& r = c.resonances[i];
    const auto d = implementation::resonant_delta_section(c.method, c.sample_time, r);
    res.push_back({{"omega", r.omega},
                   {"zeta_n", r.zeta_n},
                   {"zeta_d", r.zeta_d},
                   {"direct", json::array({s.b0, s.b1, s.b2, s.a1, s.a2})},
                   {"delta", json::array({d.g0, d.g1, d.g2, d.d1, d.d2})},
                   {"delta_realisation", json::array({d.g0, d.d1, d.d2, d.e1, d.e2})}});
  }
  return json{{"sample_time", c.sample_time},
              {"method", implementation::to_string(c.method)},
              {"delay_samples", c.delay_samples},
              {"delay_fraction", c.delay_fraction},
              {"delay_taps", c.ua_taps},
              {"compensation", implementation::to_string(c.compensation)},
              {"predictor", c.predictor},
              {"core_u_states", c.core_u_states},
              {"precision", implementation::to_string(precision)},
              {"section_form", implementation::to_string(form)},
              {"measured_inputs", c.q},
              {"b0", c.b0},
              {"reference", c.reference},
              {"core", write_result(state_space_rows(c.core))},
              {"sections", res},
              {"f_hat",
               {{"core_C", matrix_json(Eigen::MatrixXd(c.core_f_hat_C))},
                {"core_D", matrix_json(Eigen::MatrixXd(c.core_f_hat_D))},
                {"C", matrix_json(f_hat.C)},
                {"D", matrix_json(f_hat.D)}}},
              {"state_space", write_result(state_space_rows(c.assembled))}};
}

std::string test_vectors_csv(const implementation::TestVectors& v, int q) {
  std::ostringstream o;
  o << "signal,k,r";
  for (int j = 0; j < q; ++j) o << ",y" << j;
  o << ",f_hat,u\n";
  for (std::size_t i = 0; i < v.signal.size(); ++i) {
    o << v.signal[i] << "," << v.k[i];
    for (Eigen::Index j = 0; j < v.inputs.cols(); ++j) put_exact(o, v.inputs(static_cast<Eigen::Index>(i), j));
    put_exact(o, v.f_hat(static_cast<Eigen::Index>(i)));
    put_exact(o, v.u(static_cast<Eigen::Index>(i)));
    o << "\n";
  }
  return o.str();
}

json anf_json(const implementation::AnfExport& a, implementation::Precision precision) {
  const double T = a.options.sample_time;
  auto times = [&](const std::vector<double>& v) {
    std::vector<double> o;
    o.reserve(v.size());
    for (double x : v) o.push_back(x * T);
    return o;
  };
  json pf = {{"enabled", a.options.prefilter.enabled}};
  if (a.options.prefilter.enabled) {
    const auto hp = estimation::butterworth_highpass(a.options.prefilter.low, T);
    const auto lp = estimation::butterworth_lowpass(a.options.prefilter.high, T);
    pf["low"] = a.options.prefilter.low;
    pf["high"] = a.options.prefilter.high;
    pf["highpass"] = {{"b", hp.b}, {"a", hp.a}};
    pf["lowpass"] = {{"b", lp.b}, {"a", lp.a}};
  }
  json j = {{"method", estimation::to_string(a.method)},
            {"supervision", a.options.supervision},
            {"sample_time", T},
            {"precision", implementation::to_string(precision)},
            {"notches", a.omega_initial.size()},
            {"input", "the controller's f_hat (controller_f_hat after controller_step)"},
            {"omega_initial", a.omega_initial},
            {"theta_initial", times(a.omega_initial)},
            {"omega_min", a.bounds.omega_min},
            {"omega_max", a.bounds.omega_max},
            {"theta_min", times(a.bounds.omega_min)},
            {"theta_max", times(a.bounds.omega_max)},
            {"forgetting_factor", {{"lambda_0", a.options.lambda_0}, {"lambda_r", a.options.lambda_r}, {"lambda_inf", a.options.lambda_inf}}},
            {"pole_radius", {{"gamma_0", a.options.gamma_0}, {"gamma_r", a.options.gamma_r}, {"gamma_inf", a.options.gamma_inf}}},
            {"p_0", a.options.p_0},
            {"prefilter", pf}};
  if (a.method == estimation::Method::rlm)
    j["levenberg_marquardt"] = {{"delta_0", a.options.delta_0},
                                {"epsilon", a.options.epsilon},
                                {"kappa", a.options.kappa},
                                {"delta_max", number_or_null(std::isinf(a.options.delta_max) ? NAN : a.options.delta_max)},
                                {"delta_normalised", a.options.delta_normalised}};
  if (a.method == estimation::Method::cascaded_rpe)
    j["cascaded_gradient"] = estimation::to_string(a.options.cascaded_gradient);
  return j;
}

std::string anf_vectors_csv(const implementation::AnfVectors& v) {
  const std::size_t n = v.estimates.empty() ? 0 : v.estimates[0].size();
  std::ostringstream o;
  o << "k,v";
  for (std::size_t i = 0; i < n; ++i) o << ",omega" << i;
  for (std::size_t i = 0; i < n; ++i) o << ",true" << i;
  o << "\n";
  for (std::size_t k = 0; k < v.v.size(); ++k) {
    o << k;
    put_exact(o, v.v[k]);
    for (double w : v.estimates[k]) put_exact(o, w);
    for (double w : v.truth[k]) put_exact(o, w);
    o << "\n";
  }
  return o.str();
}

}  // namespace rgeso::io
