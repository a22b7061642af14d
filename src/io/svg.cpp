#include "io/svg.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "algebra/errors.h"
#include "io/format.h"

namespace rgeso::io {

namespace svg {

namespace {

const char* kColours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b", "#17becf", "#7f7f7f"};

std::string tick_label(double v) {
  return format_number(v, std::abs(v) >= 1e4 || (std::abs(v) < 1e-2 && v != 0) ? "%.0e" : "%g");
}

// A tick step giving 4 to 10 ticks over span.
double tick_step(double span) {
  double step = std::pow(10.0, std::floor(std::log10(span / 4)));
  if (span / step > 10) step *= 2;
  if (span / step > 10) step *= 2.5;
  return step;
}

// The ticks of [lo, hi]: multiples of tick_step, at most kMaxTicks of them, each computed
// from its index (an increment below the spacing of the doubles near lo would not move,
// and an absolute tolerance would add ticks past a tiny hi: 1e-14 s long traces drew half
// a million).
constexpr int kMaxTicks = 12;
std::vector<double> ticks(double lo, double hi) {
  std::vector<double> v;
  const double span = hi - lo, step = tick_step(span);
  if (!(std::isfinite(span) && span > 0 && std::isfinite(step) && step > 0)) return v;
  const double first = std::ceil(lo / step);
  for (int i = 0; i < kMaxTicks; ++i) {
    const double t = (first + i) * step;
    if (t > hi + 1e-9 * span) break;
    if (v.empty() || t > v.back()) v.push_back(t);
  }
  return v;
}

}  // namespace

std::string escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '<') o += "&lt;";
    else if (c == '>') o += "&gt;";
    else if (c == '&') o += "&amp;";
    else if (c == '\'') o += "&#39;";
    else if (c == '"') o += "&quot;";
    else o += c;
  }
  return o;
}

std::string px(double x) { return format_number(x, "%.2f"); }

const char* series_colour(std::size_t k) { return kColours[k % 8]; }

void nice_range(double& lo, double& hi) {
  if (!(hi > lo)) {
    lo -= 1;
    hi += 1;
  }
  const double span = hi - lo;
  const double step = std::pow(10.0, std::floor(std::log10(span / 5)));
  lo = std::floor(lo / step) * step;
  hi = std::ceil(hi / step) * step;
}

double Panel::x(double data_x) const {
  const double t = logx ? (std::log10(data_x) - std::log10(xmin)) / (std::log10(xmax) - std::log10(xmin))
                        : (data_x - xmin) / (xmax - xmin);
  return x0 + t * w;
}

double Panel::y(double data_y) const { return y0 + h - (data_y - ymin) / (ymax - ymin) * h; }

Document::Document(double width, double height, const std::string& title, int title_size, double title_y) {
  o_ << "<svg xmlns='http://www.w3.org/2000/svg' width='" << width << "' height='" << height << "' viewBox='0 0 "
     << width << " " << height << "' font-family='sans-serif'>\n<rect width='100%' height='100%' fill='white'/>\n";
  text(width / 2, title_y, title, title_size, "middle");
}

std::string Document::finish() {
  o_ << "</svg>\n";
  return o_.str();
}

void Document::text(double x, double y, const std::string& s, int size, const char* anchor) {
  o_ << "<text x='" << px(x) << "' y='" << px(y) << "' font-size='" << size << "' text-anchor='" << anchor << "'>"
     << escape(s) << "</text>\n";
}

void Document::line(double x1, double y1, double x2, double y2, const std::string& stroke, double width,
                    const char* dash) {
  o_ << "<line x1='" << px(x1) << "' y1='" << px(y1) << "' x2='" << px(x2) << "' y2='" << px(y2) << "' stroke='"
     << stroke << "' stroke-width='" << width << "'";
  if (dash) o_ << " stroke-dasharray='" << dash << "'";
  o_ << "/>\n";
}

void Document::frame(const Panel& p, const char* fill) {
  o_ << "<rect x='" << px(p.x0) << "' y='" << px(p.y0) << "' width='" << px(p.w) << "' height='" << px(p.h)
     << "' fill='" << fill << "' stroke='#444'/>\n";
}

