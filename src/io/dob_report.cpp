#include "io/dob_report.h"

#include <cmath>
#include <sstream>

#include "io/format.h"
#include "io/plots.h"
#include "io/report.h"
#include "io/result_fields.h"

namespace rgeso::io {
namespace {

double db(double ratio) { return 20.0 * std::log10(ratio); }

DobLoopResult loop_result(const dob::DobLoopAnalysis& a, const std::vector<double>& omega) {
  DobLoopResult j{a, {a.gains, rows_of(a.gains.K)}, {db(a.gdy_peak.gain), a.gdy_peak.frequency, db(a.gdy_dc), {}}};
  for (std::size_t k = 0; k < omega.size(); ++k) j.gdy.at_harmonics.push_back({omega[k], db(a.gdy_at_harmonics[k])});
  return j;
}

void design_into(DobResult& j, const dob::DobDesign& d) {
  j.U = rows_of(d.U);
  j.V = rows_of(d.V);
  j.Q = rows_of(d.Q);
  j.R = rows_of(d.R);
  j.S = rows_of(d.S);
  j.design = d;
  j.model = {d.model, rows_of(d.model.A_delta), rows_of(d.model.B_delta)};
  j.F_pinv = rows_of(d.F_pinv);
  j.N_c = rows_of(d.N_c);
  j.observer = state_space_rows(d.observer);
}

std::string range_text(const dob::BRatioRange& r) {
  return "(" + format_number(r.lo, "%.6g") + ", " + (std::isfinite(r.hi) ? format_number(r.hi, "%.6g") : "inf") + ")";
}

}  // namespace

DobResult dob_result(const DobOutcome& o) {
  DobResult j;
  design_into(j, o.design);
  if (o.b_ratio) j.b_ratio_range = std::vector<double>{o.b_ratio->lo, o.b_ratio->hi};
  else j.b_ratio_not_applicable = o.b_ratio_reason;
  if (o.loop) j.loop = loop_result(*o.loop, o.design.model.omega);
  j.simulation = o.simulation;
  return j;
}

json dob_json(const DobOutcome& o) { return write_result(dob_result(o)); }

std::string dob_markdown(const std::string& title, const DobOutcome& o) {
  const dob::DobDesign& d = o.design;
  std::ostringstream m;
  m << "# " << title << "\n\n";
  m << "Plant: n = " << d.plant.n() << " states, m = " << d.plant.m() << " inputs, l = " << d.plant.l()
    << " outputs. Disturbance model: bias and " << d.model.omega.size() << " harmonic(s), order p = " << d.model.order
    << ", tau = " << format_number(d.model.tau) << " s.\n\n";
  m << "## Design\n\n| quantity | value |\n|---|---|\n";
  m << "| rank w of (13) | " << d.w << " |\n";
  m << "| observer order p + w | " << d.order << " |\n";
  m << "| full-order / reduced-order observers (Remark 3) | " << d.full_order << " / " << d.reduced_order << " |\n";
  m << "| w < n - l (Proposition 1) | " << (d.lower_than_reduced ? "yes" : "no") << " |\n";
  m << "| condition (19) | " << (d.condition_19 ? "holds" : "fails") << " |\n";
  m << "| residuals of (17a), (17b) | " << format_number(d.residual_17a, "%.2e") << ", "
    << format_number(d.residual_17b, "%.2e") << " |\n";
  m << "| R (target " << format_number(d.R_target) << (d.R_target_reached ? ", reached" : ", not reachable") << ") | ";
  for (Eigen::Index i = 0; i < d.R.size(); ++i) m << format_number(d.R.data()[i]) << " ";
  m << "|\n";
  m << "| admissible b / b_hat (28) | " << (o.b_ratio ? range_text(*o.b_ratio) : "n/a: " + o.b_ratio_reason) << " |\n";
  if (o.loop) {
    const auto& a = *o.loop;
    m << "\n## Compensated loop (nominal control (37) + DOB)\n\n";
    m << "Closed loop " << (a.stable ? "stable" : "UNSTABLE") << ", spectral abscissa "
      << format_number(a.spectral_abscissa) << "; controller order " << a.controller_order << ".\n";
    m << "Margins at the plant input: GM " << (a.margins.gain_margin_db ? format_number(*a.margins.gain_margin_db) + " dB" : "inf")
      << ", PM " << (a.margins.phase_margin_deg ? format_number(*a.margins.phase_margin_deg) + " deg" : "none")
      << "; peak |G_d^y| " << format_number(db(a.gdy_peak.gain)) << " dB.\n";
  }
  if (o.simulation) {
    m << "\n## Simulation (t >= " << format_number(o.disturbance_start) << " s, step " << format_number(o.simulation->step)
      << " s, true b / b_hat " << format_number(o.simulation->true_b_ratio) << ")\n\n";
    m << "| controller | observer order | stable | peak error | RMS error | RMS velocity-estimate error | harmonic residual |\n"
         "|---|---|---|---|---|---|---|\n";
    for (const auto& r : o.simulation->runs) {
      m << "| " << dob::to_string(r.method) << " | " << r.observer_order << " | " << (r.stable ? "yes" : "no") << " | "
        << format_number(r.peak_error, "%.4g") << " | " << format_number(r.rms_error, "%.4g") << " | "
        << format_number(r.rms_velocity_error, "%.4g") << " |";
      for (double x : r.harmonic_residual) m << " " << format_number(x, "%.3g");
      m << " |\n";
    }
  }
  return m.str();
}

std::string dob_summary(const DobOutcome& o) {
  const dob::DobDesign& d = o.design;
  std::ostringstream s;
  s << "dob: rank w = " << d.w << ", observer order " << d.order << " (full " << d.full_order << ", reduced "
    << d.reduced_order << "), (19) " << (d.condition_19 ? "holds" : "fails") << ", b/b_hat in "
    << (o.b_ratio ? range_text(*o.b_ratio) : "n/a") << "\n";
  if (o.loop)
    s << "  loop: " << (o.loop->stable ? "stable" : "UNSTABLE") << ", spectral abscissa "
      << format_number(o.loop->spectral_abscissa) << "\n";
  if (o.simulation)
    for (const auto& r : o.simulation->runs)
      s << "  " << dob::to_string(r.method) << ": " << (r.stable ? "" : "UNSTABLE, ") << "peak error "
        << format_number(r.peak_error, "%.4g") << ", RMS " << format_number(r.rms_error, "%.4g")
        << ", RMS velocity-estimate error " << format_number(r.rms_velocity_error, "%.4g") << "\n";
  return s.str();
}

std::map<std::string, std::string> dob_files(const DobOutcome& o) {
  std::map<std::string, std::string> f;
  if (o.simulation) {
    std::ostringstream c;
    c << "method,time,theta,velocity,velocity_estimate,d_hat,u\n";
    for (const auto& r : o.simulation->runs)
      for (std::size_t i = 0; i < r.t.size(); ++i)
        c << dob::to_string(r.method) << "," << csv_number(r.t[i]) << "," << csv_number(r.y[i]) << ","
          << csv_number(r.velocity[i]) << "," << csv_number(r.velocity_estimate[i]) << "," << csv_number(r.d_hat[i])
          << "," << csv_number(r.u[i]) << "\n";
    f["dob_traces.csv"] = c.str();
    const Files plots = dob_time_response_plots(*o.simulation, o.disturbance_start, o.reference);
    f.insert(plots.begin(), plots.end());
  }
  if (o.loop) {
    BodeSeries s{"G_d^y (DOB loop)", {}, {}};
    for (const auto& p : o.loop->gdy_samples) {
      s.w.push_back(p.w);
      s.g.push_back(p.g);
    }
    f["bode_gdy_dob.svg"] = svg_bode("G_d^y of the DOB-compensated loop", {s});
  }
  return f;
}

}  // namespace rgeso::io
