// The `table` config section (docs/batch.md): its keys (table::TableOptions, declared
// once), the axes resolved as JSON pointers on the config text, the grid's point
// configs (the config with every axis key and every following key set) and the
// config hash that ties point files, shards and merges to one config. Errors are
// ConfigError naming the JSON pointer; an invalid point config names the point's
// index and axis values.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "io/json_reader.h"
#include "io/fields_json.h"
#include "table/options.h"
#include "table/grid.h"

namespace rgeso::io {

// The work budget of a table: at most this many grid points (the product of the axes'
// sizes), checked axis by axis before the grid is built; every point's config is parsed
// up front (check_points), a few kilobytes each.
inline constexpr double kMaxTablePoints = 100000;

// A table to compute: the config as written, its hash, the settings and the grid.
struct TablePlan {
  json base;         // the whole config as written (with its table section)
  std::string hash;  // config_hash(base)
  table::TableOptions settings;
  table::Grid grid{{{0.0}}};
  std::vector<std::string> pointers;  // axis k's pointer (its table.csv column)
  std::size_t disturbances = 0;       // N of the base config (the zeta columns; 0 for geso)
};

// 16 lower-case hex digits: FNV-1a (64 bit) of the config's canonical JSON text (keys
// sorted, no whitespace), so reformatting a config keeps its hash and any change of a
// value changes it.
std::string config_hash(const json& config);

// The n values of linspace/logspace [a, b, n] (pointer names the key for errors).
std::vector<double> axis_values(const table::Axis& axis, const std::string& pointer);

// Parses the config text and its table section: every axis has exactly one of values,
// linspace, logspace with at least one value, strictly increasing; every axis and
// follow pointer resolves to a number of the config, outside /table, no key is set
// twice, and the grid has at most kMaxTablePoints points. Does not check the point configs (check_points does).
TablePlan plan_table(const std::string& config_text);
TablePlan plan_table(const json& config);

// The config of the point with axis values x: the config without its table section,
// every axis key set to its value and every follow key to factor * value.
json point_config_json(const TablePlan& plan, const std::vector<double>& x);

// "point 3 (/disturbances/0/frequency = 190, /b0 = 22390)".
std::string point_label(const TablePlan& plan, const std::string& what, const std::vector<double>& x);

}  // namespace rgeso::io
