#include "io/tuning_report.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "io/report.h"

namespace rgeso::io {

namespace {

json matrix(const Eigen::MatrixXd& m) {
  json rows = json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    json row = json::array();
    for (Eigen::Index j = 0; j < m.cols(); ++j) row.push_back(number_or_null(m(i, j)));
    rows.push_back(row);
  }
  return rows;
}

// margins_json with margins.disk_margin, as every analysing command reports them.
json margins_with_disk(const LoopAnalysis& a) {
  json m = margins_json(a.margins);
  m["disk_margin"] = disk_margin_json(a.disk_margin);
  return m;
}

}  // namespace

json tuning_json(const tuning::Result& r, const tuning::TuningOptions& o) {
  json attempts = json::array(), codes = json::array();
  for (const auto& a : r.attempts) {
    json j{{"origin", a.origin},
           {"candidate", a.candidate},
           {"start_omega_o", number_or_null(a.start_omega_o)},
           {"start_merit", number_or_null(a.start_merit)},
           {"ipopt_status", a.ipopt_status.empty() ? json(nullptr) : json(a.ipopt_status)},
           {"ipopt_code", a.ipopt_status.empty() ? json(nullptr) : json(a.ipopt_code)},
           {"converged", a.converged},
           {"iterations", a.iterations},
           {"evaluations", a.evaluations},
           {"exchange_rounds", a.exchange_rounds},
           {"hinf_points", a.hinf_points},
           {"verified", a.verified},
           {"violation", number_or_null(a.violation)}};
    j["omega_o"] = a.has_design ? number_or_null(a.design.omega_o) : json(nullptr);
    if (!a.error.empty()) j["error"] = a.error;
    attempts.push_back(j);
    codes.push_back(a.ipopt_status.empty() ? json(nullptr) : json(a.ipopt_code));
  }
  json t{{"status", tuning::to_string(r.status)},
              {"message", r.message},
              {"solver", "ipopt"},
              {"global_solver", "nlopt " + tuning::to_string(o.global_algorithm) + " + LD_SLSQP"},
              {"iterations", r.iterations},
              {"evaluations", r.evaluations},
              {"seconds", r.seconds},
              {"starts_tried", r.starts_tried},
              {"best_attempt", r.best_attempt},
              {"solver_codes", codes},
              {"seed", o.seed},
              {"omega_o_max", r.omega_o_max},
              {"global",
               {{"status", r.global_status},
                {"code", r.global_code},
                {"evaluations", r.global_evaluations},
                {"seconds", r.global_seconds}}},
              {"attempts", attempts}};
  if (r.certificate) {
    t["robust_rounds"] = r.robust_rounds;
    t["robust_members"] = r.robust_members;
    t["robust_verdict"] = r.certificate->verdict;
  }
  return t;
}

json realisation_json(const RgesoRealisation& r) {
  json j{{"n", r.n}, {"plant_states", r.n_o}, {"disturbance_states", r.m}, {"resonances", r.N},
         {"input_derivative", r.input_derivative}, {"alpha", r.alpha}, {"beta", r.beta}};
  // The matrices of (11) (z-realisation) and (12) (the observer's M), as lists of rows.
  const std::pair<const char*, const Eigen::MatrixXd*> matrices[] = {
      {"A_z", &r.A_z}, {"B_1z", &r.B_1z}, {"B_2z", &r.B_2z}, {"C_z", &r.C_z}, {"D_1z", &r.D_1z},
      {"A_M", &r.A_M}, {"B_1M", &r.B_1M}, {"B_2M", &r.B_2M}, {"L_M", &r.L_M}};
  for (const auto& [name, m] : matrices) j[name] = matrix(*m);
  return j;
}

json comparison_json(const comparison::CompareResult& c) {
  json list = json::array();
  for (const auto& e : c.entries) {
    json gains = json::array();
    for (const auto& [w, g] : e.noise_gain_db) gains.push_back({{"frequency", w}, {"gain_db", number_or_null(g)}});
    list.push_back({{"observer", e.observer},
                    {"type", to_string(e.structure.observer)},
                    {"plant_states", e.structure.n_o},
                    {"disturbance_states", e.structure.m},
                    {"omega_o", e.design.omega_o},
                    {"margins", margins_with_disk(e.analysis)},
                    {"stable", e.analysis.poles.stable},
                    {"spectral_abscissa", e.analysis.poles.spectral_abscissa},
                    {"gdy_peak_db", 20.0 * std::log10(e.analysis.gdy_peak.gain)},
                    {"gdy_at_compare_db", number_or_null(e.gdy_at_compare_db)},
                    {"gry_bandwidth", number_or_null(e.gry_bandwidth)},
                    {"noise",
                     {{"gain_db", gains},
                      {"peak_db", number_or_null(e.noise_peak_db)},
                      {"peak_frequency", number_or_null(e.noise_peak_frequency)},
                      {"band_max", comparison::kNoiseBandMax},
                      {"derivative_gain_db", number_or_null(e.noise_derivative_gain_db)}}}});
  }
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
      << format_number(e.noise_gain_db.size() > 1 ? e.noise_gain_db[1].second : NAN, "%.1f") << " | " << format_number(e.noise_peak_db, "%.1f")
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
                  e.noise_gain_db.size() > 1 ? e.noise_gain_db[1].second : NAN);
    summary += b;
  }
  return summary;
}

}  // namespace rgeso::io
