#include "io/tuning_report.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "io/matrix_rows.h"
#include "io/report.h"
#include "io/result_fields.h"

namespace rgeso::io {

LocalSolveKeys::LocalSolveKeys(const tuning::LocalSolve& s) {
  if (s.has_design) omega_o = s.design.omega_o;
  if (!s.error.empty()) error = s.error;
}

TuningAttemptResult::TuningAttemptResult(const tuning::Attempt& a) : attempt(a), solve(a) {
  if (!a.ipopt_status.empty()) {
    ipopt_status = a.ipopt_status;
    ipopt_code = a.ipopt_code;
  }
}

TuningResult::TuningResult(const tuning::Result& r, const tuning::TuningOptions& o)
    : result(r),
      global_solver("nlopt " + tuning::to_string(o.global_algorithm) + " + LD_SLSQP"),
      seed(o.seed),
      global{r.global_status, r.global_code, r.global_evaluations, r.global_seconds} {
  for (const tuning::Attempt& a : r.attempts) {
    attempts.emplace_back(a);
    solver_codes.push_back(attempts.back().ipopt_code);
  }
  if (r.certificate) {
    robust_rounds = r.robust_rounds;
    robust_members = r.robust_members;
    robust_verdict = r.certificate->verdict;
  }
}

RealisationResult::RealisationResult(const RgesoRealisation& r)
    : realisation(r), A_z(rows_of(r.A_z)), B_1z(rows_of(r.B_1z)), B_2z(rows_of(r.B_2z)), C_z(rows_of(r.C_z)),
      D_1z(rows_of(r.D_1z)), A_M(rows_of(r.A_M)), B_1M(rows_of(r.B_1M)), B_2M(rows_of(r.B_2M)), L_M(rows_of(r.L_M)) {}

ComparisonEntryResult::ComparisonEntryResult(const comparison::Comparison& e)
    : entry(e),
      margins{e.analysis.margins, e.analysis.disk_margin},
      gdy_peak_db(20.0 * std::log10(e.analysis.gdy_peak.gain)) {}

json tuning_json(const tuning::Result& r, const tuning::TuningOptions& o) { return write_result(TuningResult(r, o)); }

json realisation_json(const RgesoRealisation& r) { return write_result(RealisationResult(r)); }

json comparison_json(const comparison::CompareResult& c) {
  json list = json::array();
  for (const comparison::Comparison& e : c.entries) list.push_back(write_result(ComparisonEntryResult(e)));
  return list;
}

std::string tuning_outcome(const tuning::Result& r) {
  const std::string prefix = tuning::to_string(r.status) + ": ";
  return r.message.rfind(prefix, 0) == 0 ? r.message.substr(prefix.size()) : r.message;
}

std::string tuning_summary(const tuning::Result& r) {
  return "tuning " + tuning::to_string(r.status) + ": " + tuning_outcome(r) + "\n";
}

std::string tuning_markdown(const tuning::Result& r) {
  std::ostringstream o;
  o << "## Tuning\n\nStatus: **" << tuning::to_string(r.status) << "**: " << tuning_outcome(r) << ".\n\n";
  o << "Global phase: " << r.global_evaluations << " evaluations (" << r.global_status << ", " << format_number(r.global_seconds, "%.3f")
    << " s); " << r.starts_tried << " Ipopt starts, " << r.iterations << " iterations, " << r.evaluations
    << " closed-loop evaluations in all, " << format_number(r.seconds, "%.3f") << " s.\n\n";
  if (r.certificate)
    o << "Robust goal: " << r.robust_rounds << " certificate(s), " << r.robust_members << " critical member(s) added; last verdict "
      << r.certificate->verdict << ".\n\n";
  o << "| start | origin | start omega_o | Ipopt status | iterations | exchange rounds | omega_o | re-check |\n"
       "|---|---|---|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < r.attempts.size(); ++i) {
    const auto& a = r.attempts[i];
    o << "| " << i << (static_cast<int>(i) == r.best_attempt ? " (best)" : "") << " | " << a.origin << " | "
      << format_number(a.start_omega_o) << " | " << (a.ipopt_status.empty() ? "-" : a.ipopt_status) << " | " << a.iterations << " | "
      << a.exchange_rounds << " | " << (a.has_design ? format_number(a.design.omega_o) : "-") << " | "
      << (a.has_design ? (a.verified ? "meets (52)" : "violates by " + format_number(a.violation, "%.3g")) : "-")
      << (a.error.empty() ? "" : " (" + a.error + ")") << " |\n";
  }
  o << "\n";
  return o.str();
}

std::string comparison_markdown(const comparison::CompareResult& c) {
  std::ostringstream o;
  o << "## GESO_1..4 against the RGESO (Tables 4, 6; Figs 6-8)\n\n"
    << "GESO bandwidths from (66): |G_d^y(j w)| = " << format_number(c.compare_limit_db) << " dB at w = " << format_number(c.compare_frequency)
    << " rad/s.\n\n"
    << "| observer | omega_o | GM (dB) | PM (deg) | t_m (ms) | W_c (rad/s) | f_s (Hz) | G_n^u at 1e4 (dB) | G_n^u peak <= 1e5 (dB) | G_r^y bandwidth (rad/s) |\n"
    << "|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& e : c.entries) {
    const Margins& m = e.analysis.margins;
    o << "| " << e.observer << " | " << format_number(e.design.omega_o, "%.4g") << " | "
      << (m.gain_margin_db ? format_number(*m.gain_margin_db, "%.2f") : "Inf") << " | "
      << (m.phase_margin_deg ? format_number(*m.phase_margin_deg, "%.2f") : "-") << " | "
      << (m.delay_margin_s ? format_number(*m.delay_margin_s * 1e3, "%.4f") : "-") << " | "
      << (m.crossover_frequency ? format_number(*m.crossover_frequency, "%.4g") : "-") << " | "
      << (m.sampling_frequency_hz ? format_number(*m.sampling_frequency_hz, "%.4g") : "-") << " | "
      << format_number(e.noise.gain_db.size() > 1 ? e.noise.gain_db[1].gain_db : NAN, "%.1f") << " | " << format_number(e.noise.peak_db, "%.1f")
      << " | " << format_number(e.gry_bandwidth, "%.4g") << " |\n";
  }
  o << "\n";
  return o.str();
}

std::string comparison_summary(const comparison::CompareResult& c) {
  std::string summary = "observer   omega_o     GM(dB)   PM(deg)  t_m(ms)   W_c(rad/s)  f_s(Hz)    noise@1e4(dB)\n";
  for (const auto& e : c.entries) {
    const Margins& m = e.analysis.margins;
    char b[256], gm[32] = "Inf";
    if (m.gain_margin_db) std::snprintf(gm, sizeof gm, "%.2f", *m.gain_margin_db);
    std::snprintf(b, sizeof b, "%-10s %-11.4g %-8s %-8.2f %-9.4f %-11.4g %-10.4g %.1f\n", e.observer.c_str(), e.design.omega_o, gm,
                  m.phase_margin_deg.value_or(NAN), m.delay_margin_s.value_or(NAN) * 1e3,
                  m.crossover_frequency.value_or(NAN), m.sampling_frequency_hz.value_or(NAN),
                  e.noise.gain_db.size() > 1 ? e.noise.gain_db[1].gain_db : NAN);
    summary += b;
  }
  return summary;
}

}  // namespace rgeso::io
