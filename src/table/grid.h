// The operating grid of a gain table: breakpoints per axis, point indices, shards,
// cells, the multilinear interpolation firmware applies between breakpoints, and the
// basin-jump rule (docs/batch.md).
//
// Conventions: point index i runs over the axes row-major, the last axis fastest:
// i = ((j_0 n_1 + j_1) n_2 + j_2) ... with j_k the breakpoint number on axis k. A cell
// is the box between neighbouring breakpoints of every axis that has more than one;
// it is named by its lower corner. Interpolation is multilinear inside the grid and
// clamped outside (a coordinate beyond the last breakpoint uses the last one).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace rgeso::table {

class Grid {
 public:
  // Breakpoints of each axis, each strictly increasing and non-empty (InvalidArgument
  // "table.axes.<k>" otherwise).
  explicit Grid(std::vector<std::vector<double>> axes);

  std::size_t dimensions() const { return axes_.size(); }
  const std::vector<std::vector<double>>& axes() const { return axes_; }
  std::size_t size() const { return size_; }  // number of points

  // Breakpoint numbers (j_0, ..., j_{d-1}) of point i, and back.
  std::vector<std::size_t> multi_index(std::size_t i) const;
  std::size_t index(const std::vector<std::size_t>& j) const;
  // The axis values of point i.
  std::vector<double> point(std::size_t i) const;

  // Cells: their lower corners, in row-major order (empty when every axis has one
  // breakpoint); the point indices of a cell's 2^d' corners (d' = axes with more than
  // one breakpoint), and its midpoint.
  std::vector<std::vector<std::size_t>> cells() const;
  std::vector<std::size_t> corners(const std::vector<std::size_t>& cell) const;
  std::vector<double> midpoint(const std::vector<std::size_t>& cell) const;

  // The multilinear interpolation of per-point values at x (one coordinate per axis),
  // clamped to the grid outside it.
  double interpolate(const std::vector<double>& values, const std::vector<double>& x) const;

 private:
  std::vector<std::vector<double>> axes_;
  std::size_t size_ = 1;
};

// Shard K of N (1 <= K <= N): the indices i < count with i mod N = K - 1.
std::vector<std::size_t> shard_indices(std::size_t count, int k, int n);

// "K/N" with integers 1 <= K <= N; throws InvalidArgument("table.shard", rule).
void parse_shard(const std::string& text, int& k, int& n);

// The basin-jump rule: corner values of one positive quantity (a zeta_n_i or zeta_d_i
// at a cell's corners) jump basins when max / min > ratio. Interpolating between optima
// that far apart (local optima of (52) sit an order of magnitude apart) describes
// neither.
bool basin_jump(const std::vector<double>& corner_values, double ratio);

}  // namespace rgeso::table
