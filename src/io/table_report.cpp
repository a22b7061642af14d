#include "io/table_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <sstream>

#include "io/analysis_result.h"
#include "io/format.h"
#include "io/json_reader.h"
#include "io/report.h"
#include "io/result_fields.h"
#include "io/robust_report.h"
#include "io/svg.h"
#include "io/tuning_report.h"
#include "table/cell.h"
#include "tuning/realisation.h"

namespace rgeso::io {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

json point_key(const TablePlan& plan, std::size_t index, const std::string& status) {
  return write_result(point_key_result(plan, index, status));
}

std::vector<AxisValueResult> axis_points(const TablePlan& plan, const std::vector<double>& x) {
  std::vector<AxisValueResult> v;
  for (std::size_t k = 0; k < x.size(); ++k) v.push_back({plan.pointers[k], x[k]});
  return v;
}

// The values of one point that the table lists (NaN when absent).
struct Row {
  std::string status = "error";
  PointKeyResult point;
  table::PointDesign design;  // NaN without a design
  std::vector<double> observer_gains, controller_gains;
  bool spec_met = true;
  double gm = kNaN, pm = kNaN, dm = kNaN, mm = kNaN;
  std::string robust;  // verdict, "" when not checked
};

// The point report's keys the table lists, read through their declarations
// (io/analysis_result.h, robust/robust_check.h).
struct PointResult {
  PointKeyResult point;
  std::optional<AnalysisResult> analysis;  // with a design
  std::optional<robust::RobustResult> robust;
};

PointResult point_result(const json& r) {
  PointResult p;
  read_result(r.at("point"), "/point", p.point);
  if (r.contains("design")) {
    AnalysisResult a;
    a.design.omega_o = kNaN;  // a report without them lists none
    a.margins.modulus_margin = kNaN;
    a.spec_met = true;
    read_result(r, "", a);
    p.analysis = a;
  }
  if (r.contains("robust")) {
    robust::RobustResult v;
    read_result(r.at("robust"), "/robust", v);
    p.robust = v;
  }
  return p;
}

Row row_of(const json& report, std::size_t N) {
  const PointResult p = point_result(report);
  Row w;
  w.status = p.point.status;
  w.point = p.point;
  table::PointDesign& d = w.design;
  d.omega_o = kNaN;
  d.zeta_n.assign(N, kNaN);
  d.zeta_d.assign(N, kNaN);
  if (p.analysis) {
    const AnalysisResult& a = *p.analysis;
    d.has_design = true;
    d.omega_o = a.design.omega_o;
    for (std::size_t i = 0; i < N; ++i) {
      if (i < a.design.zeta_n.size()) d.zeta_n[i] = a.design.zeta_n[i];
      if (i < a.design.zeta_d.size()) d.zeta_d[i] = a.design.zeta_d[i];
    }
    const Margins& m = a.margins.margins;
    w.gm = m.gain_margin_db.value_or(kNaN);
    w.pm = m.phase_margin_deg.value_or(kNaN);
    w.dm = m.delay_margin_s.value_or(kNaN);
    w.mm = a.margins.modulus_margin;
    w.observer_gains = a.design.observer_gains;
    w.controller_gains = a.design.controller_gains;
    w.spec_met = a.spec_met;
  }
  if (p.robust) w.robust = robust::to_string(p.robust->verdict);
  return w;
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string csv_or_empty(double x) { return std::isnan(x) ? "" : csv_number(x); }

std::string c_number(double x) {
  if (std::isnan(x)) return "NAN";
  char b[40];
  for (int digits = 15; digits <= 17; ++digits) {  // the shortest text that reads back as x
    std::snprintf(b, sizeof b, "%.*g", digits, x);
    if (std::strtod(b, nullptr) == x) break;
  }
  return b;
}

// Text safe inside a C block comment: control characters escaped and every "*/" broken
// into "* /", so a config path or key holding it cannot end the comment early.
std::string comment_text(const std::string& s) {
  std::string t = escape_control(s);
  for (std::size_t k = t.find("*/"); k != std::string::npos; k = t.find("*/", k + 3)) t.replace(k, 2, "* /");
  return t;
}

std::string gain_table_h(const TablePlan& plan, const std::string& config_path, const std::vector<Row>& rows) {
  const std::size_t N = plan.disturbances, P = rows.size(), d = plan.grid.dimensions();
  std::ostringstream o;
  o << "/* Gain table of rgeso-tune " << tool_json()["version"].get<std::string>() << " for " << comment_text(config_path)
    << " (config hash " << plan.hash << ").\n"
    << " *\n * Axes (breakpoints, strictly increasing; units of the config key):\n";
  for (std::size_t k = 0; k < d; ++k)
    o << " *   axis " << k << ": " << comment_text(plan.pointers[k]) << ", " << plan.grid.axes()[k].size()
      << " breakpoints in rgeso_table_axis" << k << "\n";
  o << " * Values, one per grid point (RGESO_TABLE_POINTS):\n"
    << " *   rgeso_table_omega_o     observer bandwidth w_o, rad/s\n";
  if (N)
    o << " *   rgeso_table_zeta_n[][i] zeta_n of resonance i of (7), rad/s (not a damping ratio)\n"
      << " *   rgeso_table_zeta_d[][i] zeta_d of resonance i of (7), rad/s\n";
  o << " *   rgeso_table_ok          1 when the point met every requirement, 0 otherwise\n"
    << " * Layout: row-major over the axes, the last axis fastest: the point with breakpoint\n"
    << " *   numbers (j_0, ..., j_{d-1}) is element ((j_0 n_1 + j_1) n_2 + j_2) ... (n_k: breakpoints\n"
    << " *   of axis k). A point without a design holds NAN.\n"
    << " * Interpolation: multilinear between breakpoints inside the grid; outside it each\n"
    << " *   coordinate is clamped to the nearest end breakpoint.\n */\n"
    << "#ifndef RGESO_GAIN_TABLE_H\n#define RGESO_GAIN_TABLE_H\n\n#include <math.h>\n\n"
    << "#define RGESO_TABLE_DIMENSIONS " << d << "\n#define RGESO_TABLE_POINTS " << P << "\n"
    << "#define RGESO_TABLE_DISTURBANCES " << N << "\n";
  for (std::size_t k = 0; k < d; ++k) o << "#define RGESO_TABLE_AXIS" << k << "_SIZE " << plan.grid.axes()[k].size() << "\n";
  o << "\n";
  auto list = [&](const std::vector<double>& v) {
    std::string s;
    for (std::size_t j = 0; j < v.size(); ++j) s += (j ? ", " : "") + c_number(v[j]);
    return s;
  };
  for (std::size_t k = 0; k < d; ++k)
    o << "static const double rgeso_table_axis" << k << "[" << plan.grid.axes()[k].size() << "] = {"
      << list(plan.grid.axes()[k]) << "};\n";
  std::vector<double> w(P);
  for (std::size_t i = 0; i < P; ++i) w[i] = rows[i].design.omega_o;
  o << "static const double rgeso_table_omega_o[" << P << "] = {" << list(w) << "};\n";
  if (N) {
    for (const char* which : {"zeta_n", "zeta_d"}) {
      o << "static const double rgeso_table_" << which << "[" << P << "][" << N << "] = {\n";
      for (std::size_t i = 0; i < P; ++i)
        o << "  {" << list(std::string(which) == "zeta_n" ? rows[i].design.zeta_n : rows[i].design.zeta_d) << "}" << (i + 1 < P ? "," : "") << "\n";
      o << "};\n";
    }
  }
  o << "static const unsigned char rgeso_table_ok[" << P << "] = {";
  for (std::size_t i = 0; i < P; ++i) o << (i ? ", " : "") << (rows[i].status == "ok" ? 1 : 0);
  o << "};\n\n#endif /* RGESO_GAIN_TABLE_H */\n";
  return o.str();
}

// One cell's validation at its midpoint.
// A cell's check (table::check_cell) and its entry of table.json's cells[].
struct CellCheck {
  table::CellCheck check;
  CellReportResult report;
};

CellCheck check_cell(const TablePlan& plan, const std::vector<std::size_t>& cell, const std::vector<Row>& rows) {
  std::vector<table::PointDesign> designs;
  designs.reserve(rows.size());
  for (const Row& r : rows) designs.push_back(r.design);
  const auto midpoint_problem = [&](const std::vector<double>& x) {
    const std::size_t id = plan.grid.index(cell);
    return point_problem(plan, parse_point_config(plan, x, point_label(plan, "midpoint of the cell at point " + std::to_string(id), x)));
  };
  const table::CellCheck t = table::check_cell(plan.grid, cell, designs, plan.settings.basin_ratio,
                                               plan.settings.validate_between, midpoint_problem);
  CellCheck c{t, {}};
  c.report.cell = t.id;
  c.report.corners = t.corners;
  c.report.midpoint = axis_points(plan, t.midpoint);
  c.report.status = t.status_name();
  if (t.status == table::CellStatus::corner_failed) return c;
  c.report.basin_jump = !t.basin.empty();
  c.report.basin_quantities = t.basin;
  if (t.status != table::CellStatus::checked) return c;
  const table::PointResult& r = *t.result;
  c.report.design = design_result(*r.loop);
  c.report.closed_loop = CellClosedLoopResult{r.analysis->poles.stable, r.analysis->poles.spectral_abscissa};
  c.report.margins = CellMarginsResult{r.analysis->margins, 1.0 / r.analysis->sensitivity_peak.gain};
  c.report.constraints = constraint_results(r.constraints);
  c.report.spec_met = all_satisfied(r.constraints);
  return c;
}

// margins.<key> of a checked cell when it is a finite number.
std::optional<double> cell_margin(const CellReportResult& c, const std::string& key) {
  if (!c.margins) return std::nullopt;
  const Margins& m = c.margins->margins;
  const std::optional<double> v = key == "gain_margin_db"     ? m.gain_margin_db
                                  : key == "phase_margin_deg" ? m.phase_margin_deg
                                  : key == "delay_margin_s"   ? m.delay_margin_s
                                                              : std::optional<double>(c.margins->modulus_margin);
  return v && std::isfinite(*v) ? v : std::nullopt;
}

// The smallest value of margins.<key> over the checked cells with a stable midpoint
// ("abs": of |value|).
std::optional<WorstValueResult> worst_over(const std::vector<CellCheck>& cells, const std::string& key, bool abs) {
  std::optional<WorstValueResult> best;
  double bv = std::numeric_limits<double>::infinity();
  for (const auto& c : cells) {
    // Margins of an unstable loop mean nothing: only stable midpoints count.
    const std::optional<double> v = cell_margin(c.report, key);
    if (!v || !c.report.closed_loop->stable) continue;
    const double x = abs ? std::fabs(*v) : *v;
    if (x < bv) {
      bv = x;
      best = WorstValueResult{*v, c.check.id};
    }
  }
  return best;
}

std::optional<WorstConstraintResult> worst_constraint(const std::vector<CellCheck>& cells) {
  std::optional<WorstConstraintResult> best;
  double bv = -std::numeric_limits<double>::infinity();
  for (const auto& c : cells) {
    if (!c.report.constraints) continue;
    for (const ConstraintResult& k : *c.report.constraints)
      if (k.violation > bv) {
        bv = k.violation;
        best = WorstConstraintResult{k, c.check.id};
      }
  }
  return best;
}

TableWorstResult worst_result(const std::vector<CellCheck>& cells) {
  return {worst_over(cells, "gain_margin_db", true), worst_over(cells, "phase_margin_deg", false),
          worst_over(cells, "delay_margin_s", false), worst_over(cells, "modulus_margin", false), worst_constraint(cells)};
}

TablePointResult table_point_result(const Row& r) {
  TablePointResult p;
  p.point = r.point;
  if (r.design.has_design) {
    p.design = TablePointDesignResult{r.design.omega_o, r.design.zeta_n, r.design.zeta_d, r.observer_gains, r.controller_gains};
    p.margins = TablePointMarginsResult{r.gm, r.pm, r.dm, r.mm};
    p.spec_met = r.spec_met;
  }
  if (!r.robust.empty()) p.robust_verdict = r.robust;
  return p;
}

TableFileResult table_file_result(const TablePlan& plan, const std::string& config_path, const std::vector<Row>& rows,
                                  const std::vector<CellCheck>& cells, const TableWorstResult& worst, const TableOutputs& t) {
  TableFileResult f;
  f.tool = tool_json();
  f.config = escape_control(config_path);
  f.config_hash = plan.hash;
  f.mode = table::to_string(plan.settings.mode);
  for (std::size_t k = 0; k < plan.grid.dimensions(); ++k) {
    TableAxisResult a{plan.pointers[k], plan.grid.axes()[k], {}};
    for (const auto& x : plan.settings.axes[k].follow) a.follow.push_back({x.pointer, x.factor});
    f.axes.push_back(a);
  }
  for (const Row& r : rows) f.points.push_back(table_point_result(r));
  f.validation = {plan.settings.validate_between, plan.settings.basin_ratio, cells.size(), t.cell_violations, t.basin_jumps, worst};
  for (const auto& c : cells) f.cells.push_back(c.report);
  f.ok = t.ok();
  return f;
}

std::string plot_name(const std::string& q, std::size_t axis) { return "table_" + q + "_axis" + std::to_string(axis) + ".svg"; }

// quantity q against axis k: one series per combination of the other axes' breakpoints.
std::string quantity_plot(const TablePlan& plan, const std::string& name, std::size_t q, std::size_t k,
                          const std::vector<Row>& rows) {
  std::map<std::vector<std::size_t>, LineSeries> series;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    auto j = plan.grid.multi_index(i);
    const std::size_t jk = j[k];
    j[k] = 0;
    LineSeries& s = series[j];
    if (s.label.empty()) {
      std::string label;
      for (std::size_t a = 0; a < j.size(); ++a)
        if (a != k) label += (label.empty() ? "" : ", ") + plan.pointers[a] + " = " + format_number(plan.grid.axes()[a][j[a]]);
      s.label = label.empty() ? name : label;
    }
    s.x.push_back(plan.grid.axes()[k][jk]);
    s.y.push_back(table::quantity(rows[i].design, q));
  }
  std::vector<LineSeries> list;
  list.reserve(series.size());
  for (auto& [key, s] : series) list.push_back(s);
  PlotAxes ax;
  ax.title = name + " against " + plan.pointers[k];
  ax.xlabel = plan.pointers[k];
  ax.ylabel = name + " (rad/s)";  // every tuned quantity (w_o, zeta_n, zeta_d) is in rad/s
  return svg_lines(ax, list);
}

}  // namespace