void Document::axes(const Panel& p, const std::string& ylabel, const std::string& xlabel) {
  frame(p);
  for (double v : ticks(p.ymin, p.ymax)) {
    line(p.x0, p.y(v), p.x0 + p.w, p.y(v), "#ddd");
    text(p.x0 - 6, p.y(v) + 4, tick_label(v), 11, "end");
  }
  auto xtick = [&](double v, const std::string& label) {
    line(p.x(v), p.y0, p.x(v), p.y0 + p.h, "#ddd");
    text(p.x(v), p.y0 + p.h + 14, label, 11, "middle");
  };
  if (p.logx) {
    for (int e = static_cast<int>(std::ceil(std::log10(p.xmin))); e <= static_cast<int>(std::floor(std::log10(p.xmax))); ++e)
      xtick(std::pow(10.0, e), "1e" + std::to_string(e));
  } else {
    for (double v : ticks(p.xmin, p.xmax)) xtick(v, tick_label(v));
  }
  const double lx = p.x0 - 45, ly = p.y0 + p.h / 2;
  o_ << "<text x='" << px(lx) << "' y='" << px(ly) << "' font-size='12' transform='rotate(-90 " << px(lx) << " "
     << px(ly) << ")' text-anchor='middle'>" << escape(ylabel) << "</text>\n";
  if (!xlabel.empty()) text(p.x0 + p.w / 2, p.y0 + p.h + 32, xlabel, 12, "middle");
}

void Document::polyline(const Panel& p, const std::vector<double>& x, const std::vector<double>& y,
                        const std::string& colour, double width) {
  std::vector<std::pair<double, double>> pts;  // pixels
  for (std::size_t i = 0; i < x.size(); ++i)
    if (std::isfinite(y[i])) pts.push_back({p.x(x[i]), p.y(std::clamp(y[i], p.ymin, p.ymax))});
  if (pts.size() > kMaxPolylinePoints) pts = thin_polyline(pts);
  o_ << "<polyline fill='none' stroke='" << colour << "' stroke-width='" << width << "' points='";
  for (const auto& [px_x, px_y] : pts) o_ << px(px_x) << "," << px(px_y) << " ";
  o_ << "'/>\n";
}

std::vector<std::pair<double, double>> thin_polyline(const std::vector<std::pair<double, double>>& pixels) {
  if (pixels.size() <= kMaxPolylinePoints) return pixels;
  // Of each run of consecutive points in one pixel column: the first, the lowest, the
  // highest and the last, in their order (the drawn shape at pixel resolution).
  std::vector<std::pair<double, double>> out;
  for (std::size_t i = 0; i < pixels.size();) {
    const double column = std::floor(pixels[i].first);
    std::size_t j = i, lo = i, hi = i;
    while (j + 1 < pixels.size() && std::floor(pixels[j + 1].first) == column) {
      ++j;
      if (pixels[j].second < pixels[lo].second) lo = j;
      if (pixels[j].second > pixels[hi].second) hi = j;
    }
    std::size_t keep[4] = {i, std::min(lo, hi), std::max(lo, hi), j};
    for (std::size_t k = 0; k < 4; ++k)
      if (k == 0 || keep[k] != keep[k - 1]) out.push_back(pixels[keep[k]]);
    i = j + 1;
  }
  if (out.size() <= kMaxPolylinePoints) return out;
  // Still too many (a curve that does not advance along x): every d-th point and the
  // last; the multiples of d in [0, n - 1] are at most kMaxPolylinePoints - 1.
  const std::size_t n = out.size(), d = (n - 1 + kMaxPolylinePoints - 3) / (kMaxPolylinePoints - 2);
  std::vector<std::pair<double, double>> every;
  for (std::size_t k = 0; k < n; k += d) every.push_back(out[k]);
  if ((n - 1) % d != 0) every.push_back(out.back());
  return every;
}

void Document::path(const Panel& p, const std::vector<cplx>& z, const std::string& stroke, double width,
                    const char* dash, const std::string& fill, double opacity) {
  auto clamp_px = [](double v, double lo, double span) { return std::clamp(v, lo - 1e6, lo + span + 1e6); };
  o_ << "<path fill='" << fill << "' stroke='" << stroke << "' stroke-width='" << width << "'";
  if (dash) o_ << " stroke-dasharray='" << dash << "'";
  if (opacity < 1.0) o_ << " opacity='" << opacity << "'";
  o_ << " d='";
  bool first = true;
  for (const cplx& v : z) {
    if (!std::isfinite(v.real()) || !std::isfinite(v.imag())) continue;
    o_ << (first ? "M" : " L") << px(clamp_px(p.x(v.real()), p.x0, p.w)) << "," << px(clamp_px(p.y(v.imag()), p.y0, p.h));
    first = false;
  }
  if (fill != "none") o_ << " Z";
  o_ << "'/>\n";
}

void Document::polygon(const Panel& p, const std::vector<cplx>& z, const std::string& colour, const std::string& tooltip) {
  o_ << "<polygon fill='none' stroke-width='1' stroke='" << colour << "' points='";
  for (const cplx& v : z) o_ << px(p.x(v.real())) << "," << px(p.y(v.imag())) << " ";
  o_ << "'>";
  if (!tooltip.empty()) o_ << "<title>" << escape(tooltip) << "</title>";
  o_ << "</polygon>\n";
}

