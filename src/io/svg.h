// The one SVG writer (no plotting dependency): a document with a title, rectangular
// panels mapping data to pixels (linear or log10 x), axes with ticks and labels, lines,
// polygons, markers and legends, all text escaped. On it, three charts: Bode
// magnitude/phase panels, x-y line plots and Nyquist plots. The plots of each area (which responses,
// which limits, which files) are built in io/plots.h. Output: a complete SVG document
// as a string; pixel coordinates are written with two decimals.
#pragma once

#include <cstddef>
#include <sstream>
#include <string>
#include <utility>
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

// The most points a drawn line holds, whatever the length of its data (a plot of 2e7
// samples would be a gigabyte): about four per pixel column of the widest panel.
inline constexpr std::size_t kMaxPolylinePoints = 4000;

// A line of pixel points reduced to at most kMaxPolylinePoints (unchanged when within):
// of each run of consecutive points in one pixel column its first, lowest, highest and
// last point, then, if still too many, every d-th point and the last.
std::vector<std::pair<double, double>> thin_polyline(const std::vector<std::pair<double, double>>& pixels);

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
  // Data polyline; non-finite y are skipped, y clamped to the window; at most
  // kMaxPolylinePoints points (thin_polyline).
  void polyline(const Panel& p, const std::vector<double>& x, const std::vector<double>& y, const std::string& colour,
                double width = 1.5);
  // A line through complex data points (x = Re, y = Im; not clamped, pixels kept within
  // 1e6 of the panel), closed and filled when `fill` is not "none"; `dash` and `opacity`
  // as in SVG.
  void path(const Panel& p, const std::vector<cplx>& z, const std::string& stroke, double width = 1.0,
            const char* dash = nullptr, const std::string& fill = "none", double opacity = 1.0);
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
  // A group <g class='cls' data-KEY='VALUE' ...> of the elements drawn until group_end:
  // a mark that a reader of the SVG finds by its class and data (values escaped).
  void group_begin(const std::string& cls, const std::vector<std::pair<std::string, std::string>>& data = {});
  void group_end();

 private:
  std::ostringstream o_;
  int clips_ = 0;
};

}  // namespace svg

struct BodeSeries {
  std::string label;
  std::vector<double> w;    // rad/s, increasing
  std::vector<cplx> g;      // response at j w
  double width = 1.5;       // of its lines (px)
};

// A limit drawn on the magnitude panel: a horizontal segment [w_lo, w_hi] at db
// (w_lo == w_hi draws a marker).
struct BodeLimit {
  std::string label;
  double w_lo, w_hi, db;
};

// The crossings of a loop response, marked on its Bode plot as MATLAB's `margin` and
// python-control's bode_plot(display_margins=True) mark them (the loop is series[0]).
struct BodeMargins {
  struct Crossing {
    double frequency;  // rad/s
    double margin;     // PM_k in deg (gain crossing) or GM_k in dB (phase crossing)
  };
  std::vector<Crossing> gain_crossings;   // |L| = 1
  std::vector<Crossing> phase_crossings;  // arg L = -180 deg (mod 360)
  bool empty() const { return gain_crossings.empty() && phase_crossings.empty(); }
};

// A magnitude more than this far below its series' peak is an exact zero rounded
// (double precision resolves about 313 dB): drawn at a floor (svg_bode).
inline constexpr double kExactZeroBelowPeakDb = 300.0;
// How far below the lowest other magnitude the floor of exact zeros lies.
inline constexpr double kZeroFloorGapDb = 20.0;

// Magnitude (dB) over phase (deg, unwrapped) against log10 w. Exact zeros (|G| = 0, or
// more than kExactZeroBelowPeakDb below the series' peak: the -400 to -600 dB of a DOB's
// internal model) set a floor kZeroFloorGapDb below the lowest magnitude of the series
// without exact zeros (of all series when each has some); a series with exact zeros is
// drawn down to the floor (its zeros and whatever else lies below it), said in a note
// (group class 'zero-floor', data-floor-db), so the other curves keep their scale. With `margins`: a line at 0 dB and at every -180 + 360 k deg in the
// phase window; at each crossing a dashed vertical line through both panels and the
// margin as a solid segment (PM from -180 to the phase, GM from |L| to 0 dB) labelled
// with its value, each in a group of class 'gain-crossing' or 'phase-crossing' with
// data-frequency (rad/s) and data-margin (deg or dB), written with 12 significant digits.
// With `lines`: a vertical line through both panels at each frequency in the window
// (the Nyquist frequency of a sampled loop), labelled, each a group of class
// 'frequency-line' with data-frequency and data-label.
struct BodeLine {
  std::string label;
  double frequency;  // rad/s
};
std::string svg_bode(const std::string& title, const std::vector<BodeSeries>& series,
                     const std::vector<BodeLimit>& limits = {}, const BodeMargins& margins = {},
                     const std::vector<BodeLine>& lines = {});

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

