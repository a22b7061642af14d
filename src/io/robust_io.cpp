#include "io/robust_io.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "algebra/errors.h"
#include "io/report.h"

namespace rgeso::io {

using robust::RobustResult;

namespace {

std::string fmt(const char* f, double x) {
  char b[64];
  std::snprintf(b, sizeof b, f, x);
  return b;
}

int integer_in(const json& j, const std::string& ptr, long long lo, long long hi) {
  const long long v = as_integer(j, ptr);
  if (v < lo || v > hi) throw ConfigError(ptr, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + std::to_string(v));
  return static_cast<int>(v);
}

double fraction_in(const json& j, const std::string& ptr, bool allow_zero) {
  const double v = as_number(j, ptr);
  if (!(v < 1.0) || (allow_zero ? !(v >= 0.0) : !(v > 0.0)))
    throw ConfigError(ptr, std::string("must be in ") + (allow_zero ? "[0, 1)" : "(0, 1)") + ", got " + j.dump());
  return v;
}

std::uint64_t seed_of(const json& j, const std::string& ptr) {
  const long long v = as_integer(j, ptr);
  if (v < 0) throw ConfigError(ptr, "must be non-negative, got " + j.dump());
  return static_cast<std::uint64_t>(v);
}

std::vector<double> sweep_values(double from, double to, double step) {
  std::vector<double> v;
  for (int k = 0;; ++k) {
    const double f = from + k * step;
    if (f > to * (1 + 1e-12) + 1e-15) break;
    v.push_back(std::min(f, to));
    if (v.size() > 1000) break;
  }
  return v;
}

json cplx_list(const std::vector<cplx>& z) {
  json a = json::array();
  for (const cplx& p : z) a.push_back(json::array({p.real(), p.imag()}));
  return a;
}

}  // namespace

RobustSettings parse_robust_settings(const json& j) {
  RobustSettings s;
  if (j.is_null()) return s;
  if (!j.is_object()) throw ConfigError("/robust", "must be an object");
  ObjectReader r(j, "/robust");
  auto& o = s.options;
  if (const json* v = r.optional("variation")) s.variation = fraction_in(*v, r.pointer("variation"), true);
  if (const json* v = r.optional("sweep")) {
    ObjectReader w(*v, r.pointer("sweep"));
    const double from = fraction_in(w.required("from"), w.pointer("from"), true);
    const double to = fraction_in(w.required("to"), w.pointer("to"), true);
    const double step = as_positive(w.required("step"), w.pointer("step"));
    w.finish();
    if (to < from) throw ConfigError(w.pointer("to"), "must be at least from");
    if ((to - from) / step > 1000) throw ConfigError(w.pointer("step"), "gives more than 1000 sweep points");
    s.sweep = sweep_values(from, to, step);
  }
  if (const json* v = r.optional("certified_variation")) o.certify_variation = as_bool(*v, r.pointer("certified_variation"));
  if (const json* v = r.optional("variation_resolution")) {
    o.variation_resolution = as_positive(*v, r.pointer("variation_resolution"));
    if (o.variation_resolution > 0.5) throw ConfigError(r.pointer("variation_resolution"), "must be at most 0.5");
  }
  if (const json* v = r.optional("variation_max")) o.variation_max = fraction_in(*v, r.pointer("variation_max"), false);
  if (const json* v = r.optional("points_per_decade")) o.points_per_decade = integer_in(*v, r.pointer("points_per_decade"), 1, 10000);
  if (const json* v = r.optional("max_box_splits")) o.max_box_splits = integer_in(*v, r.pointer("max_box_splits"), 0, 100000000);
  if (const json* v = r.optional("max_tests")) o.max_tests = integer_in(*v, r.pointer("max_tests"), 1, 1000000000);
  if (const json* v = r.optional("max_box_depth")) o.max_box_depth = integer_in(*v, r.pointer("max_box_depth"), 0, 60);
  if (const json* v = r.optional("random_members")) o.random_members = integer_in(*v, r.pointer("random_members"), 0, 10000000);
  if (const json* v = r.optional("seed")) o.seed = seed_of(*v, r.pointer("seed"));
  if (const json* v = r.optional("error_safety")) {
    o.error_safety = as_number(*v, r.pointer("error_safety"));
    if (!(o.error_safety >= 1.0)) throw ConfigError(r.pointer("error_safety"), "must be at least 1");
  }
  if (const json* v = r.optional("plant_perturbation")) {
    ObjectReader p(*v, r.pointer("plant_perturbation"));
    robust::PlantPerturbationOptions mc;
    if (const json* x = p.optional("fraction")) mc.fraction = fraction_in(*x, p.pointer("fraction"), true);
    if (const json* x = p.optional("samples")) mc.samples = integer_in(*x, p.pointer("samples"), 0, 10000000);
    if (const json* x = p.optional("seed")) mc.seed = seed_of(*x, p.pointer("seed"));
    if (const json* x = p.optional("corners")) mc.corners = as_bool(*x, p.pointer("corners"));
    p.finish();
    s.perturbation = mc;
  }
  if (const json* v = r.optional("delay")) s.delay = as_bool(*v, r.pointer("delay"));
  if (const json* v = r.optional("delay_pade_order")) s.delay_options.pade_order = integer_in(*v, r.pointer("delay_pade_order"), 1, 20);
  r.finish();
  return s;
}

std::vector<double> parse_sweep(const std::string& text, const std::string& option) {
  const std::string rule = "expected F1:F2:STEP with 0 <= F1 <= F2 < 1 and STEP > 0, got '" + text + "'";
  std::vector<double> part;
  std::size_t start = 0;
  for (int i = 0; i < 3; ++i) {
    const std::size_t colon = text.find(':', start);
    if ((i < 2) != (colon != std::string::npos)) throw InvalidArgument(option, rule);
    const std::string tok = text.substr(start, i < 2 ? colon - start : std::string::npos);
    std::size_t used = 0;
    double x = 0.0;
    try {
      x = std::stod(tok, &used);
    } catch (const std::exception&) {
      throw InvalidArgument(option, rule);
    }
    if (used != tok.size() || !std::isfinite(x)) throw InvalidArgument(option, rule);
    part.push_back(x);
    start = colon + 1;
  }
  const double from = part[0], to = part[1], step = part[2];
  if (!(from >= 0.0 && to >= from && to < 1.0 && step > 0.0)) throw InvalidArgument(option, rule);
  if ((to - from) / step > 1000) throw InvalidArgument(option, "more than 1000 sweep points in '" + text + "'");
  return sweep_values(from, to, step);
}

json robust_json(const RobustResult& r) {
  json j;
  j["verdict"] = robust::to_string(r.verdict);
  j["reason"] = r.reason;
  j["variation"] = r.variation;
  j["certified_variation"] = r.certified_variation ? json(*r.certified_variation) : json(nullptr);
  j["certified_variation_probes"] = r.certified_variation_probes;
  j["min_margin"] = number_or_null(r.min_margin);
  j["critical_frequency"] = number_or_null(r.critical_frequency);
  j["tolerance"] = number_or_null(r.tolerance);
  j["min_angular_gap_rad"] = number_or_null(r.min_angular_gap);
  j["angular_gap_frequency"] = number_or_null(r.angular_gap_frequency);
  j["plain_hull_sufficient"] = r.plain_hull_sufficient;
  j["invariant_degree"] = r.invariant_degree;
  j["nominal_stable"] = r.nominal_stable;
  j["nominal_spectral_abscissa"] = number_or_null(r.nominal_spectral_abscissa);
  json ranges = json::array();
  for (const auto& d : r.ranges) ranges.push_back(json{{"frequency", d.frequency}, {"min", d.min}, {"max", d.max}});
  j["ranges"] = ranges;
  json gaps = json::array();
  for (std::size_t i = 0; i < r.coverage.gaps.size() && i < 20; ++i)
    gaps.push_back(json::array({number_or_null(r.coverage.gaps[i].first), number_or_null(r.coverage.gaps[i].second)}));
  j["coverage"] = json{{"certified", r.coverage.certified},
                       {"low_end", number_or_null(r.coverage.low_end)},
                       {"high_start", number_or_null(r.coverage.high_start)},
                       {"intervals", r.coverage.intervals},
                       {"tests", r.coverage.tests},
                       {"box_splits", r.coverage.box_splits},
                       {"max_depth", r.coverage.max_depth},
                       {"gap_count", r.coverage.gaps.size()},
                       {"gaps", gaps},
                       {"factor_intervals", r.coverage.factor_intervals},
                       {"joint_intervals", r.coverage.joint_intervals}};
  json uncovered = json::array();
  for (const auto& b : r.coverage.uncovered) {
    json causes = json::array();
    for (const auto c : b.causes) causes.push_back(robust::to_string(c));
    uncovered.push_back(json{{"from", number_or_null(b.from)}, {"to", number_or_null(b.to)}, {"causes", causes}});
  }
  j["uncovered"] = uncovered;
  if (r.worst_case)
    j["worst_case"] = json{{"omega", r.worst_case->omega}, {"frequency", number_or_null(r.worst_case->frequency)},
                           {"spectral_abscissa", number_or_null(r.worst_case->spectral_abscissa)}, {"source", r.worst_case->source}};
  else
    j["worst_case"] = nullptr;
  j["members_checked"] = r.members_checked;
  if (r.counter_example) {
    const auto& c = *r.counter_example;
    j["counter_example"] = json{{"omega", c.omega}, {"source", c.source}, {"spectral_abscissa", c.spectral_abscissa},
                                {"poles", cplx_list(c.poles)}};
  } else {
    j["counter_example"] = nullptr;
  }
  j["seconds"] = r.seconds;
  return j;
}

json plant_perturbation_json(const robust::PlantPerturbationResult& r) {
  json j{{"fraction", r.fraction},   {"samples", r.samples},     {"corners", r.corners},
         {"seed", r.seed},           {"stable", r.stable},       {"unstable", r.unstable},
         {"all_stable", r.all_stable()}, {"worst_spectral_abscissa", number_or_null(r.worst_spectral_abscissa)}};
  if (r.first_unstable)
    j["first_unstable"] = json{{"num", r.first_unstable->num}, {"den", r.first_unstable->den},
                               {"spectral_abscissa", r.first_unstable->spectral_abscissa}, {"order", "ascending"}};
  else
    j["first_unstable"] = nullptr;
  return j;
}

json delay_json(const robust::DelayResult& r) {
  json j;
  j["delay_margin_s"] = r.delay_margin_s ? json(*r.delay_margin_s) : json(nullptr);
  j["delay_tolerance_s"] = r.delay_tolerance_s ? json(*r.delay_tolerance_s) : json(nullptr);
  j["ratio"] = r.delay_margin_s && r.delay_tolerance_s && *r.delay_margin_s > 0 ? json(*r.delay_tolerance_s / *r.delay_margin_s)
                                                                                : json(nullptr);
  j["stable_below_margin"] = r.stable_below;
  j["unstable_above_margin"] = r.unstable_above;
  j["pade_order"] = r.pade_order;
  return j;
}

std::vector<double> value_set_plot_frequencies(const RobustResult& r, int count) {
  double lo = std::max(1.0, r.coverage.low_end), hi = std::min(1e5, r.coverage.high_start);
  if (!(hi > lo)) {
    lo = 1.0;
    hi = 1e4;
  }
  std::vector<double> v;
  for (int i = 0; i < count; ++i) v.push_back(lo * std::pow(hi / lo, static_cast<double>(i) / std::max(1, count - 1)));
  if (r.critical_frequency > 0 && std::isfinite(r.critical_frequency))
    for (int i = -10; i <= 10; ++i) v.push_back(r.critical_frequency * (1.0 + 0.003 * i));
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  return v;
}

std::string value_set_csv(const std::vector<robust::ValueSetSample>& samples) {
  std::ostringstream o;
  o.precision(10);
  o << "frequency,kind,index,re,im,margin,tolerance\n";
  for (const auto& s : samples) {
    for (std::size_t i = 0; i < s.hull.vertices.size(); ++i)
      o << s.v << ",hull," << i << "," << s.hull.vertices[i].real() << "," << s.hull.vertices[i].imag() << "," << s.margin
        << "," << s.tolerance << "\n";
    for (std::size_t i = 0; i < s.values.size(); ++i)
      o << s.v << ",vertex," << i << "," << s.values[i].real() << "," << s.values[i].imag() << "," << s.margin << ","
        << s.tolerance << "\n";
  }
  return o.str();
}

namespace {

// One square panel of the complex plane: [cx - R, cx + R] x [cy - R, cy + R].
struct Plane {
  double px, py, size;  // pixel box
  double cx, cy, R;
  double X(double x) const { return px + (x - (cx - R)) / (2 * R) * size; }
  double Y(double y) const { return py + size - (y - (cy - R)) / (2 * R) * size; }
};

std::string colour(double t) {  // t in [0, 1]: blue -> red through the hue circle
  const double h = 240.0 * (1.0 - std::clamp(t, 0.0, 1.0));
  return "hsl(" + fmt("%.0f", h) + ",80%,45%)";
}

void panel(std::ostringstream& o, const Plane& p, const std::vector<robust::ValueSetSample>& samples,
           const std::vector<std::size_t>& which, double vmin, double vmax, const std::string& title, int id) {
  o << "<g>\n<rect x='" << p.px << "' y='" << p.py << "' width='" << p.size << "' height='" << p.size
    << "' fill='white' stroke='#444'/>\n";
  o << "<clipPath id='c" << id << "'><rect x='" << p.px << "' y='" << p.py << "' width='" << p.size << "' height='" << p.size
    << "'/></clipPath>\n";
  o << "<text x='" << p.px + p.size / 2 << "' y='" << p.py - 8 << "' text-anchor='middle' font-size='13'>" << title << "</text>\n";
  // Axes through the origin and tick labels at the panel edges.
  o << "<g clip-path='url(#c" << id << ")'>\n";
  o << "<line x1='" << p.px << "' y1='" << p.Y(0) << "' x2='" << p.px + p.size << "' y2='" << p.Y(0) << "' stroke='#bbb'/>\n";
  o << "<line x1='" << p.X(0) << "' y1='" << p.py << "' x2='" << p.X(0) << "' y2='" << p.py + p.size << "' stroke='#bbb'/>\n";
  for (std::size_t k : which) {
    const auto& s = samples[k];
    if (s.hull.vertices.empty()) continue;
    const double t = vmax > vmin ? std::log(s.v / vmin) / std::log(vmax / vmin) : 0.5;
    o << "<polygon fill='none' stroke-width='1' stroke='" << colour(t) << "' points='";
    for (const cplx& z : s.hull.vertices) o << fmt("%.2f", p.X(z.real())) << "," << fmt("%.2f", p.Y(z.imag())) << " ";
    o << "'><title>" << fmt("%.6g", s.v) << " rad/s, margin " << fmt("%.4g", s.margin) << "</title></polygon>\n";
  }
  o << "</g>\n";
  // The origin: a red cross.
  const double x0 = p.X(0), y0 = p.Y(0);
  o << "<path d='M" << x0 - 6 << "," << y0 - 6 << " L" << x0 + 6 << "," << y0 + 6 << " M" << x0 - 6 << "," << y0 + 6 << " L"
    << x0 + 6 << "," << y0 - 6 << "' stroke='red' stroke-width='2'/>\n";
  o << "<text x='" << p.px << "' y='" << p.py + p.size + 16 << "' font-size='11'>Re from " << fmt("%.3g", p.cx - p.R) << " to "
    << fmt("%.3g", p.cx + p.R) << ", Im from " << fmt("%.3g", p.cy - p.R) << " to " << fmt("%.3g", p.cy + p.R) << "</text>\n";
  o << "</g>\n";
}

}  // namespace

std::string value_set_svg(const std::vector<robust::ValueSetSample>& samples, double critical_frequency,
                          const std::string& title) {
  std::ostringstream o;
  const double W = 1000, H = 560;
  o << "<svg xmlns='http://www.w3.org/2000/svg' width='" << W << "' height='" << H << "' viewBox='0 0 " << W << " " << H
    << "' font-family='sans-serif'>\n<rect width='100%' height='100%' fill='white'/>\n";
  o << "<text x='" << W / 2 << "' y='22' text-anchor='middle' font-size='15'>";
  for (char c : title) o << (c == '<' ? std::string("&lt;") : c == '&' ? std::string("&amp;") : std::string(1, c));
  o << "</text>\n";
  if (samples.empty()) {
    o << "</svg>\n";
    return o.str();
  }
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
  const double R = 1.1 * std::max(1.5, sorted[static_cast<std::size_t>(0.9 * (sorted.size() - 1))]);
  panel(o, Plane{40, 60, 440, 1.0, 0.0, R}, samples, all, vmin, vmax, "value sets Gc(jv, Q) / Gc(jv, w0)", 1);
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
  panel(o, Plane{520, 60, 440, 0.0, 0.0, Rz}, samples, near, vmin, vmax,
        "zoom: origin near " + fmt("%.4g", critical_frequency) + " rad/s", 2);
  // Colour scale legend.
  for (int i = 0; i <= 10; ++i) {
    const double t = i / 10.0;
    o << "<rect x='" << 40 + 40 * i << "' y='" << H - 40 << "' width='40' height='10' fill='" << colour(t) << "'/>\n";
  }
  o << "<text x='40' y='" << H - 14 << "' font-size='11'>" << fmt("%.3g", vmin) << " rad/s</text>\n";
  o << "<text x='480' y='" << H - 14 << "' font-size='11' text-anchor='end'>" << fmt("%.3g", vmax) << " rad/s</text>\n";
  o << "<text x='520' y='" << H - 30 << "' font-size='11'>red cross: the origin; zero exclusion (56) holds where it is outside every hull</text>\n";
  o << "</svg>\n";
  return o.str();
}

std::string robust_summary(const RobustResult& r, const std::vector<RobustResult>& sweep,
                           const std::optional<robust::PlantPerturbationResult>& mc,
                           const std::optional<robust::DelayResult>& delay) {
  std::ostringstream o;
  o << "robust: " << robust::to_string(r.verdict) << " at variation " << fmt("%.4g", r.variation) << " -- " << r.reason << "\n";
  o << "  plain hull: min margin " << fmt("%.4g", r.min_margin) << " at " << fmt("%.5g", r.critical_frequency)
    << " rad/s, min angular gap " << fmt("%.4f", r.min_angular_gap) << " rad at " << fmt("%.5g", r.angular_gap_frequency)
    << " rad/s\n";
  if (r.certified_variation) o << "  certified variation: " << fmt("%.4g", *r.certified_variation) << "\n";
  for (const auto& s : sweep)
    o << "  sweep " << fmt("%.4g", s.variation) << ": " << robust::to_string(s.verdict) << " (box splits "
      << s.coverage.box_splits << ")\n";
  if (mc)
    o << "  plant Monte Carlo +-" << fmt("%.3g", 100 * mc->fraction) << " %: " << mc->stable << " of "
      << mc->samples + mc->corners << " stable\n";
  if (delay && delay->delay_tolerance_s)
    o << "  delay tolerance " << fmt("%.4g", *delay->delay_tolerance_s * 1e3) << " ms (delay margin t_m "
      << (delay->delay_margin_s ? fmt("%.4g", *delay->delay_margin_s * 1e3) : std::string("n/a")) << " ms)\n";
  return o.str();
}

std::string robust_markdown(const RobustResult& r, const std::vector<RobustResult>& sweep,
                            const std::optional<robust::PlantPerturbationResult>& mc,
                            const std::optional<robust::DelayResult>& delay) {
  std::ostringstream o;
  o << "## Robust stability (value sets, Section 5.2)\n\n";
  o << "Verdict: **" << robust::to_string(r.verdict) << "**. " << r.reason << ".\n\n";
  o << "| quantity | value |\n|---|---|\n";
  o << "| variation | " << fmt("%.4g", r.variation) << " |\n";
  o << "| certified variation | " << (r.certified_variation ? fmt("%.4g", *r.certified_variation) : std::string("not computed")) << " |\n";
  o << "| plain-hull min margin | " << fmt("%.4g", r.min_margin) << " at " << fmt("%.5g", r.critical_frequency) << " rad/s |\n";
  o << "| min largest angular gap | " << fmt("%.4f", r.min_angular_gap) << " rad at " << fmt("%.5g", r.angular_gap_frequency) << " rad/s |\n";
  o << "| coverage | [0, " << fmt("%.4g", r.coverage.low_end) << "] constant term, [" << fmt("%.4g", r.coverage.high_start)
    << ", inf) leading terms, " << r.coverage.intervals << " certified intervals, " << r.coverage.box_splits << " box splits |\n";
  o << "| members checked | " << r.members_checked << " |\n";
  if (r.worst_case) {
    o << "| worst-case member (" << r.worst_case->source << ") | w = (";
    for (std::size_t i = 0; i < r.worst_case->omega.size(); ++i) o << (i ? ", " : "") << fmt("%.6g", r.worst_case->omega[i]);
    o << ") rad/s at " << fmt("%.6g", r.worst_case->frequency) << " rad/s, max Re p = " << fmt("%.4g", r.worst_case->spectral_abscissa)
      << " |\n";
  }
  for (const auto& b : r.coverage.uncovered) {
    o << "| uncovered band | [" << fmt("%.6g", b.from) << ", " << fmt("%.6g", b.to) << "] rad/s:";
    for (std::size_t i = 0; i < b.causes.size(); ++i) o << (i ? "," : "") << " " << robust::to_string(b.causes[i]);
    o << " |\n";
  }
  if (r.counter_example) {
    o << "| counter-example | w = (";
    for (std::size_t i = 0; i < r.counter_example->omega.size(); ++i) o << (i ? ", " : "") << fmt("%.6g", r.counter_example->omega[i]);
    o << ") rad/s, max Re p = " << fmt("%.4g", r.counter_example->spectral_abscissa) << " |\n";
  }
  if (!sweep.empty()) {
    o << "\n| F | verdict | min margin | critical frequency | box splits |\n|---|---|---|---|---|\n";
    for (const auto& s : sweep)
      o << "| " << fmt("%.4g", s.variation) << " | " << robust::to_string(s.verdict) << " | " << fmt("%.4g", s.min_margin) << " | "
        << fmt("%.5g", s.critical_frequency) << " | " << s.coverage.box_splits << " |\n";
  }
  if (mc)
    o << "\nPlant Monte Carlo (coefficients within +-" << fmt("%.3g", 100 * mc->fraction) << " %, seed " << mc->seed << "): "
      << mc->stable << " of " << mc->samples + mc->corners << " closed loops stable (" << mc->corners
      << " extreme corners included), worst max Re p = " << fmt("%.4g", mc->worst_spectral_abscissa) << ".\n";
  if (delay && delay->delay_tolerance_s)
    o << "\nInput delay: stable up to " << fmt("%.5g", *delay->delay_tolerance_s * 1e3) << " ms (Pade " << delay->pade_order
      << "); delay margin t_m = " << (delay->delay_margin_s ? fmt("%.5g", *delay->delay_margin_s * 1e3) : std::string("n/a"))
      << " ms; stable at 0.98 t_m: " << (delay->stable_below ? "yes" : "no") << ", unstable at 1.02 t_m: "
      << (delay->unstable_above ? "yes" : "no") << ".\n";
  return o.str();
}

}  // namespace rgeso::io
