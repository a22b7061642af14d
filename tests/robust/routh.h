// Routh-Hurwitz count of right half-plane roots: an oracle for the robust tests that is
// independent of the eigenvalue solver the library uses.
#pragma once

#include <cmath>
#include <cstddef>
#include <vector>

#include "algebra/polynomial.h"

namespace rgeso::test {

// Routh-Hurwitz count of roots in the open right half-plane (sign changes in the first
// column), in the scaled variable s = alpha t that brings the coefficients to O(1).
// Returns -1 when a first-column entry vanishes (singular case, not decided here).
inline int routh_rhp_count(const Polynomial& p) {
  const int n = p.degree();
  const double alpha = std::pow(std::abs(p[0] / p.leading()), 1.0 / n);
  std::vector<double> c(static_cast<std::size_t>(n) + 1);  // descending, scaled
  for (int k = 0; k <= n; ++k) c[static_cast<std::size_t>(n - k)] = p[k] * std::pow(alpha, k);
  std::vector<std::vector<double>> rows(2);
  for (int k = 0; k <= n; k += 2) rows[0].push_back(c[static_cast<std::size_t>(k)]);
  for (int k = 1; k <= n; k += 2) rows[1].push_back(c[static_cast<std::size_t>(k)]);
  rows[1].resize(rows[0].size(), 0.0);
  for (int r = 2; r <= n; ++r) {
    const auto& a = rows[static_cast<std::size_t>(r - 2)];
    const auto& b = rows[static_cast<std::size_t>(r - 1)];
    if (b[0] == 0.0) return -1;
    std::vector<double> next(a.size(), 0.0);
    for (std::size_t k = 0; k + 1 < a.size(); ++k) next[k] = (b[0] * a[k + 1] - a[0] * b[k + 1]) / b[0];
    rows.push_back(next);
  }
  int changes = 0;
  for (std::size_t r = 1; r < rows.size(); ++r)
    if ((rows[r][0] > 0) != (rows[r - 1][0] > 0)) ++changes;
  return changes;
}

}  // namespace rgeso::test
