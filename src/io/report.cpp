#include "io/report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "io/analysis_result.h"
#include "io/json_reader.h"
#include "io/result_fields.h"
#include "io/tuning_report.h"
#include "observer/warnings.h"

namespace rgeso::io {

json tool_json() { return write_result(ReportHeaderResult::Tool{"rgeso-tune", RGESO_VERSION_STRING}); }

json report_header(const std::string& command, const std::string& config_path) {
  return write_result(ReportHeaderResult{{"rgeso-tune", RGESO_VERSION_STRING}, command, escape_control(config_path)});
}

json design_json(const ClosedLoop& loop) { return write_result(design_result(loop)); }

json closed_loop_json(const ClosedLoopPoles& p) { return write_result(p); }

json margins_json(const Margins& m) { return write_result(m); }

json disk_margin_json(const DiskMargin& d) { return write_result(d); }

json constraints_json(const std::vector<ConstraintValue>& cs) {
  json a = json::array();
  for (const ConstraintResult& c : constraint_results(cs)) a.push_back(write_result(c));
  return a;
}

json analysis_report(const std::string& command, const std::string& config_path, const ClosedLoop& loop,
                     const LoopAnalysis& a, const std::vector<ConstraintValue>& constraints) {
  json r = report_header(command, config_path);
  r.update(write_result(analysis_result(loop, a, constraints)));
  return r;
}

// " (gains [lo, hi] dB, phase +-p deg, at w rad/s)" of a disk margin.
static std::string disk_margin_text(const DiskMargin& d) {
  if (!(d.alpha > 0.0)) return " (none: the closed loop is unstable)";
  const std::string gains = std::isfinite(d.gain_low_db) ? "[" + format_number(d.gain_low_db, "%.2f") + ", " + format_number(d.gain_high_db, "%.2f") + "] dB"
                                                          : "every positive gain";
  return " (gains " + gains + ", phase +-" + format_number(d.phase_deg, "%.2f") + " deg, at " + format_number(d.frequency, "%.1f") + " rad/s)";
}

static std::string constraint_label(const ConstraintValue& c) {
  std::string s = to_string(c.kind);
  if (c.index >= 0) s += " " + std::to_string(c.index + 1);
  return s;
}

std::string analysis_markdown(const std::string& title, const ClosedLoop& loop, const LoopAnalysis& a,
                              const std::vector<ConstraintValue>& constraints) {
  std::ostringstream o;
  const auto& d = loop.design();
  o << "# " << title << "\n\n## Design\n\n| quantity | value |\n|---|---|\n";
  o << "| observer | " << to_string(loop.structure().observer) << " (n_o = " << loop.structure().n_o
    << ", m = " << loop.structure().m << ") |\n";
  o << "| omega_o (rad/s) | " << format_number(d.omega_o) << " |\n";
  for (std::size_t i = 0; i < d.resonances.size(); ++i) {
    const auto& r = d.resonances[i];
    o << "| R_" << i + 1 << ": omega, zeta_n, zeta_d | " << format_number(r.omega) << ", " << format_number(r.zeta_n) << ", " << format_number(r.zeta_d)
      << " (peak " << format_number(20 * std::log10(r.zeta_n / r.zeta_d), "%.1f") << " dB) |\n";
  }
  o << "| controller gains | ";
  for (std::size_t i = 0; i < loop.structure().k.size(); ++i) o << (i ? ", " : "") << format_number(loop.structure().k[i]);
  o << " |\n\n## Closed loop\n\n";
  o << "Stable: **" << (a.poles.stable ? "yes" : "no") << "**, spectral abscissa " << format_number(a.poles.spectral_abscissa)
    << " rad/s (" << a.poles.poles.size() << " poles; state-space and polynomial poles agree to "
    << format_number(a.poles.cross_check_discrepancy, "%.1e") << ").\n\n";
  const Margins& m = a.margins;
  o << "## Margins (loop broken at the plant input)\n\n| margin | value |\n|---|---|\n";
  o << "| gain margin | " << (m.gain_margin_db ? format_number(*m.gain_margin_db, "%.2f") + " dB at " + format_number(*m.gain_margin_frequency, "%.1f") + " rad/s" : "inf (no phase crossing)") << " |\n";
  o << "| phase margin | " << (m.phase_margin_deg ? format_number(*m.phase_margin_deg, "%.2f") + " deg at " + format_number(*m.crossover_frequency, "%.1f") + " rad/s" : "none (no gain crossing)") << " |\n";
  o << "| delay margin | " << (m.delay_margin_s ? format_number(*m.delay_margin_s * 1e3, "%.4f") + " ms" : "-") << " |\n";
  o << "| sampling frequency W_c/pi | " << (m.sampling_frequency_hz ? format_number(*m.sampling_frequency_hz, "%.4g") + " Hz" : "-") << " |\n\n";
  if (!m.gain_crossings.empty()) {
    o << "Gain crossings:\n\n| frequency (rad/s) | phase margin (deg) |\n|---|---|\n";
    for (const auto& c : m.gain_crossings)
      o << "| " << format_number(c.frequency, "%.6g") << " | " << format_number(c.phase_margin_deg, "%.3f") << (c.tangential ? " (tangential)" : "") << " |\n";
    o << "\n";
  }
  if (!m.phase_crossings.empty()) {
    o << "Phase crossings:\n\n| frequency (rad/s) | gain margin (dB) |\n|---|---|\n";
    for (const auto& c : m.phase_crossings)
      o << "| " << format_number(c.frequency, "%.6g") << " | " << format_number(c.gain_margin_db, "%.3f") << (c.tangential ? " (tangential)" : "") << " |\n";
    o << "\n";
  }
  o << "||G_d^y||_inf = " << format_number(20 * std::log10(a.gdy_peak.gain), "%.2f") << " dB at " << format_number(a.gdy_peak.frequency, "%.1f")
    << " rad/s. Modulus margin min|1 + L| = " << format_number(1.0 / a.sensitivity_peak.gain, "%.3f") << " (||S||_inf = "
    << format_number(20 * std::log10(a.sensitivity_peak.gain), "%.2f") << " dB at " << format_number(a.sensitivity_peak.frequency, "%.1f") << " rad/s).\n\n";
  o << "Disk margin alpha = 1/||S - 1/2||_inf = " << format_number(a.disk_margin.alpha, "%.4f") << disk_margin_text(a.disk_margin) << ".\n\n";
  const auto warns = robustness_warnings(a);
  if (!warns.empty()) {
    o << "**Warnings** (not part of the spec):\n\n";
    for (const auto& x : warns) o << "- " << x << "\n";
    o << "\n";
  }
  if (!constraints.empty()) {
    o << "## Constraints of (52)\n\n| constraint | frequency (rad/s) | value | limit | met | active |\n|---|---|---|---|---|---|\n";
    for (const auto& c : constraints) {
      const bool freq = at_frequency(c.kind);
      o << "| " << constraint_label(c) << " | " << (freq ? format_number(c.frequency, "%.2f") : "-") << " | "
        << format_number(c.value, c.in_db ? "%.2f dB" : "%.6g") << " | " << format_number(c.limit, c.in_db ? "%.2f dB" : "%.6g") << " | "
        << (c.satisfied ? "yes" : "**NO**") << " | " << (c.active ? "yes" : "") << " |\n";
    }
    int failed = 0;
    for (const auto& c : constraints) failed += !c.satisfied;
    o << "\n" << (failed ? "The design **misses " + std::to_string(failed) + " constraint(s)** of the spec." : "The design meets every constraint of the spec.") << "\n";
  }
  return o.str();
}

std::string analysis_summary(const ClosedLoop& loop, const LoopAnalysis& a, const std::vector<ConstraintValue>& constraints) {
  std::ostringstream o;
  const Margins& m = a.margins;
  char b[256];
  std::snprintf(b, sizeof b, "%-28s %s\n", "observer", (to_string(loop.structure().observer) + ", omega_o = " + format_number(loop.design().omega_o)).c_str());
  o << b;
  std::snprintf(b, sizeof b, "%-28s %s (spectral abscissa %s)\n", "closed loop", a.poles.stable ? "stable" : "UNSTABLE",
                format_number(a.poles.spectral_abscissa).c_str());
  o << b;
  std::snprintf(b, sizeof b, "%-28s %s\n", "gain margin (dB)", m.gain_margin_db ? (format_number(*m.gain_margin_db, "%.2f") + " at " + format_number(*m.gain_margin_frequency, "%.1f") + " rad/s").c_str() : "inf");
  o << b;
  std::snprintf(b, sizeof b, "%-28s %s\n", "phase margin (deg)", m.phase_margin_deg ? (format_number(*m.phase_margin_deg, "%.2f") + " at " + format_number(*m.crossover_frequency, "%.1f") + " rad/s").c_str() : "-");
  o << b;
  std::snprintf(b, sizeof b, "%-28s %s\n", "delay margin (ms)", m.delay_margin_s ? format_number(*m.delay_margin_s * 1e3, "%.4f").c_str() : "-");
  o << b;
  std::snprintf(b, sizeof b, "%-28s %s\n", "sampling frequency (Hz)", m.sampling_frequency_hz ? format_number(*m.sampling_frequency_hz, "%.4g").c_str() : "-");
  o << b;
  std::snprintf(b, sizeof b, "%-28s %s dB at %s rad/s\n", "||G_d^y||_inf", format_number(20 * std::log10(a.gdy_peak.gain), "%.2f").c_str(), format_number(a.gdy_peak.frequency, "%.1f").c_str());
  o << b;
  std::snprintf(b, sizeof b, "%-28s %s\n", "modulus margin min|1+L|", format_number(1.0 / a.sensitivity_peak.gain, "%.3f").c_str());
  o << b;
  std::snprintf(b, sizeof b, "%-28s %s%s\n", "disk margin alpha", format_number(a.disk_margin.alpha, "%.4f").c_str(), disk_margin_text(a.disk_margin).c_str());
  o << b;
  for (const auto& x : robustness_warnings(a)) o << "warning: " << x << "\n";
  for (const auto& c : constraints) {
    std::snprintf(b, sizeof b, "  %-26s %12s  limit %-10s %s%s\n", constraint_label(c).c_str(), format_number(c.value, c.in_db ? "%.2f" : "%.5g").c_str(),
                  format_number(c.limit, c.in_db ? "%.2f" : "%.5g").c_str(), c.satisfied ? "met" : "MISSED", c.active ? " (active)" : "");
    o << b;
  }
  return o.str();
}

json method_rows_json(const std::vector<comparison::Row>& rows) {
  json a = json::array();
  for (const auto& r : rows) a.push_back(write_result(r));
  return a;
}

std::string method_rows_markdown(const std::vector<comparison::Row>& rows, const std::vector<Disturbance>& d,
                                 const std::vector<double>& band_fractions) {
  std::ostringstream o;
  auto num = [](double x) { return format_number(x, "%.4g"); };
  auto optn = [&](const std::optional<double>& x) { return x ? num(*x) : std::string("none"); };
  auto list = [&](const std::vector<double>& v) {
    std::string s;
    for (double x : v) s += (s.empty() ? "" : " / ") + num(x);
    return s;
  };
  o << "## Methods side by side\n\n";
  o << "Output response: disturbance added at the plant output (S = 1/(1+L); S_yp of the RST loop). Input response: "
       "disturbance at the plant input (G_d^y; G S_yp of the RST loop). Values at w_i = " << [&] {
         std::string s;
         for (const auto& x : d) s += (s.empty() ? "" : ", ") + num(x.frequency);
         return s;
       }() << " rad/s; bands w_i (1 -+ gamma_i), gamma = " << list(band_fractions) << "; worst amplification: max of the output "
       "response outside the bands up to the top frequency.\n\n";
  o << "| method | domain | output at w_i (dB) | output band worst (dB) | input at w_i (dB) | input band worst (dB) | "
       "worst amplification (dB @ rad/s) | modulus margin | GM (dB) | PM (deg) | DM (s) | order | redesign | stable |\n";
  o << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& r : rows)
    o << "| " << r.method << " | " << r.time_domain << " | " << list(r.output_db) << " | " << list(r.output_band_db)
      << " | " << list(r.input_db) << " | " << list(r.input_band_db) << " | " << num(r.worst_amplification_db) << " @ "
      << num(r.worst_amplification_frequency) << " | " << num(r.modulus_margin) << " | " << optn(r.gain_margin_db)
      << " | " << optn(r.phase_margin_deg) << " | " << optn(r.delay_margin_s) << " | " << r.controller_order << " | "
      << r.redesign << " | " << (r.stable ? "yes" : "NO") << " |\n";
  return o.str();
}

