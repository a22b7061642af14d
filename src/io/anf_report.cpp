#include "io/anf_report.h"

#include <cstdio>
#include <sstream>

#include "estimation/requirement.h"
#include "io/format.h"
#include "io/plots.h"
#include "io/result_fields.h"

namespace rgeso::io {
namespace {

using estimation::CampaignOptions;
using estimation::CampaignResult;
using estimation::Method;

AnfParametersResult anf_parameters_result(const estimation::AnfOptions& o) {
  AnfParametersResult p{o.lambda_0, o.lambda_r, o.lambda_inf, o.gamma_0, o.gamma_r, o.gamma_inf,  o.p_0,
                        o.delta_0,  o.epsilon,  o.kappa,      o.delta_max, o.cascaded_gradient, {}};
  p.prefilter.enabled = o.prefilter.enabled;
  if (o.prefilter.enabled) {
    p.prefilter.low = o.prefilter.low;
    p.prefilter.high = o.prefilter.high;
  }
  return p;
}

}  // namespace

AnfResult anf_result(const CampaignOptions& o, const CampaignResult& result) {
  AnfResult a;
  a.sample_time = o.anf.sample_time;
  a.samples = o.samples;
  a.runs = o.runs;
  a.seed = o.seed;
  a.threads = result.threads;
  a.frequencies = o.frequencies;
  a.omega_min = o.bounds.omega_min;
  a.omega_max = o.bounds.omega_max;
  a.initial_fraction = o.initial_fraction;
  a.tolerance = o.tolerance;
  a.parameters = anf_parameters_result(o.anf);
  a.results = result.results;
  a.tracking = result.tracking;
  a.requirement.satisfied = estimation::anf_requirement_met(result);
  for (const auto* c : estimation::unconverged_supervised_cases(result)) a.requirement.failed_cases.push_back({*c});
  return a;
}

json anf_json(const CampaignOptions& o, const CampaignResult& result) { return write_result(anf_result(o, result)); }

std::string anf_markdown(const std::string& title, const CampaignOptions& o, const CampaignResult& r) {
  std::ostringstream m;
  m << "# " << title << "\n\n";
  m << "Sample time " << format_number(o.anf.sample_time) << " s, " << o.samples << " samples, " << o.runs
    << " runs per case, seed " << o.seed << ", theta(0) = " << format_number(o.initial_fraction) << " theta*, P(0) = "
    << format_number(o.anf.p_0) << " I. Convergence: every final relative error < " << format_number(100.0 * o.tolerance) << " %.\n\n";
  m << "## Convergence (Table 2)\n\n| method | supervision | SNR dB | converged | median final rel. error | worst |\n"
       "|---|---|---|---|---|---|\n";
  for (const auto& c : r.results)
    m << "| " << estimation::to_string(c.method) << " | " << (c.supervision ? "yes" : "no") << " | " << format_number(c.snr_db)
      << " | " << c.converged << " / " << c.runs << " | " << format_number(c.final_relative_error_median, "%.3g") << " | "
      << format_number(c.final_relative_error_max, "%.3g") << " |\n";
  if (!r.tracking.empty()) {
    m << "\n## Tracking (Table 3): standard deviation of the final bias, rad/s\n\n| method | supervision | rate "
         "rad/s^2 | SNR dB | bias SD per frequency | mean bias | converged |\n|---|---|---|---|---|---|---|\n";
    for (const auto& t : r.tracking) {
      m << "| " << estimation::to_string(t.method) << " | " << (t.supervision ? "yes" : "no") << " | " << format_number(t.rate)
        << " | " << format_number(t.snr_db) << " |";
      for (double x : t.bias_sd) m << " " << format_number(x, "%.4f");
      m << " |";
      for (double x : t.bias_mean) m << " " << format_number(x, "%.3f");
      m << " | " << t.converged << " / " << t.runs << " |\n";
    }
  }
  m << "\nRequirement (exit 1 when it fails): every supervised run converges: "
    << (estimation::anf_requirement_met(r) ? "met" : "NOT met") << ".\n";
  return m.str();
}

std::string anf_summary(const CampaignResult& r) {
  std::ostringstream s;
  s << "anf: convergence counts (Table 2)\n";
  for (const auto& c : r.results) {
    char line[160];
    std::snprintf(line, sizeof line, "  %-13s %-13s SNR %6.1f dB  %4zu / %zu converged, median error %s\n",
                  estimation::to_string(c.method).c_str(), c.supervision ? "supervised" : "unsupervised", c.snr_db,
                  c.converged, c.runs, format_number(c.final_relative_error_median, "%.3g").c_str());
    s << line;
  }
  for (const auto& t : r.tracking) {
    std::string sd;
    for (double x : t.bias_sd) sd += " " + format_number(x, "%.4f");
    char line[200];
    std::snprintf(line, sizeof line, "  tracking %-13s rate %g rad/s^2 SNR %6.1f dB  bias SD%s rad/s\n",
                  estimation::to_string(t.method).c_str(), t.rate, t.snr_db, sd.c_str());
    s << line;
  }
  s << "  requirement (every supervised run converges): " << (estimation::anf_requirement_met(r) ? "met" : "NOT met") << "\n";
  return s.str();
}

std::string anf_traces_csv_number(const CampaignResult& r) {
  std::ostringstream c;
  c.precision(10);
  std::size_t n = 0;
  for (const auto& t : r.traces)
    if (!t.estimates.empty()) n = t.estimates.front().size();
  c << "method,supervision,snr_db,rate,time";
  for (std::size_t i = 0; i < n; ++i) c << ",estimate_" << i + 1;
  for (std::size_t i = 0; i < n; ++i) c << ",true_" << i + 1;
  c << "\n";
  for (const auto& t : r.traces)
    for (std::size_t k = 0; k < t.time.size(); ++k) {
      c << estimation::to_string(t.method) << "," << (t.supervision ? "true" : "false") << "," << t.snr_db << ","
        << t.rate << "," << t.time[k];
      for (double x : t.estimates[k]) c << "," << csv_number(x);
      for (double x : t.truth[k]) c << "," << csv_number(x);
      c << "\n";
    }
  return c.str();
}

std::map<std::string, std::string> anf_files(const CampaignResult& r) {
  std::map<std::string, std::string> files;
  std::ostringstream t2, t3;
  t2 << "method,supervision,snr_db,runs,converged,final_relative_error_median,final_relative_error_max\n";
  for (const auto& c : r.results)
    t2 << estimation::to_string(c.method) << "," << (c.supervision ? "true" : "false") << "," << c.snr_db << ","
       << c.runs << "," << c.converged << "," << csv_number(c.final_relative_error_median) << ","
       << csv_number(c.final_relative_error_max) << "\n";
  files["anf_results.csv"] = t2.str();
  if (!r.tracking.empty()) {
    const std::size_t n = r.tracking.front().bias_sd.size();
    t3 << "method,supervision,rate,snr_db,runs,finite_runs,converged";
    for (std::size_t i = 0; i < n; ++i) t3 << ",bias_sd_" << i + 1;
    for (std::size_t i = 0; i < n; ++i) t3 << ",bias_mean_" << i + 1;
    t3 << "\n";
    for (const auto& t : r.tracking) {
      t3 << estimation::to_string(t.method) << "," << (t.supervision ? "true" : "false") << "," << t.rate << ","
         << t.snr_db << "," << t.runs << "," << t.finite_runs << "," << t.converged;
      for (double x : t.bias_sd) t3 << "," << csv_number(x);
      for (double x : t.bias_mean) t3 << "," << csv_number(x);
      t3 << "\n";
    }
    files["anf_tracking.csv"] = t3.str();
  }
  if (!r.traces.empty()) {
    files["anf_traces.csv"] = anf_traces_csv_number(r);
    files.merge(anf_trace_plots(r));
  }
  return files;
}

}  // namespace rgeso::io