json point_report(const TablePlan& plan, std::size_t index, const std::string& config_path, const PointConfig& pc,
                  const table::PointResult& r) {
  const std::string command = table::to_string(plan.settings.mode);
  json rep;
  if (r.loop && r.analysis) {
    rep = analysis_report(command, config_path, *r.loop, *r.analysis, r.constraints);
    if (r.tuning) rep["realisation"] = realisation_json(rgeso_realisation(*r.loop));
  } else {
    rep = report_header(command, config_path);
  }
  if (r.tuning) rep["tuning"] = tuning_json(*r.tuning, pc.config.tuning);
  if (r.robust) rep["robust"] = robust_json(*r.robust);
  rep["point"] = point_key(plan, index, table::to_string(r.status));
  return rep;
}

PointKeyResult point_key_result(const TablePlan& plan, std::size_t index, const std::string& status) {
  PointKeyResult k;
  k.index = index;
  k.axes = axis_points(plan, plan.grid.point(index));
  k.config_hash = plan.hash;
  k.mode = table::to_string(plan.settings.mode);
  k.status = status;
  return k;
}

json point_error_report(const TablePlan& plan, std::size_t index, const std::string& config_path, const std::string& message) {
  json rep = report_header(table::to_string(plan.settings.mode), config_path);
  PointKeyResult k = point_key_result(plan, index, "error");
  k.error = message;
  rep["point"] = write_result(k);
  return rep;
}

