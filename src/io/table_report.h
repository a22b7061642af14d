// The outputs of `table` and `merge` (docs/batch.md): the point reports
// (DIR/points/<index>.json: the report of `tune`, or of `margins` in margins mode, plus
// the key `point`), the shard manifest (DIR/shard.json), and the table files built from
// the point reports alone, so a merge of shards writes the same bytes as an unsharded
// run: table.csv, table.json, gain_table.h, table.md and its SVG plots, with the
// validation between breakpoints (cell midpoints, basin jumps). Strings and JSON only;
// the app writes the files. Units: rad/s, dB, deg, s.
#pragma once

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "io/analysis_result.h"
#include "io/command_setup.h"
#include "io/result_fields.h"
#include "table/point.h"

namespace rgeso::io {

// The table's report keys, declared once (io/result_fields.h).
struct AxisValueResult {
  std::string pointer;
  double value = 0.0;
  template <class A>
  void visit(A& a) {
    a("pointer", pointer, "the axis: JSON pointer of the config key it sets");
    a("value", value, "its value here (units of the config key)");
  }
};

// The key `point` of a point report.
struct PointKeyResult {
  std::size_t index = 0;
  std::vector<AxisValueResult> axes;
  std::string config_hash, mode, status;
  std::optional<std::string> error;
  template <class A>
  void visit(A& a) {
    a("index", index, "the point's row-major index in the grid");
    a.list("axes", axes, "the point's value on each axis");
    a("config_hash", config_hash, "hash of the table's config (what --resume and merge check)");
    a("mode", mode, "tune or margins");
    a("status", status, "ok, a missed requirement (unstable, spec_violated, not_robust, ...), failed or error");
    a.when("error", error, "the message of a point whose evaluation threw (status error)");
  }
};
PointKeyResult point_key_result(const TablePlan& plan, std::size_t index, const std::string& status);

// DIR/shard.json.
struct ShardManifestResult {  // NOLINT(bugprone-exception-escape): implicit members of a struct holding nlohmann::json (its noexcept destructor's assertion path)
  json tool;
  std::string config, config_hash;
  struct Shard {
    int k = 0, n = 0;
    template <class A>
    void visit(A& a) {
      a("k", k, "this shard, 0-based");
      a("n", n, "the number of shards");
    }
  } shard;
  std::size_t points = 0;
  std::vector<std::size_t> indices;
  json config_json;
  template <class A>
  void visit(A& a) {
    a("tool", tool, "{name, version} of the program");
    a("config", config, "the config's path");
    a("config_hash", config_hash, "hash of the config");
    a.section("shard", shard, "which shard of how many");
    a("points", points, "points of the whole grid");
    a("indices", indices, "the points this shard evaluates");
    a("config_json", config_json, "the config as written (merge re-plans the table from it)");
  }
};

// The smallest margin over the checked cells with a stable midpoint, and its cell.
struct WorstValueResult {
  double value = 0.0;
  std::size_t cell = 0;
  template <class A>
  void visit(A& a) {
    a("value", value, "the margin (units of its key)");
    a("cell", cell, "the cell (lower-corner point index)");
  }
};

// The constraint with the largest violation over the checked midpoints, and its cell.
struct WorstConstraintResult {
  ConstraintResult constraint;
  std::size_t cell = 0;
  template <class A>
  void visit(A& a) {
    a.flatten(constraint);
    a("cell", cell, "the cell (lower-corner point index)");
  }
};

struct TableWorstResult {
  std::optional<WorstValueResult> gain_margin_db, phase_margin_deg, delay_margin_s, modulus_margin;
  std::optional<WorstConstraintResult> constraint;
  template <class A>
  void visit(A& a) {
    a("gain_margin_db", gain_margin_db, "smallest |gain margin| between breakpoints, dB (null: none)");
    a("phase_margin_deg", phase_margin_deg, "smallest phase margin, deg (null: none)");
    a("delay_margin_s", delay_margin_s, "smallest delay margin, s (null: none)");
    a("modulus_margin", modulus_margin, "smallest modulus margin (null: none)");
    a("constraint", constraint, "the constraint with the largest violation at a midpoint (null: none)");
  }
};

// The report key `shard` of `table --shard K/N`.
struct ShardReportResult {
  int k = 0, n = 0;
  std::string config_hash;
  std::size_t points = 0, computed = 0, resumed = 0;
  std::vector<std::size_t> errors, not_ok;
  template <class A>
  void visit(A& a) {
    a("k", k, "this shard, 0-based");
    a("n", n, "the number of shards");
    a("config_hash", config_hash, "hash of the table's config");
    a("points", points, "points of this shard");
    a("computed", computed, "points evaluated by this run");
    a("resumed", resumed, "points kept from an earlier run (--resume)");
    a("errors", errors, "points whose evaluation failed");
    a("not_ok", not_ok, "points that miss a requirement");
  }
};

// The report key `table`.
struct TableSummaryResult {
  std::string config_hash, mode;
  std::size_t points = 0;
  std::vector<std::size_t> errors, not_ok, cell_violations, basin_jumps;
  TableWorstResult worst;
  bool ok = false;
  template <class A>
  void visit(A& a) {
    a("config_hash", config_hash, "hash of the config");
    a("mode", mode, "tune or margins");
    a("points", points, "points of the grid");
    a("errors", errors, "points whose evaluation failed (status failed or error)");
    a("not_ok", not_ok, "points with any other status but ok");
    a("cell_violations", cell_violations, "cells whose midpoint fails the spec");
    a("basin_jumps", basin_jumps, "cells flagged by the basin-jump rule");
    a.section("worst", worst, "the worst values between breakpoints");
    a("ok", ok, "no error, no missed requirement, no violation, no basin jump");
  }
};

// table.json's entries.
struct FollowResult {
  std::string pointer;
  double factor = 1.0;
  template <class A>
  void visit(A& a) {
    a("pointer", pointer, "JSON pointer of a key set from the axis");
    a("factor", factor, "its value is factor * the axis value");
  }
};

struct TableAxisResult {
  std::string pointer;
  std::vector<double> values;
  std::vector<FollowResult> follow;
  template <class A>
  void visit(A& a) {
    a("pointer", pointer, "JSON pointer of the config key the axis sets");
    a("values", values, "its breakpoints");
    a.list("follow", follow, "keys set from the axis value");
  }
};

struct TablePointDesignResult {
  double omega_o = 0.0;
  std::vector<double> zeta_n, zeta_d, observer_gains, controller_gains;
  template <class A>
  void visit(A& a) {
    a("omega_o", omega_o, "w_o", "rad/s");
    a("zeta_n", zeta_n, "zeta_n of (7)", "rad/s");
    a("zeta_d", zeta_d, "zeta_d of (7)", "rad/s");
    a("observer_gains", observer_gains, "l_1..l_{n_o+m}");
    a("controller_gains", controller_gains, "k_1..k_n of (19)");
  }
};

struct TablePointMarginsResult {
  double gain_margin_db = 0.0, phase_margin_deg = 0.0, delay_margin_s = 0.0, modulus_margin = 0.0;
  template <class A>
  void visit(A& a) {
    a("gain_margin_db", gain_margin_db, "the point's gain margin (null: infinite)", "dB");
    a("phase_margin_deg", phase_margin_deg, "its phase margin (null: no gain crossing)", "deg");
    a("delay_margin_s", delay_margin_s, "its delay margin", "s");
    a("modulus_margin", modulus_margin, "its modulus margin");
  }
};

// A point of table.json: its key `point` (without config_hash and mode) and, with a
// design, the values the table lists.
struct TablePointResult {
  PointKeyResult point;
  std::optional<TablePointDesignResult> design;
  std::optional<TablePointMarginsResult> margins;
  std::optional<bool> spec_met;
  std::optional<std::string> robust_verdict;
  template <class A>
  void visit(A& a) {
    Excluding<A> e(a, {"config_hash", "mode"});
    point.visit(e);
    a.when("design", design, "the point's design (when it has one)");
    a.when("margins", margins, "its margins (with a design)");
    a.when("spec_met", spec_met, "every constraint satisfied (with a design)");
    a.when("robust_verdict", robust_verdict, "the robust check's verdict (when checked)");
  }
};

struct CellClosedLoopResult {
  bool stable = false;
  double spectral_abscissa = 0.0;
  template <class A>
  void visit(A& a) {
    a("stable", stable, "every closed-loop pole in Re p < 0");
    a("spectral_abscissa", spectral_abscissa, "max Re p", "rad/s");
  }
};

struct CellMarginsResult {
  Margins margins;
  double modulus_margin = 0.0;
  template <class A>
  void visit(A& a) {
    Excluding<A> e(a, {"gain_crossings", "phase_crossings"});
    margins.visit(e);
    a("modulus_margin", modulus_margin, "min|1 + L(jw)|");
  }
};

// One cell's check between its breakpoints.
struct CellReportResult {
  std::size_t cell = 0;
  std::vector<std::size_t> corners;
  std::vector<AxisValueResult> midpoint;
  std::string status;
  std::optional<bool> basin_jump;
  std::optional<std::vector<std::string>> basin_quantities;
  std::optional<DesignResult> design;
  std::optional<CellClosedLoopResult> closed_loop;
  std::optional<CellMarginsResult> margins;
  std::optional<std::vector<ConstraintResult>> constraints;
  std::optional<bool> spec_met;
  template <class A>
  void visit(A& a) {
    a("cell", cell, "the cell: its lower corner's point index");
    a("corners", corners, "its corners' point indices");
    a.list("midpoint", midpoint, "its midpoint's axis values");
    a("status", status, "ok, unstable, spec_violated, corner_failed, not_checked, ...");
    a.when("basin_jump", basin_jump, "some zeta over the corners spans more than basin_ratio (unless corner_failed)");
    a.when("basin_quantities", basin_quantities, "the quantities that jump");
    a.when("design", design, "the interpolated design analysed at the midpoint (when checked)");
    a.when("closed_loop", closed_loop, "its closed loop");
    a.when("margins", margins, "its margins (docs/margins.md), without the crossing lists");
    a.when("constraints", constraints, "its constraints of (52)");
    a.when("spec_met", spec_met, "every constraint satisfied");
  }
};

struct TableValidationResult {
  bool validate_between = false;
  double basin_ratio = 0.0;
  std::size_t cells = 0;
  std::vector<std::size_t> violations, basin_jumps;
  TableWorstResult worst;
  template <class A>
  void visit(A& a) {
    a("validate_between", validate_between, "the interpolated design analysed at every cell's midpoint");
    a("basin_ratio", basin_ratio, "the basin-jump rule's factor");
    a("cells", cells, "cells of the grid");
    a("violations", violations, "cells whose midpoint fails the spec");
    a("basin_jumps", basin_jumps, "cells flagged by the basin-jump rule");
    a.section("worst", worst, "the worst values between breakpoints");
  }
};

// table.json.
struct TableFileResult {
  json tool;
  std::string command = "table", config, config_hash, mode;
  std::vector<TableAxisResult> axes;
  std::vector<TablePointResult> points;
  TableValidationResult validation;
  std::vector<CellReportResult> cells;
  bool ok = false;
  template <class A>
  void visit(A& a) {
    a("tool", tool, "{name, version} of the program");
    a("command", command, "table");
    a("config", config, "the config's path");
    a("config_hash", config_hash, "hash of the config");
    a("mode", mode, "tune or margins");
    a.list("axes", axes, "the grid's axes");
    a.list("points", points, "every point, row-major");
    a.section("validation", validation, "the check between breakpoints");
    a.list("cells", cells, "every cell's check");
    a("ok", ok, "as in the report key table");
  }
};

// The report of point `index`: the keys of `tune` (or `margins`) and `point` { index,
// axes [{pointer, value}], config_hash, mode, status }.
json point_report(const TablePlan& plan, std::size_t index, const std::string& config_path, const PointConfig& pc,
                  const table::PointResult& r);
// A point whose evaluation threw (numerical trouble): `point` with status "error" and
// the message.
json point_error_report(const TablePlan& plan, std::size_t index, const std::string& config_path,
                        const std::string& message);

// Whether j is a complete report of point `index` of this plan (same config hash, same
// index and axis values, a status): what --resume trusts and merge requires.
bool is_point_of(const json& j, const TablePlan& plan, std::size_t index);

// DIR/shard.json: tool, config path, config hash, shard {k, n}, its indices and the
// config as written (merge re-plans the table from it).
json shard_manifest(const TablePlan& plan, const std::string& config_path, int k, int n);

struct TableOutputs {  // NOLINT(bugprone-exception-escape): implicit members of a struct holding nlohmann::json (its noexcept destructor's assertion path)
  std::map<std::string, std::string> files;  // table.csv, table.json, gain_table.h, table.md, *.svg
  json summary;                              // the report key `table`
  std::vector<std::size_t> errors;           // points whose evaluation failed (status failed or error)
  std::vector<std::size_t> not_ok;           // points with any other status but ok
  std::vector<std::size_t> cell_violations;  // cells (lower-corner index) whose midpoint fails the spec
  std::vector<std::size_t> basin_jumps;      // cells flagged by the basin-jump rule
  bool ok() const { return errors.empty() && not_ok.empty() && cell_violations.empty() && basin_jumps.empty(); }
};

// The table files from every point report (points[i] is point i's report). With
// validate_between, the interpolated design is analysed at every cell's midpoint.
TableOutputs table_outputs(const TablePlan& plan, const std::string& config_path, const std::vector<json>& points);

// The stdout summary of a table (points, failures, validation).
std::string table_summary(const TableOutputs& t);

}  // namespace rgeso::io
