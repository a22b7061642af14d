#include "table/grid.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "algebra/errors.h"

namespace rgeso::table {

Grid::Grid(std::vector<std::vector<double>> axes) : axes_(std::move(axes)) {
  if (axes_.empty()) throw InvalidArgument("table.axes", "needs at least one axis");
  for (std::size_t k = 0; k < axes_.size(); ++k) {
    const auto& a = axes_[k];
    const std::string field = "table.axes." + std::to_string(k);
    if (a.empty()) throw InvalidArgument(field, "has no values");
    for (std::size_t j = 0; j < a.size(); ++j) {
      if (!std::isfinite(a[j])) throw InvalidArgument(field, "value " + std::to_string(j) + " is not finite");
      if (j > 0 && !(a[j] > a[j - 1]))
        throw InvalidArgument(field, "values must be strictly increasing, got " + format_value(a[j - 1]) + " then " +
                                         format_value(a[j]));
    }
    size_ *= a.size();
  }
}

std::vector<std::size_t> Grid::multi_index(std::size_t i) const {
  std::vector<std::size_t> j(axes_.size());
  for (std::size_t k = axes_.size(); k-- > 0;) {
    j[k] = i % axes_[k].size();
    i /= axes_[k].size();
  }
  return j;
}

std::size_t Grid::index(const std::vector<std::size_t>& j) const {
  std::size_t i = 0;
  for (std::size_t k = 0; k < axes_.size(); ++k) i = i * axes_[k].size() + j[k];
  return i;
}

std::vector<double> Grid::point(std::size_t i) const {
  const auto j = multi_index(i);
  std::vector<double> x(axes_.size());
  for (std::size_t k = 0; k < axes_.size(); ++k) x[k] = axes_[k][j[k]];
  return x;
}

std::vector<std::vector<std::size_t>> Grid::cells() const {
  // Lower corners: j_k in [0, n_k - 2] on axes with n_k > 1, 0 on the others.
  std::vector<std::size_t> extent(axes_.size());
  std::size_t count = 1;
  bool any = false;
  for (std::size_t k = 0; k < axes_.size(); ++k) {
    extent[k] = axes_[k].size() > 1 ? axes_[k].size() - 1 : 1;
    any = any || axes_[k].size() > 1;
    count *= extent[k];
  }
  std::vector<std::vector<std::size_t>> out;
  if (!any) return out;
  for (std::size_t c = 0; c < count; ++c) {
    std::vector<std::size_t> j(axes_.size());
    std::size_t r = c;
    for (std::size_t k = axes_.size(); k-- > 0;) {
      j[k] = r % extent[k];
      r /= extent[k];
    }
    out.push_back(j);
  }
  return out;
}

std::vector<std::size_t> Grid::corners(const std::vector<std::size_t>& cell) const {
  std::vector<std::size_t> live;
  for (std::size_t k = 0; k < axes_.size(); ++k)
    if (axes_[k].size() > 1) live.push_back(k);
  std::vector<std::size_t> out;
  for (std::size_t mask = 0; mask < (std::size_t{1} << live.size()); ++mask) {
    std::vector<std::size_t> j = cell;
    for (std::size_t b = 0; b < live.size(); ++b)
      if (mask & (std::size_t{1} << b)) ++j[live[b]];
    out.push_back(index(j));
  }
  return out;
}

std::vector<double> Grid::midpoint(const std::vector<std::size_t>& cell) const {
  std::vector<double> x(axes_.size());
  for (std::size_t k = 0; k < axes_.size(); ++k)
    x[k] = axes_[k].size() > 1 ? 0.5 * (axes_[k][cell[k]] + axes_[k][cell[k] + 1]) : axes_[k][0];
  return x;
}

double Grid::interpolate(const std::vector<double>& values, const std::vector<double>& x) const {
  if (values.size() != size_) throw InvalidArgument("table.values", "needs one value per grid point");
  if (x.size() != axes_.size()) throw InvalidArgument("table.x", "needs one coordinate per axis");
  // Per axis: the lower breakpoint and the weight t of the upper one (clamped).
  std::vector<std::size_t> lo(axes_.size());
  std::vector<double> t(axes_.size(), 0.0);
  for (std::size_t k = 0; k < axes_.size(); ++k) {
    const auto& a = axes_[k];
    if (a.size() == 1 || x[k] <= a.front()) {
      lo[k] = 0;
    } else if (x[k] >= a.back()) {
      lo[k] = a.size() - 2;
      t[k] = 1.0;
    } else {
      lo[k] = static_cast<std::size_t>(std::upper_bound(a.begin(), a.end(), x[k]) - a.begin()) - 1;
      t[k] = (x[k] - a[lo[k]]) / (a[lo[k] + 1] - a[lo[k]]);
    }
  }
  double sum = 0.0;
  for (std::size_t mask = 0; mask < (std::size_t{1} << axes_.size()); ++mask) {
    double w = 1.0;
    std::vector<std::size_t> j = lo;
    for (std::size_t k = 0; k < axes_.size(); ++k) {
      const bool up = mask & (std::size_t{1} << k);
      if (axes_[k].size() == 1) {
        if (up) w = 0.0;
        continue;
      }
      w *= up ? t[k] : 1.0 - t[k];
      if (up) ++j[k];
    }
    if (w != 0.0) sum += w * values[index(j)];
  }
  return sum;
}

std::vector<std::size_t> shard_indices(std::size_t count, int k, int n) {
  if (n < 1 || k < 1 || k > n) throw InvalidArgument("table.shard", "needs 1 <= K <= N");
  std::vector<std::size_t> out;
  for (std::size_t i = static_cast<std::size_t>(k - 1); i < count; i += static_cast<std::size_t>(n)) out.push_back(i);
  return out;
}

void parse_shard(const std::string& text, int& k, int& n) {
  const std::string rule = "must be K/N with integers 1 <= K <= N, got \"" + text + "\"";
  const auto slash = text.find('/');
  if (slash == std::string::npos) throw InvalidArgument("table.shard", rule);
  auto parse = [&](const std::string& s) {
    if (s.empty() || s.find_first_not_of("0123456789") != std::string::npos || s.size() > 9)
      throw InvalidArgument("table.shard", rule);
    return std::atoi(s.c_str());
  };
  k = parse(text.substr(0, slash));
  n = parse(text.substr(slash + 1));
  if (n < 1 || k < 1 || k > n) throw InvalidArgument("table.shard", rule);
}

bool basin_jump(const std::vector<double>& corner_values, double ratio) {
  if (corner_values.empty()) return false;
  const auto [lo, hi] = std::minmax_element(corner_values.begin(), corner_values.end());
  if (!(*lo > 0.0)) return true;
  return *hi / *lo > ratio;
}

}  // namespace rgeso::table