bool is_point_of(const json& j, const TablePlan& plan, std::size_t index) {
  if (!j.is_object() || !j.contains("point") || !j["point"].is_object()) return false;
  const json& p = j["point"];
  if (p.value("config_hash", "") != plan.hash || !p.contains("index") || !p["index"].is_number_unsigned() ||
      p["index"].get<std::size_t>() != index || !p.contains("status") || !p["status"].is_string())
    return false;
  return p.value("axes", json()) == point_key(plan, index, "").at("axes");
}

json shard_manifest(const TablePlan& plan, const std::string& config_path, int k, int n) {
  ShardManifestResult m;
  m.tool = tool_json();
  m.config = escape_control(config_path);
  m.config_hash = plan.hash;
  m.shard = {k, n};
  m.points = plan.grid.size();
  m.indices = table::shard_indices(plan.grid.size(), k, n);
  m.config_json = plan.base;
  return write_result(m);
}

TableOutputs table_outputs(const TablePlan& plan, const std::string& config_path, const std::vector<json>& points) {
  TableOutputs t;
  const std::size_t N = plan.disturbances, P = plan.grid.size(), d = plan.grid.dimensions();
  std::vector<Row> rows;
  for (std::size_t i = 0; i < P; ++i) {
    rows.push_back(row_of(points.at(i), N));
    const std::string& s = rows.back().status;
    if (s == "error" || s == "failed") t.errors.push_back(i);
    else if (s != "ok") t.not_ok.push_back(i);
  }
  const std::vector<std::string> qs = table::quantity_names(N);

  // table.csv
  std::ostringstream csv;
  csv << "index";
  for (const auto& p : plan.pointers) csv << "," << csv_field(p);
  csv << ",status";
  for (const auto& q : qs) csv << "," << q;
  csv << ",gain_margin_db,phase_margin_deg,delay_margin_s,modulus_margin,robust_verdict\n";
  for (std::size_t i = 0; i < P; ++i) {
    const Row& r = rows[i];
    csv << i;
    for (double x : plan.grid.point(i)) csv << "," << csv_number(x);
    csv << "," << r.status;
    for (std::size_t q = 0; q < qs.size(); ++q) csv << "," << csv_or_empty(table::quantity(r.design, q));
    csv << "," << csv_or_empty(r.gm) << "," << csv_or_empty(r.pm) << "," << csv_or_empty(r.dm) << "," << csv_or_empty(r.mm)
        << "," << r.robust << "\n";
  }
  t.files["table.csv"] = csv.str();

  // Cells.
  std::vector<CellCheck> cells;
  for (const auto& cell : plan.grid.cells()) {
    cells.push_back(check_cell(plan, cell, rows));
    const CellCheck& c = cells.back();
    if (c.report.status != "ok" && c.report.status != "not_checked") t.cell_violations.push_back(c.check.id);
    if (!c.check.basin.empty()) t.basin_jumps.push_back(c.check.id);
  }

  // table.json and the report key `table`.
  const TableWorstResult worst = worst_result(cells);
  t.summary = write_result(TableSummaryResult{plan.hash, table::to_string(plan.settings.mode), P, t.errors, t.not_ok,
                                              t.cell_violations, t.basin_jumps, worst, t.ok()});
  const json tj = write_result(table_file_result(plan, config_path, rows, cells, worst, t));
  t.files["table.json"] = tj.dump(2) + "\n";
  t.files["gain_table.h"] = gain_table_h(plan, config_path, rows);

  // table.md and its plots.
  std::ostringstream md;
  const std::string name = plan.base.value("name", escape_control(config_path));
  md << "# " << name << ": gain table\n\n"
     << "Config `" << escape_control(config_path) << "` (hash `" << plan.hash << "`), mode " << table::to_string(plan.settings.mode) << ", "
     << P << " points over " << d << " axes (row-major, last axis fastest).\n\n"
     << "| index";
  for (const auto& p : plan.pointers) md << " | " << p;
  md << " | status";
  for (const auto& q : qs) md << " | " << q;
  md << " | GM (dB) | PM (deg) | modulus margin | robust |\n|---";
  for (std::size_t k = 0; k < d + qs.size() + 5; ++k) md << "|---";
  md << "|\n";
  for (std::size_t i = 0; i < P; ++i) {
    const Row& r = rows[i];
    md << "| " << i;
    for (double x : plan.grid.point(i)) md << " | " << format_number(x);
    md << " | " << (r.status == "ok" ? "ok" : "**" + r.status + "**");
    for (std::size_t q = 0; q < qs.size(); ++q) md << " | " << format_number(table::quantity(r.design, q), "%.5g");
    md << " | " << format_number(r.gm, "%.2f") << " | " << format_number(r.pm, "%.2f") << " | " << format_number(r.mm, "%.3f")
       << " | " << (r.robust.empty() ? "-" : r.robust) << " |\n";
  }
  md << "\n## Between breakpoints\n\n";
  if (cells.empty()) {
    md << "The grid has a single point: no cells.\n";
  } else {
    md << cells.size() << " cells; " << (plan.settings.validate_between ? "the multilinearly interpolated design analysed at each midpoint" : "midpoints not analysed (validate_between false)") << ".\n\n"
       << "| cell | midpoint | status | GM (dB) | PM (deg) | modulus margin | basin jump |\n|---|---|---|---|---|---|---|\n";
    for (const auto& c : cells) {
      std::string mid;
      for (std::size_t k = 0; k < d; ++k) mid += (k ? ", " : "") + format_number(c.check.midpoint[k]);
      auto mg = [&](const char* key, const char* fmt) {
        const std::optional<double> v = cell_margin(c.report, key);
        return v ? format_number(*v, fmt) : std::string("-");
      };
      std::string basin;
      for (const auto& b : c.check.basin) basin += (basin.empty() ? "" : ", ") + b;
      md << "| " << c.check.id << " | " << mid << " | " << (c.report.status == "ok" ? "ok" : "**" + c.report.status + "**") << " | " << mg("gain_margin_db", "%.2f")
         << " | " << mg("phase_margin_deg", "%.2f") << " | " << mg("modulus_margin", "%.3f") << " | " << (basin.empty() ? "" : "**" + basin + "**") << " |\n";
    }
    md << "\nCells are named by their lower corner's point index. A basin jump: some zeta over the cell's corners spans more than a factor "
       << format_number(plan.settings.basin_ratio) << ".\n";
  }
  md << "\n## Plots\n\n";
  for (std::size_t q = 0; q < qs.size(); ++q)
    for (std::size_t k = 0; k < d; ++k) {
      const std::string f = plot_name(qs[q], k);
      t.files[f] = quantity_plot(plan, qs[q], q, k, rows);
      md << "![" << qs[q] << " against " << plan.pointers[k] << "](" << f << ")\n";
    }
  t.files["table.md"] = md.str();
  return t;
}

