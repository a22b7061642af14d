#include "io/simulation_report.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "io/format.h"
#include "io/svg.h"

namespace rgeso::io {

namespace {

using simulation::Result;
using simulation::Run;

double max_abs(const std::vector<double>& v) {
  double m = 0.0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

SimulationRunResult run_result(const Run& run) {
  SimulationRunResult x{run.rms_residual, run.attenuation_db, max_abs(run.u), run.retunes, run.final_frequency, {}};
  if (!run.settling_time.empty()) x.settling_time_s = run.settling_time;
  return x;
}

SimulationDisturbanceResult disturbance_result(const Result& r, std::size_t i) {
  SimulationDisturbanceResult d;
  d.final_true_frequency = r.true_frequency[i].back();
  d.change_time_s = r.change_time[i];
  if (r.adaptive) {
    d.settling_time_s = r.adaptive->settling_time[i];
    d.final_estimate = r.adaptive->final_frequency[i];
    d.changes = r.changes[i];
  }
  return d;
}

std::string fmt(double x, const char* f = "%.4g") { return format_number(x, f); }

// At most `points` points of (t, v): per bucket its minimum and maximum in time order, so
// a fast oscillation shows as its envelope instead of an alias.
LineSeries envelope(const std::string& label, const std::vector<double>& t, const std::vector<double>& v,
                    std::size_t points = 2000) {
  LineSeries s{label, {}, {}};
  const std::size_t n = v.size(), buckets = std::max<std::size_t>(1, points / 2);
  const std::size_t per = std::max<std::size_t>(1, (n + buckets - 1) / buckets);
  for (std::size_t a = 0; a < n; a += per) {
    const std::size_t b = std::min(n, a + per);
    std::size_t lo = a, hi = a;
    for (std::size_t k = a; k < b; ++k) {
      if (v[k] < v[lo]) lo = k;
      if (v[k] > v[hi]) hi = k;
    }
    for (std::size_t k : {std::min(lo, hi), std::max(lo, hi)}) {
      s.x.push_back(t[k]);
      s.y.push_back(v[k]);
      if (lo == hi) break;
    }
  }
  return s;
}

std::string lines(const std::string& title, const std::string& ylabel, const std::vector<LineSeries>& series) {
  PlotAxes ax;
  ax.title = title;
  ax.xlabel = "time (s)";
  ax.ylabel = ylabel;
  return svg_lines(ax, series);
}

}  // namespace

std::size_t csv_stride(const Result& r) { return std::max<std::size_t>(1, (r.samples - 1 + kCsvRows - 2) / (kCsvRows - 1)); }

SimulationResult simulation_result(const SimulationSetup& s, const Result& r) {
  const simulation::SimulationOptions& o = s.options;
  SimulationResult j;
  j.sampling_frequency_hz = *s.implementation.sampling_frequency_hz;
  j.method = s.implementation.method;
  j.delay_samples = s.controller.delay_samples;
  j.compensation = s.controller.compensation;
  j.duration_s = o.duration_s;
  j.samples = r.samples;
  j.plant = o.plant;
  j.substeps = o.plant == simulation::PlantMode::continuous ? o.substeps : 1;
  j.anf = {o.anf, o.anf_method, o.supervision, std::nullopt};
  if (o.anf) j.anf.sample_time = static_cast<double>(simulation::anf_decimation(s.anf, r.sample_time)) * r.sample_time;
  j.settling_tolerance = o.settling_tolerance;
  j.window = {r.window_start, r.window_end};
  j.rms_disturbance = r.rms_disturbance;
  for (std::size_t i = 0; i < r.true_frequency.size(); ++i) j.disturbances.push_back(disturbance_result(r, i));
  if (r.adaptive) j.adaptive = run_result(*r.adaptive);
  if (r.fixed) j.fixed = run_result(*r.fixed);
  j.residual_ratio = r.residual_ratio;
  if (r.residual_ratio && *r.residual_ratio > 0) j.residual_ratio_db = 20 * std::log10(*r.residual_ratio);
  if (r.adaptive) j.settled_before_window = r.settled_before_window;
  return j;
}

std::string simulation_markdown(const SimulationSetup& s, const Result& r) {
  const simulation::SimulationOptions& o = s.options;
  std::ostringstream m;
  m << "## The adaptive loop in simulation\n\n"
    << "f_s " << fmt(*s.implementation.sampling_frequency_hz) << " Hz (" << implementation::to_string(s.implementation.method)
    << ", delay " << s.controller.delay_samples << " sample(s), compensation "
    << implementation::to_string(s.controller.compensation) << "), " << r.samples << " samples over "
    << fmt(o.duration_s) << " s, plant " << simulation::to_string(o.plant)
    << (o.plant == simulation::PlantMode::continuous ? " (" + std::to_string(o.substeps) + " sub-steps)" : "") << ", ANF "
    << (o.anf ? estimation::to_string(o.anf_method) : std::string("off")) << ".\n\n"
    << "Attenuation: 20 log10(RMS residual / RMS d) over [" << fmt(r.window_start) << ", " << fmt(r.window_end)
    << "] s, residual = y minus the fixed design's response to the reference alone; RMS d = "
    << fmt(r.rms_disturbance) << ".\n\n"
    << "| run | RMS residual | attenuation dB | max abs u | set_frequency calls |\n|---|---|---|---|---|\n";
  auto row = [&](const char* name, const Run& run) {
    m << "| " << name << " | " << fmt(run.rms_residual) << " | " << fmt(run.attenuation_db, "%.2f") << " | "
      << fmt(max_abs(run.u)) << " | " << run.retunes << " |\n";
  };
  if (r.adaptive) row("adaptive (ANF)", *r.adaptive);
  if (r.fixed) row("fixed design", *r.fixed);
  if (r.residual_ratio)
    m << "\nResidual ratio adaptive / fixed: " << fmt(*r.residual_ratio) << " ("
      << fmt(20 * std::log10(*r.residual_ratio), "%.2f") << " dB).\n";
  if (r.adaptive) {
    m << "\nFrequency estimates (settling: from the last change of the true frequency until the frequency in use stays "
         "within "
      << fmt(100 * o.settling_tolerance) << " % of it):\n\n"
      << "| disturbance | last change s | true at end rad/s | in use at end rad/s | settling time s |\n|---|---|---|---|---|\n";
    for (std::size_t i = 0; i < r.true_frequency.size(); ++i)
      m << "| " << i << " | " << fmt(r.change_time[i]) << " | " << fmt(r.true_frequency[i].back(), "%.6g") << " | "
        << fmt(r.adaptive->final_frequency[i], "%.6g") << " | "
        << (r.adaptive->settling_time[i] ? fmt(*r.adaptive->settling_time[i]) : std::string("not settled")) << " |\n";
    m << "\nEvery change (settled: within " << fmt(100 * o.settling_tolerance)
      << " % of the true frequency from the settling time to the next change; max lag: worst relative error over a "
         "ramp; attenuation: from settling to the next change):\n\n"
      << "| disturbance | kind | time s | from rad/s | to rad/s | settling time s | max lag % | attenuation dB |\n"
         "|---|---|---|---|---|---|---|---|\n";
    for (std::size_t i = 0; i < r.changes.size(); ++i)
      for (const simulation::ChangeFigures& c : r.changes[i])
        m << "| " << i << " | " << simulation::to_string(c.change.kind) << " | " << fmt(c.change.time_s) << " | "
          << fmt(c.change.from, "%.6g") << " | " << fmt(c.change.to, "%.6g") << " | "
          << (c.settling_time_s ? fmt(*c.settling_time_s) : std::string("not settled")) << " | "
          << (c.max_lag ? fmt(100 * *c.max_lag, "%.3g") : std::string("-")) << " | "
          << (c.attenuation_db ? fmt(*c.attenuation_db, "%.2f") : std::string("-")) << " |\n";
    m << "\nEvery estimate and every change settled before the window: " << (r.settled_before_window ? "yes" : "no")
      << ".\n";
  }
  m << "\nFiles: simulation.csv (one row per " << csv_stride(r)
    << " sample(s)), sim_output.svg, sim_input.svg, sim_frequencies.svg, sim_residual.svg, sim_disturbance.svg.\n";
  return m.str();
}

std::string simulation_summary(const Result& r) {
  std::ostringstream m;
  m << "simulated " << r.samples << " samples";
  if (r.adaptive) m << "; adaptive attenuation " << fmt(r.adaptive->attenuation_db, "%.2f") << " dB";
  if (r.fixed) m << "; fixed design " << fmt(r.fixed->attenuation_db, "%.2f") << " dB";
  if (r.residual_ratio) m << "; residual ratio " << fmt(*r.residual_ratio);
  if (r.adaptive) {
    m << "\nsettling times (s):";
    for (const auto& t : r.adaptive->settling_time) m << " " << (t ? fmt(*t) : std::string("not settled"));
  }
  m << "\n";
  return m.str();
}

namespace {

std::string distribution_cell(const simulation::Distribution& d, double scale, const char* f) {
  if (d.count == 0) return "-";
  return fmt(scale * d.min, f) + " / " + fmt(scale * d.median, f) + " / " + fmt(scale * d.p90, f) + " / " +
         fmt(scale * d.max, f);
}

}  // namespace

CampaignSummaryResult campaign_result(const simulation::CampaignOptions& o, const simulation::CampaignResult& r) {
  return {o, r.levels};
}

std::string campaign_markdown(const simulation::CampaignResult& r) {
  std::ostringstream m;
  m << "\n## Tracking campaign\n\n"
    << "Seeded random steps and ramps of one disturbance inside its range per run; settling within the settling "
       "band; attenuation lost = attenuation after settling minus that of the fixed design placed at the final true "
       "frequencies. Distributions: min / median / 90th percentile / max.\n\n"
    << "| noise | runs | settled | step settling s | ramp max lag % | attenuation lost dB |\n|---|---|---|---|---|---|\n";
  for (const simulation::CampaignLevel& l : r.levels)
    m << "| " << fmt(l.noise_std) << " | " << l.runs << " | " << l.settled << " | "
      << distribution_cell(l.step_settling_s, 1.0, "%.3g") << " | " << distribution_cell(l.ramp_max_lag, 100.0, "%.3g")
      << " | " << distribution_cell(l.lost_db, 1.0, "%.2f") << " |\n";
  m << "\nFile: campaign.csv (one row per run).\n";
  return m.str();
}

std::string campaign_csv(const simulation::CampaignResult& r) {
  std::ostringstream o;
  o << "noise_std,disturbance,kind,time_s,end_s,from,to,settled,settling_time_s,max_lag,attenuation_db,fixed_true_db,"
       "attenuation_lost_db\n";
  auto opt = [](const std::optional<double>& v) { return v ? csv_number(*v) : std::string(); };
  for (const simulation::CampaignRun& run : r.runs) {
    const simulation::ChangeFigures& f = run.figures;
    o << csv_number(run.noise_std) << "," << run.disturbance << "," << simulation::to_string(f.change.kind) << ","
      << csv_number(f.change.time_s) << "," << csv_number(f.change.end_s) << "," << csv_number(f.change.from) << ","
      << csv_number(f.change.to) << "," << (f.settled ? 1 : 0) << "," << opt(f.settling_time_s) << "," << opt(f.max_lag)
      << "," << opt(f.attenuation_db) << "," << opt(run.fixed_true_db) << "," << opt(run.lost_db) << "\n";
  }
  return o.str();
}

BsfSimulationResult bsf_simulation_result(const BsfSimulationSetup& s, const simulation::BsfLoopResult& r) {
  const simulation::SimulationOptions& o = s.options;
  BsfSimulationResult j;
  j.sampling_frequency_hz = 1.0 / r.sample_time;
  j.duration_s = o.duration_s;
  j.samples = r.t.size();
  j.anf = {o.anf_method, o.supervision, r.sample_time, o.redesign, o.redesign_threshold};
  j.settling_tolerance = o.settling_tolerance;
  j.window = {r.window_start, r.t.back()};
  j.attenuation_definition = "10 log10(sum |y at w_i|^2 / sum |d at w_i|^2) over the window";
  j.settled_before_window = true;
  for (std::size_t i = 0; i < r.true_frequency.size(); ++i) {
    j.disturbances.push_back({r.true_frequency[i].back(), r.adaptive.final_frequency[i], r.changes[i]});
    for (const auto& c : r.changes[i])
      if (!c.settled || c.change.time_s + c.settling_time_s.value_or(0.0) > r.window_start)
        j.settled_before_window = false;
  }
  j.adaptive = {r.adaptive.attenuation_db, r.adaptive.final_frequency, r.adaptive.redesigns, r.adaptive.redesign_time_us};
  j.fixed = {r.fixed.attenuation_db, r.fixed.final_frequency, std::nullopt, std::nullopt};
  return j;
}

std::string bsf_simulation_markdown(const BsfSimulationSetup& s, const simulation::BsfLoopResult& r) {
  std::ostringstream m;
  m << "## Landau's indirect adaptive BSF loop in simulation\n\n"
    << "f_s " << fmt(1.0 / r.sample_time) << " Hz, " << r.t.size() << " samples over " << fmt(s.options.duration_s)
    << " s, ANF " << estimation::to_string(s.options.anf_method) << ", YK redesign "
    << simulation::to_string(s.options.redesign) << ".\n\n"
    << "Attenuation: 10 log10(sum_i |y at w_i|^2 / sum_i |d at w_i|^2) over [" << fmt(r.window_start) << ", "
    << fmt(r.t.back()) << "] s (least-squares amplitudes at the final true frequencies).\n\n"
    << "| run | attenuation dB | redesigns | time per redesign us |\n|---|---|---|---|\n"
    << "| adaptive (ANF + YK) | " << fmt(r.adaptive.attenuation_db, "%.2f") << " | " << r.adaptive.redesigns << " | "
    << fmt(r.adaptive.redesign_time_us, "%.3g") << " |\n"
    << "| fixed BSF | " << fmt(r.fixed.attenuation_db, "%.2f") << " | - | - |\n\n"
    << "| disturbance | kind | time s | from rad/s | to rad/s | settling time s | max lag % |\n|---|---|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < r.changes.size(); ++i)
    for (const simulation::ChangeFigures& c : r.changes[i])
      m << "| " << i << " | " << simulation::to_string(c.change.kind) << " | " << fmt(c.change.time_s) << " | "
        << fmt(c.change.from, "%.6g") << " | " << fmt(c.change.to, "%.6g") << " | "
        << (c.settling_time_s ? fmt(*c.settling_time_s) : std::string("not settled")) << " | "
        << (c.max_lag ? fmt(100 * *c.max_lag, "%.3g") : std::string("-")) << " |\n";
  m << "\nFiles: simulation.csv.\n";
  return m.str();
}

std::string bsf_simulation_csv(const simulation::BsfLoopResult& r) {
  std::ostringstream o;
  const std::size_t N = r.true_frequency.size();
  o << "t,d";
  for (std::size_t i = 0; i < N; ++i) o << ",w_true_" << i;
  o << ",y_adaptive,u_adaptive";
  for (std::size_t i = 0; i < N; ++i) o << ",w_adaptive_" << i;
  o << ",y_fixed,u_fixed\n";
  const std::size_t every = std::max<std::size_t>(1, (r.t.size() - 1 + kCsvRows - 2) / (kCsvRows - 1));
  for (std::size_t k = 0; k < r.t.size(); k += every) {
    o << csv_number(r.t[k]) << "," << csv_number(r.disturbance[k]);
    for (std::size_t i = 0; i < N; ++i) o << "," << csv_number(r.true_frequency[i][k]);
    o << "," << csv_number(r.adaptive.y[k]) << "," << csv_number(r.adaptive.u[k]);
    for (std::size_t i = 0; i < N; ++i) o << "," << csv_number(r.adaptive.frequency[i][k]);
    o << "," << csv_number(r.fixed.y[k]) << "," << csv_number(r.fixed.u[k]) << "\n";
  }
  return o.str();
}

std::string simulation_csv(const Result& r, std::size_t every) {
  std::ostringstream o;
  const std::size_t N = r.true_frequency.size();
  o << "t,r,d";
  for (std::size_t i = 0; i < N; ++i) o << ",w_true_" << i;
  auto head = [&](const char* name, const Run& run) {
    o << ",y_" << name << ",u_" << name << ",d_hat_" << name << ",residual_" << name;
    for (std::size_t i = 0; i < run.frequency.size(); ++i) o << ",w_" << name << "_" << i;
  };
  if (r.adaptive) head("adaptive", *r.adaptive);
  if (r.fixed) head("fixed", *r.fixed);
  o << "\n";
  auto cells = [&](const Run& run, std::size_t k) {
    o << "," << csv_number(run.y[k]) << "," << csv_number(run.u[k]) << "," << csv_number(run.disturbance_estimate[k]) << ","
      << csv_number(run.residual[k]);
    for (const auto& w : run.frequency) o << "," << csv_number(w[k]);
  };
  for (std::size_t k = 0; k < r.samples; k += std::max<std::size_t>(1, every)) {
    o << csv_number(r.t[k]) << "," << csv_number(r.r[k]) << "," << csv_number(r.disturbance[k]);
    for (std::size_t i = 0; i < N; ++i) o << "," << csv_number(r.true_frequency[i][k]);
    if (r.adaptive) cells(*r.adaptive, k);
    if (r.fixed) cells(*r.fixed, k);
    o << "\n";
  }
  return o.str();
}

std::map<std::string, std::string> simulation_plots(const Result& r) {
  std::map<std::string, std::string> f;
  std::vector<std::pair<std::string, const Run*>> runs;
  if (r.adaptive) runs.push_back({"adaptive (ANF)", &*r.adaptive});
  if (r.fixed) runs.push_back({"fixed design", &*r.fixed});
  // With both runs each gets its own panel (adaptive above fixed), so that neither curve
  // hides the other; the reference is drawn in each output panel.
  auto per_run = [&](const std::string& title, const std::string& ylabel, const std::vector<double> Run::*field,
                     bool with_reference) {
    std::vector<LinePanel> panels;
    for (const auto& [name, run] : runs) {
      LinePanel p{name, ylabel, {envelope(name, r.t, run->*field)}};
      if (with_reference) p.series.push_back(envelope("reference", r.t, r.r));
      panels.push_back(std::move(p));
    }
    if (panels.size() == 1) return lines(title, ylabel, panels.front().series);
    return svg_stacked_lines(title, "time (s)", panels);
  };
  f["sim_output.svg"] = per_run("Output y with and without frequency adaptation (Fig. 9)", "y", &Run::y, true);
  f["sim_input.svg"] = per_run("Control input u", "u", &Run::u, false);
  f["sim_residual.svg"] = per_run("Residual disturbance effect y - y_r (y_r: the reference response)", "y - y_r",
                                  &Run::residual, false);
  {
    std::vector<LineSeries> s{envelope("d (true)", r.t, r.disturbance)};
    for (const auto& [name, run] : runs) s.push_back(envelope("d_hat " + name, r.t, run->disturbance_estimate));
    f["sim_disturbance.svg"] = lines("Disturbance and its estimate f_hat / b0 (Fig. 10)", "d (plant input)", s);
  }
  {
    std::vector<LineSeries> s;
    for (std::size_t i = 0; i < r.true_frequency.size(); ++i) {
      s.push_back(envelope("w_" + std::to_string(i) + " true", r.t, r.true_frequency[i]));
      if (r.adaptive) s.push_back(envelope("w_" + std::to_string(i) + " in use", r.t, r.adaptive->frequency[i]));
    }
    f["sim_frequencies.svg"] = lines("Frequencies: true and in use by the controller (Fig. 11)", "rad/s", s);
  }
  return f;
}

}  // namespace rgeso::io
