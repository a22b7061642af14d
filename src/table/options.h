// The `table` config section (docs/batch.md): the axes of an operating grid, each a
// JSON pointer into the config with its breakpoints, the keys that follow an axis, and
// what is computed at every point. Declared once through visit(); io reads it (the
// pointers are resolved on the config's JSON in io/table_config.*).
// Units: those of the key an axis points at; factors are dimensionless.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "algebra/enum_names.h"
#include "algebra/fields.h"

namespace rgeso::table {

// What a point computes.
enum class Mode {
  tune,     // the whole `tune`: (52) with the spec's goals, margins, robust check
  margins,  // the analysis of the config's `design` (as `margins`)
};
// Its names, in the order messages list them (algebra/enum_names.h: the one table).
inline constexpr EnumName<Mode> kModeNames[] = {{Mode::tune, "tune"}, {Mode::margins, "margins"}};
constexpr const auto& enum_names(Mode) { return kModeNames; }
inline std::string to_string(Mode v) { return enum_name(kModeNames, v); }

// A key set from an axis value x: value = factor * x (for example a disturbance's
// min and max as fixed fractions of its frequency).
struct Follow {
  std::string pointer;  // JSON pointer of a numeric key of the config
  double factor = 1.0;

  template <class Archive>
  void visit(Archive& a) {
    a("pointer", pointer, "JSON pointer of a numeric key of the config set to factor * the axis value", "",
      any_value().required());
    a("factor", factor, "the key's value is factor * the axis value", "1", any_value());
  }
};

// One axis: exactly one of values, linspace, logspace.
struct Axis {
  std::string pointer;                          // JSON pointer of a numeric key of the config
  std::optional<std::vector<double>> values;    // the breakpoints, strictly increasing
  std::optional<std::vector<double>> linspace;  // [a, b, n]: n evenly spaced values from a to b
  std::optional<std::vector<double>> logspace;  // [a, b, n]: n values from a to b evenly spaced in log
  std::vector<Follow> follow;                   // keys set from this axis' value

  template <class Archive>
  void visit(Archive& a) {
    a("pointer", pointer, "JSON pointer of the numeric config key the axis sets (names its table.csv column)", "",
      any_value().required());
    a("values", values, "the breakpoints, strictly increasing (or linspace, logspace)", "", any_value());
    a("linspace", linspace, "[a, b, n]: n >= 1 evenly spaced values from a to b (a < b when n > 1)", "",
      any_value());
    a("logspace", logspace,
      "[a, b, n]: n >= 1 values from a to b (0 < a < b when n > 1; the values, not exponents), "
      "evenly spaced in log",
      "", any_value());
    a.list("follow", follow, "keys set to factor * the axis value at every point");
  }
};

struct TableOptions {
  std::vector<Axis> axes;
  Mode mode = Mode::tune;
  bool validate_between = true;  // analyse the interpolated design at every cell's midpoint
  double basin_ratio = 10.0;     // a cell's corner zetas further apart than this factor: basin jump

  template <class Archive>
  void visit(Archive& a) {
    a.list("axes", axes, "the grid's axes; point indices run row-major (last axis fastest)",
           any_value().required().non_empty());
    a("mode", mode, "tune: the whole tune at every point; margins: analyse the config's design at every point");
    a("validate_between", validate_between,
      "analyse the multilinearly interpolated design at the midpoint of every cell (spec and margins)");
    a("basin_ratio", basin_ratio,
      "a cell is flagged as a basin jump when some zeta_n_i or zeta_d_i over its corners spans more than this factor",
      "1", above(1));
  }
};

}  // namespace rgeso::table
