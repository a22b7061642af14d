#include "table/cell.h"

#include <algorithm>

namespace rgeso::table {

std::vector<std::string> quantity_names(std::size_t N) {
  std::vector<std::string> q{"omega_o"};
  for (std::size_t i = 0; i < N; ++i) q.push_back("zeta_n_" + std::to_string(i + 1));
  for (std::size_t i = 0; i < N; ++i) q.push_back("zeta_d_" + std::to_string(i + 1));
  return q;
}

double quantity(const PointDesign& d, std::size_t q) {
  if (q == 0) return d.omega_o;
  const std::size_t N = d.zeta_n.size();
  return q <= N ? d.zeta_n[q - 1] : d.zeta_d[q - 1 - N];
}

std::string CellCheck::status_name() const {
  switch (status) {
    case CellStatus::corner_failed: return "corner_failed";
    case CellStatus::not_checked: return "not_checked";
    case CellStatus::checked: break;
  }
  return to_string(result->status);
}

CellCheck check_cell(const Grid& grid, const std::vector<std::size_t>& cell, const std::vector<PointDesign>& designs,
                     double basin_ratio, bool validate_between,
                     const std::function<PointProblem(const std::vector<double>& midpoint)>& midpoint_problem) {
  CellCheck c;
  c.id = grid.index(cell);
  c.corners = grid.corners(cell);
  c.midpoint = grid.midpoint(cell);
  for (std::size_t i : c.corners)
    if (!designs[i].has_design) {
      c.status = CellStatus::corner_failed;
      return c;
    }
  const std::vector<std::string> names = quantity_names(designs.at(c.corners.front()).zeta_n.size());
  for (std::size_t q = 1; q < names.size(); ++q) {
    std::vector<double> v;
    for (std::size_t i : c.corners) v.push_back(quantity(designs[i], q));
    if (basin_jump(v, basin_ratio)) c.basin.push_back(names[q]);
  }
  if (!validate_between) {
    c.status = CellStatus::not_checked;
    return c;
  }
  // The design firmware would use at the midpoint: each quantity interpolated. Points
  // outside the cell do not enter the interpolation at its midpoint (weight 0); they are
  // zeroed so that a NaN there cannot poison the weighted sum.
  std::vector<double> interp(names.size());
  for (std::size_t q = 0; q < names.size(); ++q) {
    std::vector<double> v(designs.size(), 0.0);
    for (std::size_t i : c.corners) v[i] = quantity(designs[i], q);
    interp[q] = grid.interpolate(v, c.midpoint);
  }
  PointProblem p = midpoint_problem(c.midpoint);
  p.mode = Mode::margins;
  const std::size_t N = (names.size() - 1) / 2;
  ObserverDesign d;
  d.omega_o = interp[0];
  for (std::size_t i = 0; i < N; ++i) d.resonances.push_back({p.resonance_omegas.at(i), interp[1 + i], interp[1 + N + i]});
  p.design = d;
  c.result = evaluate_point(p);
  c.status = CellStatus::checked;
  return c;
}

}  // namespace rgeso::table
