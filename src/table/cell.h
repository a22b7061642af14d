// One cell of a gain table checked between its breakpoints (docs/batch.md, "Between the
// breakpoints"): the basin-jump rule on the corners' designs and, with validate_between,
// the analysis of the multilinearly interpolated design at the cell's midpoint (the
// design firmware would use there). The midpoint's problem comes from the caller (the
// axes are config keys, resolved by io on the config text). Units: rad/s.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "table/grid.h"
#include "table/point.h"

namespace rgeso::table {

// A point's design as the table lists it: w_o, zeta_n_i, zeta_d_i (NaN without a design).
struct PointDesign {
  bool has_design = false;
  double omega_o = 0.0;
  std::vector<double> zeta_n, zeta_d;
};

// The tuned quantities in table order: omega_o, zeta_n_1 .. zeta_n_N, zeta_d_1 .. zeta_d_N
// (all rad/s): their names and the value of quantity q of a design.
std::vector<std::string> quantity_names(std::size_t N);
double quantity(const PointDesign& d, std::size_t q);

enum class CellStatus {
  corner_failed,  // a corner has no design: nothing to interpolate
  not_checked,    // validate_between is off: only the basin-jump rule ran
  checked,        // the midpoint was analysed: its verdict is result->status
};

struct CellCheck {
  std::size_t id = 0;                // lower-corner point index
  std::vector<std::size_t> corners;  // point indices
  std::vector<double> midpoint;      // axis values
  CellStatus status = CellStatus::not_checked;
  std::vector<std::string> basin;      // quantities whose corner values jump basins
  std::optional<PointResult> result;   // checked: the midpoint's analysis (mode margins)
  // "corner_failed", "not_checked", or the midpoint's point status ("ok", "unstable", ...).
  std::string status_name() const;
};

// `designs` holds every point's design (grid order); `midpoint_problem` gives the problem
// of the config at the cell's midpoint (its design is replaced by the interpolated one
// and its mode by margins here).
CellCheck check_cell(const Grid& grid, const std::vector<std::size_t>& cell, const std::vector<PointDesign>& designs,
                     double basin_ratio, bool validate_between,
                     const std::function<PointProblem(const std::vector<double>& midpoint)>& midpoint_problem);

}  // namespace rgeso::table
