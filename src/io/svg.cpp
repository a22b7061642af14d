#include "io/svg.h"

#include <algorithm>
#include <cmath>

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
  const double ys = tick_step(p.ymax - p.ymin);
  for (double v = std::ceil(p.ymin / ys) * ys; v <= p.ymax + 1e-9; v += ys) {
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
    const double xs = tick_step(p.xmax - p.xmin);
    for (double v = std::ceil(p.xmin / xs) * xs; v <= p.xmax + 1e-9; v += xs) xtick(v, tick_label(v));
  }
  const double lx = p.x0 - 45, ly = p.y0 + p.h / 2;
  o_ << "<text x='" << px(lx) << "' y='" << px(ly) << "' font-size='12' transform='rotate(-90 " << px(lx) << " "
     << px(ly) << ")' text-anchor='middle'>" << escape(ylabel) << "</text>\n";
  if (!xlabel.empty()) text(p.x0 + p.w / 2, p.y0 + p.h + 32, xlabel, 12, "middle");
}

void Document::polyline(const Panel& p, const std::vector<double>& x, const std::vector<double>& y,
                        const std::string& colour, double width) {
  o_ << "<polyline fill='none' stroke='" << colour << "' stroke-width='" << width << "' points='";
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!std::isfinite(y[i])) continue;
    o_ << px(p.x(x[i])) << "," << px(p.y(std::clamp(y[i], p.ymin, p.ymax))) << " ";
  }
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

}  // namespace svg

std::string svg_bode(const std::string& title, const std::vector<BodeSeries>& series, const std::vector<BodeLimit>& limits) {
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
      if (std::isfinite(m.back())) {
        mmin = std::min(mmin, m.back());
        mmax = std::max(mmax, m.back());
      }
      pmin = std::min(pmin, a);
      pmax = std::max(pmax, a);
    }
    mags.push_back(m);
    phases.push_back(ph);
  }
  for (const auto& l : limits) {
    mmin = std::min(mmin, l.db);
    mmax = std::max(mmax, l.db);
  }
  svg::nice_range(mmin, mmax);
  svg::nice_range(pmin, pmax);
  svg::Document d(760, 560, title);
  const svg::Panel pm{70, 40, 560, 220, xmin, xmax, mmin, mmax, true};
  const svg::Panel pp{70, 300, 560, 200, xmin, xmax, pmin, pmax, true};
  d.axes(pm, "magnitude (dB)", "");
  d.axes(pp, "phase (deg)", "frequency (rad/s)");
  for (std::size_t k = 0; k < series.size(); ++k) {
    const char* c = svg::series_colour(k);
    d.polyline(pm, series[k].w, mags[k], c);
    d.polyline(pp, series[k].w, phases[k], c);
    d.legend(645, 50, k, c, series[k].label);
  }
  for (const auto& l : limits) {
    const double x1 = pm.x(std::max(l.w_lo, xmin)), x2 = pm.x(std::min(l.w_hi, xmax)), y = pm.y(l.db);
    if (l.w_lo == l.w_hi) d.cross(x1, y, 4, "#000", 1.5);
    else d.line(x1, y, x2, y, "#000", 1.5, "5,3");
  }
  if (!limits.empty()) d.text(645, 60 + 18.0 * static_cast<double>(series.size()), "- - / x : spec limits");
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

}  // namespace rgeso::io