void Document::dot(const Panel& p, double x, double y, const std::string& colour, double r) {
  o_ << "<circle cx='" << px(p.x(x)) << "' cy='" << px(p.y(y)) << "' r='" << r << "' fill='" << colour << "'/>\n";
}

void Document::cross(double x, double y, double half, const std::string& colour, double width) {
  o_ << "<path d='M" << px(x - half) << "," << px(y - half) << " L" << px(x + half) << "," << px(y + half) << " M"
     << px(x - half) << "," << px(y + half) << " L" << px(x + half) << "," << px(y - half) << "' stroke='" << colour
     << "' stroke-width='" << width << "'/>\n";
}

void Document::clip_begin(const Panel& p) {
  ++clips_;
  o_ << "<clipPath id='c" << clips_ << "'><rect x='" << px(p.x0) << "' y='" << px(p.y0) << "' width='" << px(p.w)
     << "' height='" << px(p.h) << "'/></clipPath>\n<g clip-path='url(#c" << clips_ << ")'>\n";
}

void Document::clip_end() { o_ << "</g>\n"; }

void Document::legend(double x, double y0, std::size_t k, const std::string& colour, const std::string& label) {
  const double y = y0 + 18.0 * static_cast<double>(k);
  line(x, y, x + 20, y, colour, 2);
  text(x + 25, y + 4, label, 11);
}

void Document::group_begin(const std::string& cls, const std::vector<std::pair<std::string, std::string>>& data) {
  o_ << "<g class='" << escape(cls) << "'";
  for (const auto& [key, value] : data) o_ << " data-" << escape(key) << "='" << escape(value) << "'";
  o_ << ">\n";
}

void Document::group_end() { o_ << "</g>\n"; }

}  // namespace svg

namespace {

// v at x by linear interpolation in log w between the samples around x (w increasing).
double interpolate_log(const std::vector<double>& w, const std::vector<double>& v, double x) {
  const auto it = std::lower_bound(w.begin(), w.end(), x);
  if (it == w.begin()) return v.front();
  if (it == w.end()) return v.back();
  const std::size_t i = static_cast<std::size_t>(it - w.begin());
  if (w[i] == x || w[i] == w[i - 1]) return v[i];
  const double t = (std::log(x) - std::log(w[i - 1])) / (std::log(w[i]) - std::log(w[i - 1]));
  return v[i - 1] + t * (v[i] - v[i - 1]);
}

}  // namespace

