// The one SVG writer (no plotting dependency): a document with a title, rectangular
// panels mapping data to pixels (linear or log10 x), axes with ticks and labels, lines,
// polygons, markers and legends, all text escaped. On it, two charts: Bode
// magnitude/phase panels and x-y line plots. The plots of each area (which responses,
// which limits, which files) are built in io/plots.h. Output: a complete SVG document
// as a string; pixel coordinates are written with two decimals.
#pragma once

#include <sstream>
#include <string>
#include <vector>

#include "algebra/polynomial.h"

namespace rgeso::io {

namespace svg {

// Text for SVG content and attribute values: <, >, &, ' and " escaped.
std::string escape(const std::string& s);

// A pixel coordinate: "%.2f".
std::string px(double x);

// Colour of the k-th series (cycles through eight).
const char* series_colour(std::size_t k);

// Widens [lo, hi] to round numbers (an empty range to [lo - 1, hi + 1] first).
void nice_range(double& lo, double& hi);

// A pixel box and the data window it shows; y grows upwards.
struct Panel {
  double x0, y0, w, h;            // pixel box
  double xmin, xmax, ymin, ymax;  // data window
  bool logx = false;              // x on a log10 scale (xmin > 0)
  double x(double data_x) const;  // pixel of a data x
  double y(double data_y) const;  // pixel of a data y
};

class Document {
 public:
  // An SVG of width x height pixels, white background, `title` centred at the top.
  Document(double width, double height, const std::string& title, int title_size = 14, double title_y = 20);

  // The elements written so far are kept; finish() closes the document.
  std::string finish();

  void text(double x, double y, const std::string& s, int size = 11, const char* anchor = "start");
  void line(double x1, double y1, double x2, double y2, const std::string& stroke, double width = 1.0,
            const char* dash = nullptr);
  // Frame of a panel; `fill` "none" or a colour.
  void frame(const Panel& p, const char* fill = "none");
  // Grid lines, tick labels (log x: decades 1eK) and the axis labels.
  void axes(const Panel& p, const std::string& ylabel, const std::string& xlabel);
  // Data polyline; non-finite y are skipped, y clamped to the window.
  void polyline(const Panel& p, const std::vector<double>& x, const std::vector<double>& y, const std::string& colour,
                double width = 1.5);
  // Closed data polygon (not clamped) with an optional tooltip.
  void polygon(const Panel& p, const std::vector<cplx>& z, const std::string& colour, const std::string& tooltip = "");
  void dot(const Panel& p, double x, double y, const std::string& colour, double r = 2.0);
  // An x-shaped marker of half-size `half` (pixels) at a pixel point.
  void cross(double x, double y, double half, const std::string& colour, double width);
  // Everything drawn between clip_begin and clip_end stays inside the panel's box.
  void clip_begin(const Panel& p);
  void clip_end();
  // Legend row k at pixel (x, y0 + 18 k): a short line in `colour` and the label.
  void legend(double x, double y0, std::size_t k, const std::string& colour, const std::string& label);

 private:
  std::ostringstream o_;
  int clips_ = 0;
};

}  // namespace svg

struct BodeSeries {
  std::string label;
  std::vector<double> w;    // rad/s, increasing
  std::vector<cplx> g;      // response at j w
};

// A limit drawn on the magnitude panel: a horizontal segment [w_lo, w_hi] at db
// (w_lo == w_hi draws a marker).
struct BodeLimit {
  std::string label;
  double w_lo, w_hi, db;
};

// Magnitude (dB) over phase (deg, unwrapped) against log10 w.
std::string svg_bode(const std::string& title, const std::vector<BodeSeries>& series,
                     const std::vector<BodeLimit>& limits = {});

struct LineSeries {
  std::string label;
  std::vector<double> x, y;
  bool points = false;  // markers instead of a line
};

struct PlotAxes {
  std::string title, xlabel, ylabel;
  bool logx = false;
  bool equal_aspect = false;
};

std::string svg_lines(const PlotAxes& axes, const std::vector<LineSeries>& series);

}  // namespace rgeso::io
