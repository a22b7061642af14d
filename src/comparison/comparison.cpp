#include "comparison/comparison.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <utility>

#include "algebra/errors.h"
#include "bsf/analysis.h"
#include "comparison/geso.h"
#include "dob/loop_analysis.h"
#include "observer/analysis.h"

namespace rgeso::comparison {

namespace {

double db(double g) { return 20.0 * std::log10(g); }

// Per-w_i values, band worsts and the worst amplification outside the bands of a row
// whose responses are set, on `grid` (which must resolve the responses) up to `top`.
void fill_frequency_figures(Row& r, const Context& c, const std::vector<double>& grid) {
  const std::vector<double> g = band_fractions(c);
  r.band_fraction = g;
  std::vector<std::pair<double, double>> bands;
  for (std::size_t i = 0; i < c.disturbances.size(); ++i) {
    const double w = c.disturbances[i].frequency;
    r.output_db.push_back(db(std::abs(r.output(w))));
    r.input_db.push_back(db(std::abs(r.input(w))));
    const double lo = w * (1 - g[i]), hi = std::min(w * (1 + g[i]), r.top_frequency);
    bands.push_back({lo, hi});
    r.output_band_db.push_back(db(bsf::interval_peak(r.output, lo, hi, grid).gain));
    r.input_band_db.push_back(db(bsf::interval_peak(r.input, lo, hi, grid).gain));
  }
  std::sort(bands.begin(), bands.end());
  double lo = grid.empty() ? 0.0 : std::min(grid.front(), 1.0);
  bsf::IntervalPeak worst;
  auto scan = [&](double a, double b) {
    if (b <= a) return;
    const bsf::IntervalPeak p = bsf::interval_peak(r.output, a, b, grid);
    if (p.gain > worst.gain) worst = p;
  };
  for (const auto& [a, b] : bands) {
    scan(lo, a);
    lo = std::max(lo, b);
  }
  scan(lo, r.top_frequency);
  r.worst_amplification_db = db(worst.gain);
  r.worst_amplification_frequency = worst.frequency;
}

// A row as its method names it: the method, the methods() entry that made it, its time
// domain and what its output and input responses are.
Row named_row(std::string method, std::string family, std::string time_domain, std::string output_response,
              std::string input_response) {
  Row r;
  r.method = std::move(method);
  r.family = std::move(family);
  r.time_domain = std::move(time_domain);
  r.output_response = std::move(output_response);
  r.input_response = std::move(input_response);
  return r;
}

// The margins of L every row reports beside its modulus margin.
void set_margins(Row& r, const Margins& m) {
  r.gain_margin_db = m.gain_margin_db;
  r.phase_margin_deg = m.phase_margin_deg;
  r.delay_margin_s = m.delay_margin_s;
}

Row observer_row(const std::string& name, const std::string& family, const ClosedLoop& l, const Context& c) {
  auto loop = std::make_shared<ClosedLoop>(l);
  const LoopAnalysis a = analyse(*loop);
  Row r = named_row(name, family, "continuous", "S = 1 / (1 + L), L = C_F G_p", "G_d^y");
  r.output = [loop](double w) { return loop->sensitivity(w); };
  r.input = [loop](double w) { return loop->gdy(w); };
  double wmax = 0.0;
  for (const auto& d : c.disturbances) wmax = std::max(wmax, d.max);
  r.top_frequency = 100.0 * wmax;
  fill_frequency_figures(r, c, a.grid);
  r.modulus_margin = 1.0 / a.sensitivity_peak.gain;
  set_margins(r, a.margins);
  r.controller_order = closed_loop_state_space(*loop).ss.states() - loop->structure().plant_den.degree();
  r.stable = a.poles.stable;
  return r;
}

std::vector<Row> rgeso_rows(const Context& c) {
  Row r = observer_row("RGESO", "rgeso", ClosedLoop(c.structure, c.rgeso), c);
  r.redesign =
      "resonant terms (7) re-centred at the new w_i with the same zeta_n, zeta_d: no solve (re-tuning "
      "zeta by (52) is an optimisation run)";
  return {r};
}

std::vector<Row> geso_rows(const Context& c) {
  LoopStructure st = c.structure;
  st.observer = ObserverType::rgeso;
  const comparison::CompareResult cr = comparison::compare_observers(ClosedLoop(st, c.rgeso), c.disturbances, c.spec);
  std::vector<Row> out;
  for (const auto& e : cr.entries) {
    if (e.observer == "RGESO") continue;
    Row r = observer_row(e.observer, "geso", ClosedLoop(e.structure, e.design), c);
    r.redesign = "none: the GESO has no frequency parameter (its bandwidth (66) covers the highest range)";
    out.push_back(std::move(r));
  }
  return out;
}

std::vector<Row> bsf_rows(const Context& c) {
  if (!c.bsf_plant || !c.bsf_options) throw InvalidArgument("methods", "bsf needs a bsf section in the config");
  auto d = std::make_shared<bsf::Design>(bsf::design(*c.bsf_plant, *c.bsf_options));
  const bsf::Analysis a = bsf::analyse(*d, d->direct);
  const bsf::Responses rsp = bsf::responses(*d, d->direct);
  Row r = named_row("BSF", "bsf", "discrete", "S_yp = A S / P", "G S_yp = z^-d B S / P");
  r.output = [d, rsp](double w) { return rsp.syp(w); };
  r.input = [d, rsp](double w) { return rsp.input_to_output(w); };
  r.top_frequency = a.nyquist * (1 - 1e-7);
  fill_frequency_figures(r, c, a.grid);
  r.modulus_margin = a.modulus_margin;
  set_margins(r, a.margins);
  r.controller_order = std::max(d->direct.r.degree(), d->direct.s.degree());
  r.redesign_system_size = d->yk.bezout.dimension;
  r.redesign = "Youla-Kucera (27): a " + std::to_string(d->yk.bezout.dimension) + " x " +
               std::to_string(d->yk.bezout.dimension) + " Sylvester solve (direct (18): " +
               std::to_string(d->direct.bezout.dimension) + " x " + std::to_string(d->direct.bezout.dimension) + ")";
  r.stable = a.poles.stable;
  return {r};
}

std::vector<Row> dob_rows(const Context& c) {
  if (!c.dob_plant || !c.dob_options) throw InvalidArgument("methods", "dob needs a dob section in the config");
  const dob::DobOptions& o = *c.dob_options;
  if (!o.controller)
    throw InvalidArgument("dob.controller", "required by the dob method (the nominal control (37) closes the loop)");
  const dob::DobDesign d = dob::design_dob(*c.dob_plant, o);
  const auto a = std::make_shared<dob::DobLoopAnalysis>(dob::analyse_dob_loop(d, *o.controller));
  Row r = named_row("DOB", "dob", "continuous", "S = 1 / (1 + L), L at the plant input (u = u_r - d_hat)",
                    "G_d^y (d at the plant input through F)");
  r.output = [a](double w) { return 1.0 / (1.0 + a->loop(w)); };
  r.input = [a](double w) { return a->gdy(w); };
  double wmax = 0.0;
  for (const auto& x : c.disturbances) wmax = std::max(wmax, x.max);
  for (double w : o.omega) wmax = std::max(wmax, w);
  r.top_frequency = 100.0 * wmax;
  std::vector<double> grid;
  for (const Sample& s : a->gdy_samples) grid.push_back(s.w);
  fill_frequency_figures(r, c, grid);
  // S -> 1 at infinity: L is strictly proper (the plant is).
  r.modulus_margin = 1.0 / peak_gain(r.output, sample_adaptive(r.output, grid), 1.0).gain;
  set_margins(r, a->margins);
  r.controller_order = a->controller_order;
  r.redesign =
      "the model (5)-(7) recomputed for the new w_i (closed form, p x p); (13)-(17) and the gains of (37) do not "
      "depend on w_i: no solve";
  r.stable = a->stable;
  return {r};
}

}  // namespace

std::vector<double> band_fractions(const Context& c) {
  std::vector<double> g;
  for (std::size_t i = 0; i < c.disturbances.size(); ++i) {
    const Disturbance& d = c.disturbances[i];
    if (i < c.spec.band_fraction.size()) g.push_back(c.spec.band_fraction[i]);
    else if (d.max > d.min) g.push_back(std::max(d.frequency - d.min, d.max - d.frequency) / d.frequency);
    else g.push_back(0.02);
  }
  return g;
}

const std::vector<Method>& methods() {
  static const std::vector<Method> m = {{"rgeso", rgeso_rows}, {"geso", geso_rows}, {"bsf", bsf_rows},
                                             {"dob", dob_rows}};
  return m;
}

std::vector<Row> compare(const Context& c, const std::vector<std::string>& names) {
  std::vector<Row> out;
  for (const std::string& n : names) {
    const auto it = std::find_if(methods().begin(), methods().end(), [&](const Method& m) { return m.name == n; });
    if (it == methods().end()) {
      std::string known;
      for (const Method& m : methods()) known += (known.empty() ? "" : ", ") + m.name;
      throw InvalidArgument("methods", "unknown method \"" + n + "\" (known: " + known + ")");
    }
    for (Row& r : it->rows(c)) out.push_back(std::move(r));
  }
  return out;
}

}  // namespace rgeso::comparison
