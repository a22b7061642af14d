#include "io/plots.h"

#include <algorithm>
#include <cmath>
#include <functional>

#include "implementation/sampled_data.h"
#include "io/format.h"
#include "lti/log_grid.h"

namespace rgeso::io {

namespace {

// One response of `loop` sampled on w.
BodeSeries sample(const std::string& label, const std::vector<double>& w, const std::function<cplx(double)>& g) {
  BodeSeries s{label, w, {}};
  s.g.reserve(w.size());
  for (double x : w) s.g.push_back(g(x));
  return s;
}

}  // namespace

std::vector<BodeLimit> spec_limits(const Config& cfg, double lo, double hi) {
  std::vector<BodeLimit> limits;
  if (!cfg.spec) return limits;
  const Spec& sp = *cfg.spec;
  const std::vector<double> wd = cfg.resonance_frequencies();
  for (std::size_t i = 0; i < sp.attenuation_db.size(); ++i) limits.push_back({"S", wd[i], wd[i], sp.attenuation_db[i]});
  for (std::size_t i = 0; i < sp.band_db.size(); ++i)
    for (double side : {-1.0, 1.0}) {
      const double w = wd[i] * (1 + side * sp.band_fraction[i]);
      limits.push_back({"P", w, w, sp.band_db[i]});
    }
  if (sp.hinf_db) limits.push_back({"M", lo, hi, *sp.hinf_db});
  return limits;
}

BodeMargins bode_margins(const Margins& m) {
  BodeMargins b;
  for (const auto& c : m.gain_crossings) b.gain_crossings.push_back({c.frequency, c.phase_margin_deg});
  for (const auto& c : m.phase_crossings) b.phase_crossings.push_back({c.frequency, c.gain_margin_db});
  return b;
}

std::string margins_title(const Margins& m) {
  std::string t = "GM = ";
  t += m.gain_margin_db ? format_number(*m.gain_margin_db, "%.4g") + " dB (at " +
                              format_number(m.gain_margin_frequency.value_or(NAN), "%.4g") + " rad/s)"
                        : std::string("Inf");
  t += ", PM = ";
  t += m.phase_margin_deg ? format_number(*m.phase_margin_deg, "%.4g") + " deg (at " +
                                format_number(m.crossover_frequency.value_or(NAN), "%.4g") + " rad/s)"
                          : std::string("Inf");
  return t;
}

namespace {

// The band of the analysis plots: one decade beyond the loop's features on each side,
// widened to a factor 2 beyond every crossing of `marks` (listed in `crossings`).
std::pair<double, double> plot_band(const ClosedLoop& loop, const BodeMargins& marks, std::vector<double>& crossings) {
  double fmin = INFINITY, fmax = 0.0;
  for (const auto& f : loop.features())
    if (f.omega > 0 && std::isfinite(f.omega)) {
      fmin = std::min(fmin, f.omega);
      fmax = std::max(fmax, f.omega);
    }
  double lo = fmin / 10.0, hi = fmax * 10.0;
  for (const auto* list : {&marks.gain_crossings, &marks.phase_crossings})
    for (const auto& c : *list)
      if (c.frequency > 0 && std::isfinite(c.frequency)) crossings.push_back(c.frequency);
  for (double x : crossings) {
    lo = std::min(lo, x / 2.0);
    hi = std::max(hi, x * 2.0);
  }
  return {lo, hi};
}

// The points of grid in [lo, hi] and the extra frequencies, sorted, without repeats.
std::vector<double> band_points(const std::vector<double>& grid, double lo, double hi,
                                const std::vector<double>& extra = {}) {
  std::vector<double> w;
  for (double x : grid)
    if (x >= lo && x <= hi) w.push_back(x);
  for (double x : extra)
    if (x >= lo && x <= hi) w.push_back(x);
  std::sort(w.begin(), w.end());
  w.erase(std::unique(w.begin(), w.end()), w.end());
  return w;
}

std::string nyquist_title(const std::string& what, const LoopAnalysis& a) {
  return "Nyquist plot of " + what + ": modulus margin " + format_number(1.0 / a.sensitivity_peak.gain, "%.4g") +
         " (at " + format_number(a.sensitivity_peak.frequency, "%.4g") + " rad/s), disk margin alpha = " +
         format_number(a.disk_margin.alpha, "%.4g");
}

}  // namespace

std::string nyquist_plot(const std::string& title, const std::function<cplx(double)>& L,
                         const std::vector<double>& grid, const LoopAnalysis& a, cplx at_infinity) {
  std::vector<double> keep;
  auto keep_finite = [&](double x) {
    if (x > 0 && std::isfinite(x)) keep.push_back(x);
  };
  keep_finite(a.sensitivity_peak.frequency);
  keep_finite(a.disk_margin.frequency);
  for (const auto& c : a.margins.gain_crossings) keep_finite(c.frequency);
  for (const auto& c : a.margins.phase_crossings) keep_finite(c.frequency);
  std::vector<double> base;
  for (double x : grid)
    if (x > 0 && std::isfinite(x)) base.push_back(x);
  const std::size_t budget = kMaxNyquistPoints - keep.size() - 1;
  if (base.size() > budget) {
    const std::size_t d = (base.size() + budget - 1) / budget;
    std::vector<double> every;
    for (std::size_t k = 0; k < base.size(); k += d) every.push_back(base[k]);
    if ((base.size() - 1) % d != 0) every.push_back(base.back());
    base = std::move(every);
  }
  const std::vector<double> w = band_points(base, 0.0, HUGE_VAL, keep);
  std::vector<cplx> z;
  z.reserve(w.size());
  for (double x : w) z.push_back(L(x));
  NyquistMarks m;
  m.modulus_margin = 1.0 / a.sensitivity_peak.gain;
  m.closest_frequency = a.sensitivity_peak.frequency;
  m.closest_point = std::isfinite(m.closest_frequency) ? L(m.closest_frequency) : at_infinity;
  m.disk_alpha = a.disk_margin.alpha;
  m.disk_frequency = a.disk_margin.frequency;
  return svg_nyquist(title, w, z, m);
}

Files analysis_plots(const ClosedLoop& loop, const Config& cfg, const LoopAnalysis& a) {
  const BodeMargins marks = bode_margins(a.margins);
  std::vector<double> crossings;
  const auto [lo, hi] = plot_band(loop, marks, crossings);
  const std::vector<double> w = band_points(a.grid, lo, hi);
  // The loop is sampled at its crossings too, so its curves pass through the marks.
  const std::vector<double> wl = band_points(a.grid, lo, hi, crossings);
  const auto L = [&](double x) { return loop.loop(x); };
  Files f;
  f["bode_gdy.svg"] = svg_bode("G_d^y: input disturbance to output",
                               {sample("G_d^y", w, [&](double x) { return loop.gdy(x); })}, spec_limits(cfg, lo, hi));
  f["bode_gry.svg"] = svg_bode("G_r^y: reference to output", {sample("G_r^y", w, [&](double x) { return loop.gry(x); })});
  f["bode_gnu.svg"] =
      svg_bode("G_n^u: measurement noise to control input", {sample("G_n^u", w, [&](double x) { return loop.gnu(x); })});
  f["bode_loop.svg"] = svg_bode("L = C_F G_p: " + margins_title(a.margins),
                                {sample("L (loop broken at the plant input)", wl, L)}, {}, marks);
  f["nyquist.svg"] = nyquist_plot(nyquist_title("L = C_F G_p", a), L, a.grid, a);
  return f;
}

Files sampled_plots(const ClosedLoop& loop, const Config& cfg, const workflow::ExportRun& run) {
  const implementation::SampledLoop sl = implementation::sampled_loop(run.controller, loop.structure());
  const LoopAnalysis& sa = run.sampled.analysis;
  const double nyquist = M_PI / run.controller.sample_time;
  const BodeMargins marks = bode_margins(sa.margins);
  std::vector<double> crossings, continuous_crossings;
  auto [lo, hi] = plot_band(loop, marks, crossings);
  const double clo = plot_band(loop, bode_margins(run.continuous.margins), continuous_crossings).first;
  lo = std::min(lo, clo);
  const std::vector<double> ws = band_points(sa.grid, lo, nyquist, crossings);
  const std::vector<double> wc = band_points(run.continuous.grid, lo, 3.0 * nyquist, continuous_crossings);
  const std::string fs = format_number(*run.options.sampling_frequency_hz, "%.6g") + " Hz";
  const std::vector<BodeLine> line{{"Nyquist pi/T = " + format_number(nyquist, "%.4g") + " rad/s", nyquist}};
  const auto Ls = [&](double x) { return sl.loop(x); };
  // The sampled curves wide, the continuous ones drawn over them thin: both stay visible
  // where they agree.
  auto wide = [](BodeSeries s) {
    s.width = 3.5;
    return s;
  };
  Files f;
  f["bode_loop_sampled.svg"] =
      svg_bode("Sampled L(e^jwT) at " + fs + ": " + margins_title(sa.margins),
               {wide(sample("L(e^jwT), sampled", ws, Ls)), sample("L(jw), continuous", wc, [&](double x) { return loop.loop(x); })},
               {}, marks, line);
  f["bode_gdy_sampled.svg"] =
      svg_bode("G_d^y sampled at " + fs + " and continuous",
               {wide(sample("G_d^y sampled", ws, [&](double x) { return sl.gdy(x); })),
                sample("G_d^y continuous", wc, [&](double x) { return loop.gdy(x); })},
               spec_limits(cfg, lo, 3.0 * nyquist), {}, line);
  f["nyquist_sampled.svg"] = nyquist_plot(nyquist_title("the sampled L(e^jwT) at " + fs, sa), Ls, sa.grid, sa);
  return f;
}

Files comparison_plots(const comparison::CompareResult& c, const Config& cfg) {
  constexpr double lo = 1.0, hi = 1e7;
  std::vector<double> all;
  for (const auto& e : c.entries) all.insert(all.end(), e.analysis.grid.begin(), e.analysis.grid.end());
  std::sort(all.begin(), all.end());
  std::vector<double> w;
  for (double x : all)
    if (x >= lo && x <= hi && (w.empty() || x / w.back() > 1.001)) w.push_back(x);
  std::vector<BodeSeries> gdy, gnu, gry;
  for (const auto& e : c.entries) {
    const ClosedLoop l(e.structure, e.design);
    gdy.push_back(sample(e.observer, w, [&](double x) { return l.gdy(x); }));
    gnu.push_back(sample(e.observer, w, [&](double x) { return l.gnu(x); }));
    gry.push_back(sample(e.observer, w, [&](double x) { return l.gry(x); }));
  }
  Files f;
  f["compare_gdy.svg"] = svg_bode("G_d^y of GESO_1..4 and the RGESO (Fig. 6)", gdy, spec_limits(cfg, lo, hi));
  f["compare_gry.svg"] = svg_bode("G_r^y of GESO_1..4 and the RGESO (Fig. 7)", gry);
  f["compare_gnu.svg"] = svg_bode("G_n^u of GESO_1..4 and the RGESO (Fig. 8)", gnu);
  return f;
}

Files method_plots(const std::vector<comparison::Row>& rows, const std::vector<Disturbance>& d) {
  double wmin = INFINITY;
  for (const auto& x : d) wmin = std::min(wmin, x.min > 0 ? x.min : x.frequency);
  std::vector<BodeSeries> out, in;
  for (const auto& r : rows) {
    std::vector<double> w = log_grid(wmin / 10.0, r.top_frequency, 200);
    for (const auto& x : d)
      for (int k = -200; k <= 200; ++k) {
        const double v = x.frequency * (1 + 0.05 * k / 200.0);
        if (v < r.top_frequency) w.push_back(v);
      }
    std::sort(w.begin(), w.end());
    out.push_back(sample(r.method + " (" + r.output_response + ")", w, r.output));
    in.push_back(sample(r.method + " (" + r.input_response + ")", w, r.input));
  }
  Files f;
  f["compare_methods_output.svg"] = svg_bode("Output disturbance to output, every method", out);
  f["compare_methods_input.svg"] = svg_bode("Input disturbance to output, every method", in);
  return f;
}

Files bsf_plots(const bsf::Design& d, const bsf::Analysis& a) {
  const bsf::Responses r = bsf::responses(d, d.direct);
  std::vector<BodeLimit> limits;
  for (std::size_t i = 0; i < d.filters.size(); ++i) {
    const auto& f = d.filters[i];
    limits.push_back({"-M", f.omega, f.omega, -f.attenuation_db});
    for (double e : {a.bands[i].lo, a.bands[i].hi}) limits.push_back({"band", e, e, -f.attenuation_db / 2});
  }
  Files out;
  out["bsf_syp.svg"] = svg_bode("BSF design: S_yp (output disturbance to output) and S_up, up to Nyquist",
                                {sample("S_yp", a.grid, [&](double x) { return r.syp(x); }),
                                 sample("S_up", a.grid, [&](double x) { return r.sup(x); })},
                                limits);
  return out;
}

namespace {

std::string hue(double t) {  // t in [0, 1]: blue -> red through the hue circle
  return "hsl(" + format_number(240.0 * (1.0 - std::clamp(t, 0.0, 1.0)), "%.0f") + ",80%,45%)";
}

// One square panel of the complex plane, [cx - R, cx + R] x [-R, R], with the hulls of
// `which` coloured by frequency over [vmin, vmax] and the origin marked.
void value_set_panel(svg::Document& d, double x0, double y0, double size, double cx, double R,
                     const std::vector<robust::ValueSetSample>& samples, const std::vector<std::size_t>& which,
                     double vmin, double vmax, const std::string& title) {
  const svg::Panel p{x0, y0, size, size, cx - R, cx + R, -R, R, false};
  d.frame(p, "white");
  d.text(x0 + size / 2, y0 - 8, title, 13, "middle");
  d.clip_begin(p);
  d.line(p.x0, p.y(0), p.x0 + p.w, p.y(0), "#bbb");
  d.line(p.x(0), p.y0, p.x(0), p.y0 + p.h, "#bbb");
  for (std::size_t k : which) {
    const auto& s = samples[k];
    if (s.hull.vertices.empty()) continue;
    const double t = vmax > vmin ? std::log(s.v / vmin) / std::log(vmax / vmin) : 0.5;
    d.polygon(p, s.hull.vertices, hue(t),
              format_number(s.v, "%.6g") + " rad/s, margin " + format_number(s.margin, "%.4g"));
  }
  d.clip_end();
  d.cross(p.x(0), p.y(0), 6, "red", 2);
  d.text(x0, y0 + size + 16,
         "Re from " + format_number(p.xmin, "%.3g") + " to " + format_number(p.xmax, "%.3g") + ", Im from " +
             format_number(p.ymin, "%.3g") + " to " + format_number(p.ymax, "%.3g"));
}

}  // namespace

std::string value_set_svg(const std::vector<robust::ValueSetSample>& samples, double critical_frequency,
                          const std::string& title) {
  const double H = 560;
  svg::Document d(1000, H, title, 15, 22);
  if (samples.empty()) return d.finish();
  double vmin = INFINITY, vmax = 0.0;
  std::vector<double> extent;
  std::vector<std::size_t> all;
  for (std::size_t k = 0; k < samples.size(); ++k) {
    vmin = std::min(vmin, samples[k].v);
    vmax = std::max(vmax, samples[k].v);
    double e = 0.0;
    for (const cplx& z : samples[k].hull.vertices) e = std::max(e, std::abs(z));
    extent.push_back(e);
    all.push_back(k);
  }
  // Overview window: the 90th percentile of the hulls' extents (a few hulls near the
  // nominal member's lightly damped poles are huge and would flatten the others).
  std::vector<double> sorted = extent;
  std::sort(sorted.begin(), sorted.end());
  const double R = 1.1 * std::max(1.5, sorted[static_cast<std::size_t>(0.9 * static_cast<double>(sorted.size() - 1))]);
  value_set_panel(d, 40, 60, 440, 1.0, R, samples, all, vmin, vmax, "value sets Gc(jv, Q) / Gc(jv, w0)");
  // Zoom: the hulls within 3 % of the critical frequency, window about the origin.
  std::vector<std::size_t> near;
  double closest = INFINITY;
  for (std::size_t k = 0; k < samples.size(); ++k)
    if (std::abs(samples[k].v / critical_frequency - 1.0) <= 0.03) {
      near.push_back(k);
      closest = std::min(closest, std::abs(samples[k].margin));
    }
  if (near.empty()) near = all;
  const double Rz = std::max(0.05, 4.0 * (std::isfinite(closest) ? closest : 0.25));
  value_set_panel(d, 520, 60, 440, 0.0, Rz, samples, near, vmin, vmax,
                  "zoom: origin near " + format_number(critical_frequency, "%.4g") + " rad/s");
  // Colour scale legend.
  for (int i = 0; i <= 10; ++i) d.line(40 + 40 * i, H - 35, 80 + 40 * i, H - 35, hue(i / 10.0), 10);
  d.text(40, H - 14, format_number(vmin, "%.3g") + " rad/s");
  d.text(480, H - 14, format_number(vmax, "%.3g") + " rad/s", 11, "end");
  d.text(520, H - 30, "red cross: the origin; zero exclusion (56) holds where it is outside every hull");
  return d.finish();
}

std::string anf_trace_svg(const estimation::Trace& t) {
  std::vector<LineSeries> series;
  const std::size_t n = t.estimates.empty() ? 0 : t.estimates.front().size();
  for (std::size_t i = 0; i < n; ++i) {
    LineSeries est{"estimate " + std::to_string(i + 1), t.time, {}, false};
    LineSeries truth{"true " + std::to_string(i + 1), t.time, {}, false};
    for (std::size_t k = 0; k < t.time.size(); ++k) {
      est.y.push_back(t.estimates[k][i]);
      truth.y.push_back(t.truth[k][i]);
    }
    series.push_back(std::move(est));
    series.push_back(std::move(truth));
  }
  PlotAxes ax;
  ax.title = "Frequency estimates, " + estimation::to_string(t.method) + (t.supervision ? " with" : " without") +
             " supervision, SNR " + format_number(t.snr_db) + " dB";
  ax.xlabel = "time (s)";
  ax.ylabel = "frequency (rad/s)";
  return svg_lines(ax, series);
}

std::string tradeoff_svg(const tuning::TradeoffResult& r, const std::string& unit) {
  LineSeries curve{"optimal omega_o", {}, {}, false};
  LineSeries feasible{"feasible point", {}, {}, true};
  LineSeries infeasible{"infeasible limit (on the floor)", {}, {}, true};
  double floor = INFINITY;
  for (const auto& p : r.points)
    if (p.feasible) {
      curve.x.push_back(p.limit);
      curve.y.push_back(p.design.omega_o);
      floor = std::min(floor, p.design.omega_o);
    }
  feasible.x = curve.x;
  feasible.y = curve.y;
  if (!std::isfinite(floor)) floor = 0.0;
  for (const auto& p : r.points)
    if (!p.feasible) {
      infeasible.x.push_back(p.limit);
      infeasible.y.push_back(floor);
    }
  PlotAxes ax;
  ax.title = "Optimal omega_o against spec." + r.goal;
  ax.xlabel = r.goal + (unit.empty() ? "" : " (" + unit + ")");
  ax.ylabel = "omega_o (rad/s)";
  std::vector<LineSeries> series{curve, feasible};
  if (!infeasible.x.empty()) series.push_back(infeasible);
  return svg_lines(ax, series);
}

Files anf_trace_plots(const estimation::CampaignResult& result) {
  Files f;
  for (const auto& t : result.traces) f["anf_trace_" + estimation::to_string(t.method) + ".svg"] = anf_trace_svg(t);
  return f;
}

Files dob_time_response_plots(const dob::TimeResponse& result, double start, double reference) {
  auto plot = [&](double lo, double hi, const std::string& title) {
    std::vector<LineSeries> series;
    for (const auto& r : result.runs) {
      if (!r.stable) continue;
      LineSeries s{dob::to_string(r.method), {}, {}};
      for (std::size_t i = 0; i < r.t.size(); ++i)
        if (r.t[i] >= lo && r.t[i] <= hi) {
          s.x.push_back(r.t[i]);
          s.y.push_back(r.y[i]);
        }
      series.push_back(s);
    }
    if (!series.empty() && !series.front().x.empty())
      series.push_back({"reference", {series.front().x.front(), series.front().x.back()}, {reference, reference}});
    PlotAxes ax;
    ax.title = title;
    ax.xlabel = "time (s)";
    ax.ylabel = "theta_m (rad)";
    return svg_lines(ax, series);
  };
  Files f;
  const double end = result.runs.empty() || result.runs.front().t.empty() ? start : result.runs.front().t.back();
  f["dob_theta.svg"] = plot(0.0, end, "Position theta_m(t) (Fig. 4)");
  f["dob_theta_zoom.svg"] = plot(start - 0.05, start + 0.25, "Position theta_m(t) near the disturbance (Fig. 6)");
  return f;
}

}  // namespace rgeso::io