std::string svg_bode(const std::string& title, const std::vector<BodeSeries>& series, const std::vector<BodeLimit>& limits,
                     const BodeMargins& margins, const std::vector<BodeLine>& lines) {
  double xmin = INFINITY, xmax = 0, mmin = INFINITY, mmax = -INFINITY, pmin = INFINITY, pmax = -INFINITY;
  std::vector<std::vector<double>> mags, phases;
  for (const auto& s : series) {
    std::vector<double> m, ph;
    double prev = 0.0;
    for (std::size_t i = 0; i < s.w.size(); ++i) {
      m.push_back(20 * std::log10(std::abs(s.g[i])));
      double a = std::arg(s.g[i]) * 180.0 / M_PI;
      if (i > 0) {  // unwrap
        while (a - prev > 180) a -= 360;
        while (a - prev < -180) a += 360;
      }
      prev = a;
      ph.push_back(a);
      xmin = std::min(xmin, s.w[i]);
      xmax = std::max(xmax, s.w[i]);
      pmin = std::min(pmin, a);
      pmax = std::max(pmax, a);
    }
    mags.push_back(m);
    phases.push_back(ph);
  }
  // Exact zeros go to a floor below the curves without any: those keep their scale, and
  // the series with zeros are drawn down to the floor.
  std::vector<std::vector<bool>> zero(series.size());
  std::vector<bool> has_zero(series.size(), false);
  for (std::size_t k = 0; k < series.size(); ++k) {
    double peak = -INFINITY;
    for (double x : mags[k])
      if (std::isfinite(x)) peak = std::max(peak, x);
    for (double x : mags[k]) {
      const bool z = x == -INFINITY || (std::isfinite(x) && x < peak - kExactZeroBelowPeakDb);
      zero[k].push_back(z);
      if (z) has_zero[k] = true;
    }
  }
  const bool any_zero = std::find(has_zero.begin(), has_zero.end(), true) != has_zero.end();
  const bool every_zero = std::find(has_zero.begin(), has_zero.end(), false) == has_zero.end();
  double lowest = INFINITY;
  for (std::size_t k = 0; k < series.size(); ++k)
    for (std::size_t i = 0; i < mags[k].size(); ++i)
      if (std::isfinite(mags[k][i]) && !zero[k][i] && (every_zero || !has_zero[k])) lowest = std::min(lowest, mags[k][i]);
  const double floor_db = (std::isfinite(lowest) ? lowest : 0.0) - kZeroFloorGapDb;
  for (std::size_t k = 0; k < series.size(); ++k)
    for (std::size_t i = 0; i < mags[k].size(); ++i) {
      double& x = mags[k][i];
      if (any_zero && (zero[k][i] || x < floor_db)) x = floor_db;
      if (std::isfinite(x)) {
        mmin = std::min(mmin, x);
        mmax = std::max(mmax, x);
      }
    }
  for (const auto& l : limits) {
    mmin = std::min(mmin, l.db);
    mmax = std::max(mmax, l.db);
  }
  // The margins' reference lines and segments lie in the windows.
  struct GainMark {
    double w, pm, phase, reference;
  };
  std::vector<GainMark> gain_marks;
  std::vector<std::pair<double, double>> phase_marks;  // (w, GM)
  if (!margins.empty() && !series.empty() && !series[0].w.empty()) {
    mmin = std::min(mmin, 0.0);
    mmax = std::max(mmax, 0.0);
    for (const auto& c : margins.gain_crossings) {
      if (!(c.frequency >= xmin && c.frequency <= xmax)) continue;
      const double phi = interpolate_log(series[0].w, phases[0], c.frequency);
      const double ref = -180.0 + 360.0 * std::round((phi - c.margin + 180.0) / 360.0);
      gain_marks.push_back({c.frequency, c.margin, phi, ref});
      pmin = std::min(pmin, ref);
      pmax = std::max(pmax, ref);
    }
    for (const auto& c : margins.phase_crossings) {
      if (!(c.frequency >= xmin && c.frequency <= xmax)) continue;
      phase_marks.push_back({c.frequency, c.margin});
      mmin = std::min(mmin, -c.margin);
      mmax = std::max(mmax, -c.margin);
    }
  }
  svg::nice_range(mmin, mmax);
  svg::nice_range(pmin, pmax);
  svg::Document d(760, 560, title);
  const svg::Panel pm{70, 40, 560, 220, xmin, xmax, mmin, mmax, true};
  const svg::Panel pp{70, 300, 560, 200, xmin, xmax, pmin, pmax, true};
  d.axes(pm, "magnitude (dB)", "");
  d.axes(pp, "phase (deg)", "frequency (rad/s)");
  if (!margins.empty()) {
    d.group_begin("margin-reference");
    d.line(pm.x0, pm.y(0.0), pm.x0 + pm.w, pm.y(0.0), "#555", 1);
    const double k0 = std::ceil((pmin + 180.0) / 360.0), k1 = std::floor((pmax + 180.0) / 360.0);
    for (double k = k0; k <= k1 && k - k0 < 12; ++k)
      d.line(pp.x0, pp.y(-180.0 + 360.0 * k), pp.x0 + pp.w, pp.y(-180.0 + 360.0 * k), "#555", 1);
    d.group_end();
  }
  for (std::size_t k = 0; k < series.size(); ++k) {
    const char* c = svg::series_colour(k);
    d.polyline(pm, series[k].w, mags[k], c, series[k].width);
    d.polyline(pp, series[k].w, phases[k], c, series[k].width);
    d.legend(645, 50, k, c, series[k].label);
  }
  for (const auto& l : limits) {
    const double x1 = pm.x(std::max(l.w_lo, xmin)), x2 = pm.x(std::min(l.w_hi, xmax)), y = pm.y(l.db);
    if (l.w_lo == l.w_hi) d.cross(x1, y, 4, "#000", 1.5);
    else d.line(x1, y, x2, y, "#000", 1.5, "5,3");
  }
  double note_y = 60 + 18.0 * static_cast<double>(series.size());
  if (!limits.empty()) {
    d.text(645, note_y, "- - / x : spec limits");
    note_y += 18;
  }
  if (any_zero) {
    d.group_begin("zero-floor", {{"floor-db", format_value(floor_db)}});
    d.line(pm.x0, pm.y(floor_db), pm.x0 + pm.w, pm.y(floor_db), "#999", 1, "1,3");
    d.text(645, note_y, "exact zeros: curves cut", 11);
    d.text(645, note_y + 14, "at " + format_number(floor_db, "%.4g") + " dB (dotted)", 11);
    d.group_end();
  }
  // The marks of `margin`: dashed verticals at the crossings, the margins as segments.
  auto vertical = [&](double x) {
    d.line(x, pm.y0, x, pm.y0 + pm.h, "#333", 1, "4,3");
    d.line(x, pp.y0, x, pp.y0 + pp.h, "#333", 1, "4,3");
  };
  auto label = [&](double x, double y, const std::string& text) {
    const bool right = x > pm.x0 + pm.w / 2;
    d.text(right ? x - 4 : x + 4, y, text, 10, right ? "end" : "start");
  };
  for (const BodeLine& l : lines) {
    if (!(l.frequency >= xmin && l.frequency <= xmax)) continue;
    const double x = pm.x(l.frequency);
    d.group_begin("frequency-line", {{"frequency", format_value(l.frequency)}, {"label", l.label}});
    d.line(x, pm.y0, x, pm.y0 + pm.h, "#7f7f7f", 1.5, "8,3,2,3");
    d.line(x, pp.y0, x, pp.y0 + pp.h, "#7f7f7f", 1.5, "8,3,2,3");
    d.text(x - 4, pp.y0 + pp.h - 6, l.label, 10, "end");
    d.group_end();
  }
  for (std::size_t k = 0; k < gain_marks.size(); ++k) {
    const GainMark& g = gain_marks[k];
    const double x = pp.x(g.w);
    d.group_begin("gain-crossing", {{"frequency", format_value(g.w)}, {"margin", format_value(g.pm)}});
    vertical(x);
    d.line(x, pp.y(g.reference), x, pp.y(g.phase), "#000", 2.5);
    label(x, pp.y0 + 12 + 12.0 * static_cast<double>(k),
          "PM = " + format_number(g.pm, "%.4g") + " deg (at " + format_number(g.w, "%.4g") + " rad/s)");
    d.group_end();
  }
  for (std::size_t k = 0; k < phase_marks.size(); ++k) {
    const auto& [w, gm] = phase_marks[k];
    const double x = pm.x(w);
    d.group_begin("phase-crossing", {{"frequency", format_value(w)}, {"margin", format_value(gm)}});
    vertical(x);
    d.line(x, pm.y(0.0), x, pm.y(-gm), "#000", 2.5);
    label(x, pm.y0 + 12 + 12.0 * static_cast<double>(k),
          "GM = " + format_number(gm, "%.4g") + " dB (at " + format_number(w, "%.4g") + " rad/s)");
    d.group_end();
  }
  return d.finish();
}