std::string table_summary(const TableOutputs& t) {
  std::ostringstream o;
  const std::size_t P = t.summary.value("points", std::size_t{0});
  o << "table: " << P << " points, " << P - t.errors.size() - t.not_ok.size() << " ok";
  auto list = [&](const char* what, const std::vector<std::size_t>& v) {
    if (v.empty()) return;
    o << "; " << what << ":";
    for (std::size_t i : v) o << " " << i;
  };
  list("failed", t.errors);
  list("requirements missed at points", t.not_ok);
  list("cells violating between breakpoints", t.cell_violations);
  list("cells with a basin jump", t.basin_jumps);
  o << "\n";
  const json& w = t.summary["worst"];
  auto worst = [&](const char* key, const char* label, const char* fmt) {
    if (w[key].is_object() && w[key]["value"].is_number())
      o << "  worst " << label << " between breakpoints: " << format_number(w[key]["value"].get<double>(), fmt) << " (cell "
        << w[key]["cell"].get<std::size_t>() << ")\n";
  };
  worst("phase_margin_deg", "phase margin (deg)", "%.2f");
  worst("gain_margin_db", "gain margin (dB)", "%.2f");
  worst("modulus_margin", "modulus margin", "%.3f");
  return o.str();
}

}  // namespace rgeso::io
