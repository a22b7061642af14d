// Reading back what the SVG writer (io/svg.h) marks, for tests of any area: the groups
// of a class with their data-* attributes and the <line>s inside them, the points of a
// <polyline>, and the x pixel of the decade tick labels (1eK) of a log axis. Needs the
// standard library only.
#pragma once

#include <cmath>
#include <iterator>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace rgeso::test {

// The value of attribute `name` in the tag starting at text[at] ("" when absent).
inline std::string svg_attribute(const std::string& text, std::size_t at, const std::string& name) {
  const std::size_t end = text.find('>', at);
  const std::size_t p = text.find(" " + name + "='", at);
  if (p == std::string::npos || p > end) return "";
  const std::size_t b = p + name.size() + 3;
  return text.substr(b, text.find('\'', b) - b);
}

struct SvgLine {
  double x1 = 0, y1 = 0, x2 = 0, y2 = 0;
  bool dashed = false;
};

inline std::vector<SvgLine> svg_lines_in(const std::string& text) {
  std::vector<SvgLine> out;
  for (std::size_t p = text.find("<line "); p != std::string::npos; p = text.find("<line ", p + 1))
    out.push_back({std::stod(svg_attribute(text, p, "x1")), std::stod(svg_attribute(text, p, "y1")),
                   std::stod(svg_attribute(text, p, "x2")), std::stod(svg_attribute(text, p, "y2")),
                   !svg_attribute(text, p, "stroke-dasharray").empty()});
  return out;
}

struct SvgGroup {
  std::map<std::string, std::string> data;  // data-KEY -> value
  std::string body;                         // the text inside the group
  std::vector<SvgLine> lines;
};

// Every <g class='cls' ...> (not nested) of the document.
inline std::vector<SvgGroup> svg_groups(const std::string& svg, const std::string& cls) {
  std::vector<SvgGroup> out;
  const std::string open = "<g class='" + cls + "'";
  for (std::size_t p = svg.find(open); p != std::string::npos; p = svg.find(open, p + 1)) {
    SvgGroup g;
    const std::size_t tag_end = svg.find('>', p);
    const std::string tag = svg.substr(p, tag_end - p);
    for (std::size_t d = tag.find(" data-"); d != std::string::npos; d = tag.find(" data-", d + 1)) {
      const std::size_t eq = tag.find("='", d);
      g.data[tag.substr(d + 6, eq - d - 6)] = tag.substr(eq + 2, tag.find('\'', eq + 2) - eq - 2);
    }
    g.body = svg.substr(tag_end + 1, svg.find("</g>", tag_end) - tag_end - 1);
    g.lines = svg_lines_in(g.body);
    out.push_back(g);
  }
  return out;
}

// The (x, y) pixels of the k-th <polyline>.
inline std::vector<std::pair<double, double>> svg_polyline(const std::string& svg, std::size_t k) {
  std::size_t at = 0;
  for (std::size_t i = 0; i <= k; ++i) at = svg.find("<polyline", i ? at + 1 : 0);
  std::vector<std::pair<double, double>> pts;
  if (at == std::string::npos) return pts;
  std::istringstream in(svg_attribute(svg, at, "points"));
  double x, y;
  char comma;
  while (in >> x >> comma >> y) pts.push_back({x, y});
  return pts;
}

// Decade exponent K -> x pixel of the tick label "1eK" (the first panel's).
inline std::map<int, double> svg_decade_ticks(const std::string& svg) {
  std::map<int, double> out;
  for (std::size_t p = svg.find("<text "); p != std::string::npos; p = svg.find("<text ", p + 1)) {
    const std::size_t b = svg.find('>', p) + 1;
    const std::string s = svg.substr(b, svg.find('<', b) - b);
    if (s.size() < 3 || s.compare(0, 2, "1e") != 0) continue;
    const int k = std::stoi(s.substr(2));
    if (!out.count(k)) out[k] = std::stod(svg_attribute(svg, p, "x"));
  }
  return out;
}

// The x pixel of frequency w on the log axis of those ticks (two decades define it).
inline double svg_log_x(const std::map<int, double>& ticks, double w) {
  const auto a = ticks.begin(), b = std::prev(ticks.end());
  const double per_decade = (b->second - a->second) / (b->first - a->first);
  return a->second + (std::log10(w) - a->first) * per_decade;
}

}  // namespace rgeso::test
