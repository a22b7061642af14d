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
#include <string>
#include <vector>

#include "io/command_setup.h"
#include "table/point.h"

namespace rgeso::io {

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

struct TableOutputs {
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