std::string svg_lines(const PlotAxes& ax, const std::vector<LineSeries>& series) {
  double xmin = INFINITY, xmax = -INFINITY, ymin = INFINITY, ymax = -INFINITY;
  for (const auto& s : series)
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      xmin = std::min(xmin, s.x[i]);
      xmax = std::max(xmax, s.x[i]);
      ymin = std::min(ymin, s.y[i]);
      ymax = std::max(ymax, s.y[i]);
    }
  if (!std::isfinite(xmin)) {
    xmin = 0;
    xmax = 1;
    ymin = 0;
    ymax = 1;
  }
  if (!ax.logx) svg::nice_range(xmin, xmax);
  svg::nice_range(ymin, ymax);
  double pw = 560, ph = 380;
  if (ax.equal_aspect) {
    const double span = std::max(xmax - xmin, ymax - ymin);
    const double cx = 0.5 * (xmin + xmax), cy = 0.5 * (ymin + ymax);
    xmin = cx - span / 2;
    xmax = cx + span / 2;
    ymin = cy - span / 2;
    ymax = cy + span / 2;
    pw = ph = 400;
  }
  svg::Document d(760, 480, ax.title);
  const svg::Panel p{70, 40, pw, ph, xmin, xmax, ymin, ymax, ax.logx};
  d.axes(p, ax.ylabel, ax.xlabel);
  for (std::size_t k = 0; k < series.size(); ++k) {
    const char* c = svg::series_colour(k);
    if (series[k].points) {
      for (std::size_t i = 0; i < series[k].x.size(); ++i) d.dot(p, series[k].x[i], series[k].y[i], c);
    } else {
      d.polyline(p, series[k].x, series[k].y, c, 1.2);
    }
    d.legend(p.x0 + p.w + 15, 50, k, c, series[k].label);
  }
  return d.finish();
}

