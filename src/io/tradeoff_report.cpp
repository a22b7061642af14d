#include "io/tradeoff_report.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

#include "io/format.h"
#include "io/result_fields.h"

namespace rgeso::io {

namespace {

// The number of resonances of the sweep's designs (every design of one loop has the same).
std::size_t resonances(const tuning::TradeoffResult& r) {
  std::size_t n = 0;
  for (const auto& p : r.points)
    if (p.has_design) n = std::max(n, p.design.resonances.size());
  return n;
}

}  // namespace

TradeoffPointResult::TradeoffPointResult(const tuning::TradeoffPoint& p) : point(p) {
  if (!p.has_design) return;
  omega_o = p.design.omega_o;
  zeta_n.emplace();
  zeta_d.emplace();
  for (const auto& res : p.design.resonances) {
    zeta_n->push_back(res.zeta_n);
    zeta_d->push_back(res.zeta_d);
  }
}

TradeoffReportResult::TradeoffReportResult(const tuning::TradeoffResult& r, std::string unit_, std::string domain_)
    : result(r), unit(std::move(unit_)), domain(std::move(domain_)) {
  for (const auto& p : r.points) points.emplace_back(p);
}

json tradeoff_json(const tuning::TradeoffResult& r, const std::string& unit, const std::string& domain) {
  return write_result(TradeoffReportResult(r, unit, domain));
}

std::string tradeoff_markdown(const tuning::TradeoffResult& r, const std::string& unit) {
  std::ostringstream o;
  o << "## Trade-off: optimal omega_o against `spec." << r.goal << "`\n\n";
  o << "| " << r.goal << (unit.empty() ? "" : " (" + unit + ")") << " | status | feasible | omega_o (rad/s) | zeta_n | zeta_d | origin |\n"
    << "|---|---|---|---|---|---|---|\n";
  for (const auto& p : r.points) {
    std::string zn = "-", zd = "-";
    if (p.has_design && !p.design.resonances.empty()) {
      zn.clear();
      zd.clear();
      for (std::size_t i = 0; i < p.design.resonances.size(); ++i) {
        zn += (i ? ", " : "") + format_number(p.design.resonances[i].zeta_n, "%.4g");
        zd += (i ? ", " : "") + format_number(p.design.resonances[i].zeta_d, "%.4g");
      }
    }
    o << "| " << format_number(p.limit) << " | " << tuning::to_string(p.status) << " | " << (p.feasible ? "yes" : "**no**")
      << " | " << (p.has_design ? format_number(p.design.omega_o) : std::string("-")) << (p.feasible ? "" : " (least violating)")
      << " | " << zn << " | " << zd << " | " << p.origin << " |\n";
  }
  o << "\nEach point is a full tune warm-started from the previous point's design; " << r.consistency_solves
    << " consistency re-solve(s) from a neighbour's design; " << format_number(r.seconds, "%.3g") << " s";
  if (r.budget_ended) o << "; **the time budget (tuning.max_seconds) ended before the sweep did**";
  o << ".\n";
  return o.str();
}

std::string tradeoff_csv(const tuning::TradeoffResult& r) {
  const std::size_t n = resonances(r);
  std::ostringstream o;
  o << "limit,status,feasible,omega_o";
  for (std::size_t i = 1; i <= n; ++i) o << ",zeta_n_" << i;
  for (std::size_t i = 1; i <= n; ++i) o << ",zeta_d_" << i;
  o << "\n";
  for (const auto& p : r.points) {
    o << csv_number(p.limit) << "," << tuning::to_string(p.status) << "," << (p.feasible ? "true" : "false") << ",";
    if (p.has_design) o << csv_number(p.design.omega_o);
    for (std::size_t i = 0; i < n; ++i) {
      o << ",";
      if (p.has_design && i < p.design.resonances.size()) o << csv_number(p.design.resonances[i].zeta_n);
    }
    for (std::size_t i = 0; i < n; ++i) {
      o << ",";
      if (p.has_design && i < p.design.resonances.size()) o << csv_number(p.design.resonances[i].zeta_d);
    }
    o << "\n";
  }
  return o.str();
}

std::string tradeoff_summary(const tuning::TradeoffResult& r) {
  std::size_t feasible = 0;
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& p : r.points)
    if (p.feasible) {
      ++feasible;
      lo = std::min(lo, p.design.omega_o);
      hi = std::max(hi, p.design.omega_o);
    }
  std::ostringstream o;
  o << "tradeoff " << r.goal << ": " << feasible << " of " << r.points.size() << " points feasible";
  if (feasible > 0) o << ", omega_o from " << format_number(lo) << " to " << format_number(hi) << " rad/s";
  if (r.budget_ended) o << " (the time budget ended before the sweep did)";
  return o.str() + "\n";
}

}  // namespace rgeso::io