// One panel of a stacked plot: its label (drawn in the panel, and the panel group's
// data-label), its y label and its series.
struct LinePanel {
  std::string label, ylabel;
  std::vector<LineSeries> series;
};
// Panels stacked top to bottom over one x range (the union of theirs), each with its own
// y range, so that no panel's curves hide another's; each panel an SVG group
// <g class='line-panel' data-label='...' data-series='N'>. The legend lists every series
// label once, in order of first appearance, with the same colour in every panel.
std::string svg_stacked_lines(const std::string& title, const std::string& xlabel,
                              const std::vector<LinePanel>& panels);

// The Nyquist plot's far field: |z| <= R0 = kNyquistLinearRadius as it is; beyond, the
// radius R0 + D log10(|z| / R0) at the same angle (D = kNyquistDecadeWidth: every decade
// of |z| beyond R0 adds D), so the neighbourhood of -1 keeps its scale beside the
// |L| ~ 1e10 of a double integrator at the bottom of the grid.
inline constexpr double kNyquistLinearRadius = 2.0;
inline constexpr double kNyquistDecadeWidth = 0.5;
cplx nyquist_compress(cplx z);

// The most points of a Nyquist curve svg_nyquist accepts (they are written as data).
inline constexpr std::size_t kMaxNyquistPoints = 3000;

// The exclusion region of the symmetric disk margin alpha in the plane of L (docs/
// margins.md): the L with |1 - L| > (2 / alpha) |1 + L|, which is, for 0 < alpha < 2, the
// disk of centre -(1 + alpha^2/4)/(1 - alpha^2/4) and radius alpha/(1 - alpha^2/4) (its
// diameter on the real axis from -(1 + alpha/2)/(1 - alpha/2) to -(1 - alpha/2)/(1 +
// alpha/2)); for alpha = 2 (within 1e-12) the half-plane Re L < 0; for alpha > 2 the
// outside of the circle of centre (alpha^2 + 4)/(alpha^2 - 4), radius 4 alpha/(alpha^2 - 4);
// for alpha = 0 (no margin) empty (the point -1: centre -1, radius 0).
struct DiskExclusion {
  enum class Kind {
    none,        // alpha = 0: nothing excluded
    disk,        // 0 < alpha < 2
    half_plane,  // alpha = 2: Re L < 0
    outside      // alpha > 2: the outside of a circle
  };
  Kind kind = Kind::none;
  double centre = -1.0;  // on the real axis
  double radius = 0.0;
};
DiskExclusion disk_exclusion(double alpha);
const char* to_string(DiskExclusion::Kind k);

// What svg_nyquist marks besides the curve.
struct NyquistMarks {
  double modulus_margin = 0.0;     // min |1 + L| (the report's)
  double closest_frequency = 0.0;  // rad/s where it is reached (+inf: the limit)
  cplx closest_point{0.0, 0.0};    // L there
  double disk_alpha = 0.0;         // symmetric disk margin
  double disk_frequency = 0.0;     // rad/s where |S - 1/2| peaks
};

// A Nyquist plot of L(jw) at the increasing frequencies w (at most kMaxNyquistPoints), in
// two panels: left, the whole curve with its mirror for w < 0 (dashed, lighter), the
// far field compressed by nyquist_compress (the boundary |L| = R0 dashed, the circles of
// every decade beyond it dotted and labelled, the mapping in a note); right, a zoom about
// -1 in true coordinates. Marked (left panel, each an SVG group): 'nyquist-curve'
// (data-points 're,im ...' and data-frequencies, the true values with 12 significant
// digits), 'critical-point' (data-re='-1' data-im='0'), 'unit-circle', 'compression-
// boundary' (data-radius, data-decade-width, data-mapping), 'modulus-margin-circle' (data-centre-re,
// data-centre-im, data-radius = the modulus margin), 'disk-margin' (data-alpha,
// data-kind, data-centre-re, data-centre-im, data-radius, data-frequency: the exclusion
// region of disk_exclusion, shaded) and 'closest-point' (data-re, data-im, data-frequency,
// data-distance = the modulus margin). Throws InvalidArgument when w and L differ in
// length or hold more than kMaxNyquistPoints points.
std::string svg_nyquist(const std::string& title, const std::vector<double>& w, const std::vector<cplx>& L,
                        const NyquistMarks& marks);

}  // namespace rgeso::io