std::string svg_stacked_lines(const std::string& title, const std::string& xlabel,
                              const std::vector<LinePanel>& panels) {
  double xmin = INFINITY, xmax = -INFINITY;
  for (const LinePanel& p : panels)
    for (const auto& s : p.series)
      for (double x : s.x)
        if (std::isfinite(x)) {
          xmin = std::min(xmin, x);
          xmax = std::max(xmax, x);
        }
  if (!std::isfinite(xmin)) {
    xmin = 0;
    xmax = 1;
  }
  svg::nice_range(xmin, xmax);
  const double ph = 200, gap = 50, top = 40;
  const double height = top + static_cast<double>(panels.size()) * (ph + gap) + 20;
  svg::Document d(760, height, title);
  std::vector<std::string> labels;  // colour by series label, the same in every panel
  auto colour_of = [&](const std::string& label) {
    auto it = std::find(labels.begin(), labels.end(), label);
    if (it == labels.end()) {
      labels.push_back(label);
      it = labels.end() - 1;
    }
    return static_cast<std::size_t>(it - labels.begin());
  };
  for (std::size_t k = 0; k < panels.size(); ++k) {
    const LinePanel& lp = panels[k];
    double ymin = INFINITY, ymax = -INFINITY;
    for (const auto& s : lp.series)
      for (std::size_t i = 0; i < s.y.size() && i < s.x.size(); ++i)
        if (std::isfinite(s.y[i]) && std::isfinite(s.x[i])) {
          ymin = std::min(ymin, s.y[i]);
          ymax = std::max(ymax, s.y[i]);
        }
    if (!std::isfinite(ymin)) {
      ymin = 0;
      ymax = 1;
    }
    svg::nice_range(ymin, ymax);
    const svg::Panel p{70, top + static_cast<double>(k) * (ph + gap), 560, ph, xmin, xmax, ymin, ymax, false};
    d.group_begin("line-panel", {{"label", lp.label}, {"series", std::to_string(lp.series.size())}});
    d.axes(p, lp.ylabel, k + 1 == panels.size() ? xlabel : "");
    d.text(p.x0 + 8, p.y0 + 14, lp.label, 11);
    for (const auto& s : lp.series) {
      const char* c = svg::series_colour(colour_of(s.label));
      if (s.points) {
        for (std::size_t i = 0; i < s.x.size(); ++i) d.dot(p, s.x[i], s.y[i], c);
      } else {
        d.polyline(p, s.x, s.y, c, 1.2);
      }
    }
    d.group_end();
  }
  for (std::size_t k = 0; k < labels.size(); ++k) d.legend(70 + 560 + 15, 50, k, svg::series_colour(k), labels[k]);
  return d.finish();
}

cplx nyquist_compress(cplx z) {
  const double r = std::abs(z), R0 = kNyquistLinearRadius;
  if (!std::isfinite(r)) return {NAN, NAN};
  if (r <= R0) return z;
  return z * ((R0 + kNyquistDecadeWidth * std::log10(r / R0)) / r);
}

DiskExclusion disk_exclusion(double a) {
  DiskExclusion e;
  if (!(a > 0.0) || !std::isfinite(a)) return e;
  if (std::abs(a - 2.0) <= 2e-12) {
    e.kind = DiskExclusion::Kind::half_plane;
    e.centre = -HUGE_VAL;
    e.radius = HUGE_VAL;
    return e;
  }
  const double a2 = a * a;
  e.kind = a < 2.0 ? DiskExclusion::Kind::disk : DiskExclusion::Kind::outside;
  e.centre = (a2 + 4.0) / (a2 - 4.0);
  e.radius = 4.0 * a / std::abs(4.0 - a2);
  return e;
}

const char* to_string(DiskExclusion::Kind k) {
  switch (k) {
    case DiskExclusion::Kind::disk: return "disk";
    case DiskExclusion::Kind::half_plane: return "half-plane";
    case DiskExclusion::Kind::outside: return "outside";
    case DiskExclusion::Kind::none: break;
  }
  return "none";
}

