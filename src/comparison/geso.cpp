#include "comparison/geso.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "algebra/errors.h"
#include "algebra/scalar_solvers.h"

namespace rgeso::comparison {

namespace {
constexpr double kDbPerNeper = 20.0 / 2.302585092994045684;
double db(cplx g) { return 20.0 * std::log10(std::abs(g)); }
}  // namespace

std::vector<GesoOrder> paper_geso_orders() {
  return {{"GESO_1", 0, 1}, {"GESO_2", 1, 1}, {"GESO_3", 1, 2}, {"GESO_4", 1, 3}};
}

double geso_bandwidth(const LoopStructure& geso, double w, double limit_db) {
  if (const auto wo = reachable_geso_bandwidth(geso, w, limit_db)) return *wo;
  throw NumericalError("compare: no GESO bandwidth up to " + format_value(kMaxGesoBandwidth) + " rad/s meets " +
                       format_value(limit_db) + " dB at " + format_value(w) + " rad/s");
}

std::optional<double> reachable_geso_bandwidth(const LoopStructure& geso, double w, double limit_db) {
  auto f = [&](double lwo) {
    ObserverDesign d;
    d.omega_o = std::exp(lwo);
    return kDbPerNeper * ClosedLoop(geso, d).log_abs_gdy(w) - limit_db;
  };
  // |F_i(jw)| falls as w_o grows; (66) asks for the smallest w_o meeting the limit.
  const double a = 0.0, b = std::log(kMaxGesoBandwidth);
  const int steps = 400;
  double x0 = a, f0 = f(a);
  if (f0 <= 0.0) return 1.0;
  for (int k = 1; k <= steps; ++k) {
    const double x1 = a + (b - a) * k / steps, f1 = f(x1);
    if (f1 <= 0.0) return std::exp(brent_root(f, x0, x1, f0, f1, 1e-13));
    x0 = x1;
    f0 = f1;
  }
  return std::nullopt;
}

Comparison describe(const std::string& name, const ClosedLoop& loop, double compare_frequency) {
  Comparison c;
  c.observer = name;
  c.structure = loop.structure();
  c.design = loop.design();
  c.analysis = analyse(loop);
  c.gdy_at_compare_db = db(loop.gdy(compare_frequency));
  const std::vector<double>& grid = c.analysis.grid;
  // G_r^y bandwidth: first crossing of |G_r^y(0)| - 3 dB on the grid, refined.
  const double g0 = db(loop.gry(std::max(1e-9, grid.front() * 1e-3)));
  auto fr = [&](double lw) { return db(loop.gry(std::exp(lw))) - (g0 - 3.0); };
  c.gry_bandwidth = 0.0;
  for (std::size_t i = 1; i < grid.size(); ++i) {
    const double a = std::log(grid[i - 1]), b = std::log(grid[i]);
    const double fa = fr(a), fb = fr(b);
    if (fa > 0.0 && fb <= 0.0) {
      c.gry_bandwidth = std::exp(brent_root(fr, a, b, fa, fb, 1e-13));
      break;
    }
  }
  for (double w : {1e3, 1e4, 1e5}) c.noise.gain_db.push_back({w, db(loop.gnu(w))});
  // Noise peak over (0, 1e5]: adaptive samples of G_n^u there, local maxima refined.
  std::vector<double> band;
  for (double w : grid)
    if (w <= kNoiseBandMax) band.push_back(w);
  band.push_back(kNoiseBandMax);
  const Response G = [&loop](double w) { return loop.gnu(w); };
  const Peak noise = peak_gain(G, sample_adaptive(G, band));
  c.noise.peak_db = 20.0 * std::log10(noise.gain);
  c.noise.peak_frequency = noise.frequency;
  // Asymptote G_n^u ~ K s: evaluate |G_n^u| / w far above every feature.
  double top = 1.0;
  for (const auto& f : loop.features()) top = std::max(top, f.omega);
  for (const cplx& p : c.analysis.poles.poles) top = std::max(top, std::abs(p));
  const double wh = 1e4 * top;
  c.noise.derivative_gain_db = db(loop.gnu(wh)) - 20.0 * std::log10(wh);
  return c;
}

CompareResult compare_observers(const ClosedLoop& rgeso, const std::vector<Disturbance>& disturbances,
                                const Spec& spec) {
  if (disturbances.empty()) throw InvalidArgument("disturbances", "compare needs at least one disturbance");
  if (spec.attenuation_db.size() != disturbances.size())
    throw InvalidArgument("spec.attenuation_db", "compare needs S_i for every disturbance (66)");
  CompareResult r;
  // (65)-(66): the highest narrow-band disturbance, at the top of its range (the paper's
  // 1.1 x 600 = 660 rad/s), with its S_i.
  std::size_t top = 0;
  for (std::size_t i = 1; i < disturbances.size(); ++i)
    if (disturbances[i].max > disturbances[top].max) top = i;
  r.compare_frequency = disturbances[top].max;
  r.compare_limit_db = spec.attenuation_db[top];
  for (const GesoOrder& g : paper_geso_orders()) {
    LoopStructure st = rgeso.structure();
    st.observer = ObserverType::geso;
    st.n_o = std::max(g.n_o, st.n - st.q);  // validity n - q <= n_o (docs/model.md)
    st.m = g.m;
    ObserverDesign d;
    const auto wo = reachable_geso_bandwidth(st, r.compare_frequency, r.compare_limit_db);
    // (66) has no solution: the comparison the limit asks for does not exist (a spec
    // asking -4946 dB ended in exit 3).
    if (!wo)
      throw InvalidArgument("spec.attenuation_db",
                            "compare designs each GESO by (66) for the limit S = " + format_value(r.compare_limit_db) +
                                " dB of disturbance " + std::to_string(top) + " at its max " +
                                format_value(r.compare_frequency) + " rad/s, and no " + g.name + " bandwidth up to " +
                                format_value(kMaxGesoBandwidth) + " rad/s meets it");
    d.omega_o = *wo;
    r.entries.push_back(describe(g.name, ClosedLoop(st, d), r.compare_frequency));
  }
  r.entries.push_back(describe("RGESO", rgeso, r.compare_frequency));
  return r;
}

}  // namespace rgeso::comparison
