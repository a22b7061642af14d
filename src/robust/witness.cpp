#include "robust/witness.h"

#include <algorithm>
#include <cmath>

namespace rgeso::robust {

double closest_along(const ClosedLoop& loop, const std::vector<double>& w, std::size_t k, double v, double lo, double hi) {
  const auto& res = loop.design().resonances;
  cplx rest = loop.cd_polynomial().at_jw(v) / loop.cn_polynomial().at_jw(v);
  for (std::size_t j = 0; j < w.size(); ++j) {
    if (j == k) continue;
    const double t = (w[j] * w[j] - v * v) / v;
    rest *= cplx(t, res[j].zeta_d) / cplx(t, res[j].zeta_n);
  }
  const cplx t = cplx(0.0, -1.0) * (res[k].zeta_d * rest + res[k].zeta_n) / (rest + 1.0);
  const double q = v * (t.real() + v);
  if (!std::isfinite(q)) return 0.5 * (lo + hi);
  return std::clamp(std::sqrt(std::max(q, 0.0)), lo, hi);
}


// Local search for an unstable member in the box of an uncovered piece: the start with
// the largest spectral abscissa among the box centre and, per resonance, the member
// closest to zero at the piece's frequency; then coordinate sweeps (a 9-point scan and
// golden-section refinement per resonance) maximising the spectral abscissa.
std::vector<double> search_unstable(const ClosedLoop& loop, const FrequencyBox& box, double v, std::vector<double> start,
                                    const Abscissa& abscissa) {
  bool hit = false;
  std::vector<double> witness;
  auto eval = [&](const std::vector<double>& w) {
    const double a = abscissa(w);
    if (a >= 0.0 && !hit) {
      hit = true;
      witness = w;
    }
    return a;
  };
  auto found = [&] { return hit; };
  std::vector<double> best = std::move(start);
  double fbest = eval(best);
  for (std::size_t k = 0; k < box.size() && !found() && v > 0.0; ++k) {
    std::vector<double> w = box.centre();
    w[k] = closest_along(loop, w, k, v, box.lo[k], box.hi[k]);
    const double f = eval(w);
    if (f > fbest) {
      fbest = f;
      best = w;
    }
  }
  for (int sweep = 0; sweep < 3 && !found(); ++sweep)
    for (std::size_t k = 0; k < box.size() && !found(); ++k) {
      if (!(box.hi[k] > box.lo[k])) continue;
      auto f = [&](double x) {
        std::vector<double> w = best;
        w[k] = x;
        return eval(w);
      };
      const int n = 9;
      double xb = best[k], fb = fbest, step = (box.hi[k] - box.lo[k]) / (n - 1);
      for (int i = 0; i < n && !found(); ++i) {
        const double x = box.lo[k] + i * step, y = f(x);
        if (y > fb) {
          fb = y;
          xb = x;
        }
      }
      double lo = std::max(box.lo[k], xb - step), hi = std::min(box.hi[k], xb + step);
      const double phi = 0.5 * (std::sqrt(5.0) - 1.0);
      for (int it = 0; it < 30 && !found() && hi - lo > 1e-9 * hi; ++it) {
        const double x1 = hi - phi * (hi - lo), x2 = lo + phi * (hi - lo);
        const double y1 = f(x1), y2 = f(x2);
        if (y1 > fb) {
          fb = y1;
          xb = x1;
        }
        if (y2 > fb) {
          fb = y2;
          xb = x2;
        }
        (y1 > y2 ? hi : lo) = y1 > y2 ? x2 : x1;
      }
      best[k] = xb;
      fbest = fb;
    }
  return hit ? witness : best;
}

}  // namespace rgeso::robust