namespace {

using PlaneMap = cplx (*)(cplx);
cplx identity_map(cplx z) { return z; }

std::vector<cplx> circle(cplx centre, double radius, PlaneMap f, int n = 240) {
  std::vector<cplx> z;
  for (int k = 0; k <= n; ++k) z.push_back(f(centre + std::polar(radius, 2.0 * M_PI * k / n)));
  return z;
}

std::vector<cplx> mapped(const std::vector<cplx>& z, PlaneMap f, bool mirror) {
  std::vector<cplx> out;
  out.reserve(z.size());
  for (const cplx& v : z) out.push_back(f(mirror ? std::conj(v) : v));
  return out;
}

// The colours of the Nyquist marks.
const char* const kCurve = "#1f77b4";
const char* const kMirror = "#9ecae1";
const char* const kModulus = "#2ca02c";
const char* const kDisk = "#ff7f0e";
const char* const kCritical = "#d62728";

std::string points_data(const std::vector<cplx>& z) {
  std::string s;
  for (const cplx& v : z) {
    if (!s.empty()) s += ' ';
    s += format_value(v.real()) + "," + format_value(v.imag());
  }
  return s;
}

std::string numbers_data(const std::vector<double>& w) {
  std::string s;
  for (double x : w) {
    if (!s.empty()) s += ' ';
    s += format_value(x);
  }
  return s;
}

struct NyquistPanel {
  const svg::Panel& p;
  PlaneMap f;
  bool marks;  // the data groups (left panel only)
};

void nyquist_disk(svg::Document& d, const NyquistPanel& np, const NyquistMarks& m) {
  const DiskExclusion e = disk_exclusion(m.disk_alpha);
  std::vector<std::pair<std::string, std::string>> data{{"alpha", format_value(m.disk_alpha)},
                                                        {"kind", to_string(e.kind)},
                                                        {"frequency", format_value(m.disk_frequency)}};
  if (e.kind == DiskExclusion::Kind::disk || e.kind == DiskExclusion::Kind::outside) {
    data.emplace_back("centre-re", format_value(e.centre));
    data.emplace_back("centre-im", "0");
    data.emplace_back("radius", format_value(e.radius));
  }
  if (np.marks) d.group_begin("disk-margin", data);
  const svg::Panel& p = np.p;
  if (e.kind == DiskExclusion::Kind::disk) {
    d.path(p, circle({e.centre, 0.0}, e.radius, np.f), kDisk, 1.0, nullptr, kDisk, 0.18);
  } else if (e.kind == DiskExclusion::Kind::outside) {
    d.path(p, circle({e.centre, 0.0}, e.radius, np.f), kDisk, 1.5);
  } else if (e.kind == DiskExclusion::Kind::half_plane && p.xmin < 0.0) {
    // Re L < 0 maps to Re < 0 under the radial compression too.
    const double x1 = std::min(0.0, p.xmax);
    d.path(p, {{p.xmin, p.ymin}, {x1, p.ymin}, {x1, p.ymax}, {p.xmin, p.ymax}}, kDisk, 1.0, nullptr, kDisk, 0.18);
  }
  if (np.marks) d.group_end();
}

// The far field's scale on the compressed panel: the boundary |L| = R0 and a dotted
// circle at every decade beyond it within the window, labelled with its |L|.
void nyquist_scale(svg::Document& d, const svg::Panel& p, double extent) {
  const double R0 = kNyquistLinearRadius;
  const double D = kNyquistDecadeWidth;
  d.group_begin("compression-boundary",
                {{"radius", format_value(R0)},
                 {"decade-width", format_value(D)},
                 {"mapping", "r -> r for r <= " + format_value(R0) + ", r -> " + format_value(R0) + " + " + format_value(D) +
                                 " log10(r / " + format_value(R0) + ") beyond, same angle"}});
  d.path(p, circle({0.0, 0.0}, R0, identity_map), "#555", 1.0, "6,4");
  d.group_end();
  const int decades = static_cast<int>(std::min(16.0, std::floor((extent - R0) / D)));
  for (int k = 1; k <= decades; ++k) {
    const double rho = R0 + D * k;
    d.path(p, circle({0.0, 0.0}, rho, identity_map), "#bbb", 1.0, "1,3");
    if (decades > 6 && k % 2 == 0) continue;  // every other label when they crowd
    d.text(p.x(rho * std::cos(M_PI / 4)) + 3, p.y(rho * std::sin(M_PI / 4)) - 3,
           "|L| = " + format_number(R0 * std::pow(10.0, k), "%g"), 9);
  }
}

void nyquist_panel(svg::Document& d, const NyquistPanel& np, const std::vector<double>& w, const std::vector<cplx>& L,
                   const NyquistMarks& m) {
  const svg::Panel& p = np.p;
  d.clip_begin(p);
  nyquist_disk(d, np, m);
  d.line(p.x0, p.y(0.0), p.x0 + p.w, p.y(0.0), "#bbb");
  d.line(p.x(0.0), p.y0, p.x(0.0), p.y0 + p.h, "#bbb");
  if (np.marks) d.group_begin("unit-circle", {{"radius", "1"}});
  d.path(p, circle({0.0, 0.0}, 1.0, np.f), "#888", 1.0, "3,3");
  if (np.marks) d.group_end();
  if (np.marks) d.group_begin("modulus-margin-circle", {{"centre-re", "-1"}, {"centre-im", "0"}, {"radius", format_value(m.modulus_margin)}});
  d.path(p, circle({-1.0, 0.0}, m.modulus_margin, np.f), kModulus, 1.5);
  if (np.marks) d.group_end();
  d.path(p, mapped(L, np.f, true), kMirror, 1.2, "5,3");
  if (np.marks) d.group_begin("nyquist-curve", {{"points", points_data(L)}, {"frequencies", numbers_data(w)}});
  d.path(p, mapped(L, np.f, false), kCurve, 1.6);
  if (np.marks) d.group_end();
  if (np.marks)
    d.group_begin("closest-point", {{"re", format_value(m.closest_point.real())},
                                    {"im", format_value(m.closest_point.imag())},
                                    {"frequency", format_value(m.closest_frequency)},
                                    {"distance", format_value(m.modulus_margin)}});
  d.path(p, {np.f({-1.0, 0.0}), np.f(m.closest_point)}, "#000", 1.0);
  d.dot(p, np.f(m.closest_point).real(), np.f(m.closest_point).imag(), "#000", 3.0);
  if (np.marks) d.group_end();
  d.clip_end();
  if (np.marks) d.group_begin("critical-point", {{"re", "-1"}, {"im", "0"}});
  d.cross(p.x(np.f({-1.0, 0.0}).real()), p.y(0.0), 5, kCritical, 2);
  if (np.marks) d.group_end();
}

// The square window [cx - h, cx + h] x [-h, h] holding every point of z.
svg::Panel square_window(double x0, double y0, double size, const std::vector<cplx>& z) {
  double xmin = -1.0, xmax = 0.0, ymax = 0.0;
  for (const cplx& v : z) {
    if (!std::isfinite(v.real()) || !std::isfinite(v.imag())) continue;
    xmin = std::min(xmin, v.real());
    xmax = std::max(xmax, v.real());
    ymax = std::max(ymax, std::abs(v.imag()));
  }
  const double h = 0.54 * std::max(xmax - xmin, 2.0 * ymax), cx = 0.5 * (xmin + xmax);
  return {x0, y0, size, size, cx - h, cx + h, -h, h, false};
}

}  // namespace

