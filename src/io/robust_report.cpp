#include "io/robust_report.h"

#include <sstream>

#include "io/format.h"
#include "io/result_fields.h"

namespace rgeso::io {

using robust::RobustResult;

RobustReportResult robust_report_result(const RobustResult& r) {
  RobustReportResult rep{r, {}};
  RobustDetailsResult& d = rep.details;
  for (const Disturbance& x : r.ranges) d.ranges.push_back({x});
  const robust::Coverage& c = r.coverage;
  d.coverage = {c, c.gaps.size(), {}};
  for (std::size_t i = 0; i < c.gaps.size() && i < 20; ++i) d.coverage.gaps.push_back({c.gaps[i].first, c.gaps[i].second});
  d.uncovered = c.uncovered;
  d.worst_case = r.worst_case;
  d.counter_example = r.counter_example;
  return rep;
}

json robust_json(const RobustResult& r) { return write_result(robust_report_result(r)); }

json plant_perturbation_json(const robust::PlantPerturbationResult& r) { return write_result(r); }

json delay_json(const robust::DelayResult& r) { return write_result(r); }

std::string value_set_csv(const std::vector<robust::ValueSetSample>& samples) {
  std::ostringstream o;
  o.precision(10);
  o << "frequency,kind,index,re,im,margin,tolerance\n";
  for (const auto& s : samples) {
    for (std::size_t i = 0; i < s.hull.vertices.size(); ++i)
      o << s.v << ",hull," << i << "," << s.hull.vertices[i].real() << "," << s.hull.vertices[i].imag() << "," << s.margin
        << "," << s.tolerance << "\n";
    for (std::size_t i = 0; i < s.values.size(); ++i)
      o << s.v << ",vertex," << i << "," << s.values[i].real() << "," << s.values[i].imag() << "," << s.margin << ","
        << s.tolerance << "\n";
  }
  return o.str();
}

std::string robust_summary(const RobustResult& r, const std::vector<RobustResult>& sweep,
                           const std::optional<robust::PlantPerturbationResult>& mc,
                           const std::optional<robust::DelayResult>& delay) {
  std::ostringstream o;
  o << "robust: " << robust::to_string(r.verdict) << " at variation " << format_number(r.variation, "%.4g") << " -- " << r.reason << "\n";
  o << "  plain hull: min margin " << format_number(r.min_margin, "%.4g") << " at " << format_number(r.critical_frequency, "%.5g")
    << " rad/s, min angular gap " << format_number(r.min_angular_gap, "%.4f") << " rad at " << format_number(r.angular_gap_frequency, "%.5g")
    << " rad/s\n";
  if (r.certified_variation) o << "  certified variation: " << format_number(*r.certified_variation, "%.4g") << "\n";
  for (const auto& s : sweep)
    o << "  sweep " << format_number(s.variation, "%.4g") << ": " << robust::to_string(s.verdict) << " (box splits "
      << s.coverage.box_splits << ")\n";
  if (mc)
    o << "  plant Monte Carlo +-" << format_number(100 * mc->fraction, "%.3g") << " %: " << mc->stable << " of "
      << mc->samples + mc->corners << " stable\n";
  if (delay && delay->delay_tolerance_s)
    o << "  delay tolerance " << format_number(*delay->delay_tolerance_s * 1e3, "%.4g") << " ms (delay margin t_m "
      << (delay->delay_margin_s ? format_number(*delay->delay_margin_s * 1e3, "%.4g") : std::string("n/a")) << " ms)\n";
  return o.str();
}

std::string robust_markdown(const RobustResult& r, const std::vector<RobustResult>& sweep,
                            const std::optional<robust::PlantPerturbationResult>& mc,
                            const std::optional<robust::DelayResult>& delay) {
  std::ostringstream o;
  o << "## Robust stability (value sets, Section 5.2)\n\n";
  o << "Verdict: **" << robust::to_string(r.verdict) << "**. " << r.reason << ".\n\n";
  o << "| quantity | value |\n|---|---|\n";
  o << "| variation | " << format_number(r.variation, "%.4g") << " |\n";
  o << "| certified variation | " << (r.certified_variation ? format_number(*r.certified_variation, "%.4g") : std::string("not computed")) << " |\n";
  o << "| plain-hull min margin | " << format_number(r.min_margin, "%.4g") << " at " << format_number(r.critical_frequency, "%.5g") << " rad/s |\n";
  o << "| min largest angular gap | " << format_number(r.min_angular_gap, "%.4f") << " rad at " << format_number(r.angular_gap_frequency, "%.5g") << " rad/s |\n";
  o << "| coverage | [0, " << format_number(r.coverage.low_end, "%.4g") << "] constant term, [" << format_number(r.coverage.high_start, "%.4g")
    << ", inf) leading terms, " << r.coverage.intervals << " certified intervals, " << r.coverage.box_splits << " box splits |\n";
  o << "| members checked | " << r.members_checked << " |\n";
  if (r.worst_case) {
    o << "| worst-case member (" << r.worst_case->source << ") | w = (";
    for (std::size_t i = 0; i < r.worst_case->omega.size(); ++i) o << (i ? ", " : "") << format_number(r.worst_case->omega[i], "%.6g");
    o << ") rad/s at " << format_number(r.worst_case->frequency, "%.6g") << " rad/s, max Re p = "
      << format_number(r.worst_case->spectral_abscissa, "%.4g") << " |\n";
  }
  for (const auto& b : r.coverage.uncovered) {
    o << "| uncovered band | [" << format_number(b.from, "%.6g") << ", " << format_number(b.to, "%.6g") << "] rad/s:";
    for (std::size_t i = 0; i < b.causes.size(); ++i) o << (i ? "," : "") << " " << robust::to_string(b.causes[i]);
    o << " |\n";
  }
  if (r.counter_example) {
    o << "| counter-example | w = (";
    for (std::size_t i = 0; i < r.counter_example->omega.size(); ++i) o << (i ? ", " : "") << format_number(r.counter_example->omega[i], "%.6g");
    o << ") rad/s, max Re p = " << format_number(r.counter_example->spectral_abscissa, "%.4g") << " |\n";
  }
  if (!sweep.empty()) {
    o << "\n| F | verdict | min margin | critical frequency | box splits |\n|---|---|---|---|---|\n";
    for (const auto& s : sweep)
      o << "| " << format_number(s.variation, "%.4g") << " | " << robust::to_string(s.verdict) << " | " << format_number(s.min_margin, "%.4g") << " | "
        << format_number(s.critical_frequency, "%.5g") << " | " << s.coverage.box_splits << " |\n";
  }
  if (mc)
    o << "\nPlant Monte Carlo (coefficients within +-" << format_number(100 * mc->fraction, "%.3g") << " %, seed " << mc->seed << "): "
      << mc->stable << " of " << mc->samples + mc->corners << " closed loops stable (" << mc->corners
      << " extreme corners included), worst max Re p = " << format_number(mc->worst_spectral_abscissa, "%.4g") << ".\n";
  if (delay && delay->delay_tolerance_s)
    o << "\nInput delay: stable up to " << format_number(*delay->delay_tolerance_s * 1e3, "%.5g") << " ms (Pade " << delay->pade_order
      << "); delay margin t_m = " << (delay->delay_margin_s ? format_number(*delay->delay_margin_s * 1e3, "%.5g") : std::string("n/a"))
      << " ms; stable at 0.98 t_m: " << (delay->stable_below ? "yes" : "no") << ", unstable at 1.02 t_m: "
      << (delay->unstable_above ? "yes" : "no") << ".\n";
  return o.str();
}

json robust_run_json(const workflow::RobustRun& run) {
  RobustRunExtras extras{std::nullopt, run.monte_carlo, run.delay};
  if (!run.sweep.empty()) {
    extras.sweep.emplace();
    for (const auto& e : run.sweep) extras.sweep->push_back(robust_report_result(e));
  }
  json j = robust_json(run.result);
  ResultWriter w(j);
  extras.visit(w);
  return j;
}

}  // namespace rgeso::io