std::string method_rows_summary(const std::vector<comparison::Row>& rows) {
  // Both responses at each w_i (docs/compare.md): the output-disturbance response (S, S_yp)
  // and the input-disturbance attenuation (G_d^y, G S_yp) that the RGESO spec constrains.
  const std::string out_head = "output-disturbance response at w_i (dB)";
  const std::string in_head = "input-disturbance attenuation at w_i (dB)";
  auto values = [](const std::vector<double>& v) {
    std::string s;
    for (double x : v) s += format_number(x, "%8.2f");
    return s;
  };
  std::size_t out_w = out_head.size(), in_w = in_head.size();
  for (const auto& r : rows) {
    out_w = std::max(out_w, values(r.output_db).size());
    in_w = std::max(in_w, values(r.input_db).size());
  }
  auto pad = [](std::string s, std::size_t w) { return s + std::string(w > s.size() ? w - s.size() : 0, ' '); };
  std::ostringstream o;
  o << pad("method", 8) << " " << pad(out_head, out_w) << "  " << pad(in_head, in_w)
    << "  worst ampl. (dB)  modulus  order\n";
  for (const auto& r : rows) {
    char tail[128];
    std::snprintf(tail, sizeof tail, "  %8.2f          %6.3f   %d\n", r.worst_amplification_db, r.modulus_margin,
                  r.controller_order);
    o << pad(r.method, 8) << " " << pad(values(r.output_db), out_w) << "  " << pad(values(r.input_db), in_w) << tail;
  }
  return o.str();
}

}  // namespace rgeso::io