std::string svg_nyquist(const std::string& title, const std::vector<double>& w, const std::vector<cplx>& L,
                        const NyquistMarks& m) {
  if (w.size() != L.size()) throw InvalidArgument("nyquist", "needs one frequency per point");
  if (L.size() > kMaxNyquistPoints)
    throw InvalidArgument("nyquist", "holds at most " + std::to_string(kMaxNyquistPoints) + " points, got " +
                                         std::to_string(L.size()));
  const double R0 = kNyquistLinearRadius;
  std::vector<cplx> extent = mapped(L, nyquist_compress, false);
  for (const cplx& z : circle({0.0, 0.0}, R0, identity_map, 8)) extent.push_back(z);
  double far = R0;
  for (const cplx& z : extent)
    if (std::isfinite(std::abs(z))) far = std::max(far, std::abs(z));
  svg::Document d(1000, 660, title);
  const svg::Panel left = square_window(50, 60, 420, extent);
  const double rz = std::clamp(2.5 * m.modulus_margin, 0.25, 1.5);
  const svg::Panel right{550, 60, 420, 420, -1.0 - rz, -1.0 + rz, -rz, rz, false};
  d.frame(left);
  d.text(left.x0 + left.w / 2, left.y0 - 8, "L(jw): |L| <= " + format_value(R0) + " true scale, far field compressed", 12, "middle");
  nyquist_panel(d, {left, nyquist_compress, true}, w, L, m);
  d.clip_begin(left);
  nyquist_scale(d, left, far);
  d.clip_end();
  d.axes(right, "Im L", "Re L");
  d.text(right.x0 + right.w / 2, right.y0 - 8, "zoom about -1 (true scale)", 12, "middle");
  nyquist_panel(d, {right, identity_map, false}, w, L, m);
  const double ly = 540;
  d.legend(50, ly, 0, kCurve, "L(jw), w > 0");
  d.legend(50, ly, 1, kMirror, "w < 0 (mirror, dashed)");
  d.legend(50, ly, 2, kModulus, "modulus margin min|1 + L| = " + format_number(m.modulus_margin, "%.4g"));
  d.legend(50, ly, 3, kDisk, "disk margin alpha = " + format_number(m.disk_alpha, "%.4g") + ": shaded L excluded");
  d.legend(50, ly, 4, "#888", "unit circle; red x: -1; black dot: nearest to -1 at " + format_number(m.closest_frequency, "%.4g") + " rad/s");
  const std::string R = format_value(R0), D = format_value(kNyquistDecadeWidth);
  d.text(550, ly + 4, "Left panel: |L| <= " + R + " as it is; beyond, the radius " + R + " + " + D, 11);
  d.text(550, ly + 22, "log10(|L| / " + R + ") at the same angle: every decade adds " + D, 11);
  d.text(550, ly + 40, "(dashed circle: |L| = " + R + "; dotted: |L| = " + R + " 10^k, labelled).", 11);
  return d.finish();
}

}  // namespace rgeso::io
