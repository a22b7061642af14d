// The plots of every area, built on the SVG writer (io/svg.h): the analysis Bode plots
// of a design, the overlays of `compare` (Figs 6-8), the value sets of `robust-check`
// (Fig. 5), the frequency traces of `anf` (Fig. 11-like) and the sampled loop of `export`. Each returns file name ->
// SVG text; the app only writes them. Frequencies in rad/s, gains in dB, phases in deg.
#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "bsf/analysis.h"
#include "comparison/comparison.h"
#include "comparison/geso.h"
#include "dob/time_response.h"
#include "estimation/monte_carlo.h"
#include "io/config.h"
#include "io/svg.h"
#include "observer/analysis.h"
#include "robust/robust_check.h"
#include "tuning/tradeoff.h"
#include "workflow/export_run.h"

namespace rgeso::io {

using Files = std::map<std::string, std::string>;

// The spec (52) drawn on a G_d^y magnitude panel: S_i markers at w_i, P_i markers at
// w_i (1 -+ gamma_i), M as a dashed line over [lo, hi]. Empty without a spec.
std::vector<BodeLimit> spec_limits(const Config& cfg, double lo, double hi);

// The margins of `m` as svg_bode draws them (every crossing with its margin).
BodeMargins bode_margins(const Margins& m);

// "GM = -10.85 dB (at 948.2 rad/s), PM = 81.21 deg (at 5080 rad/s)" of the reported
// margins (MATLAB's `margin` title; GM = Inf without a phase crossing).
std::string margins_title(const Margins& m);

// The Nyquist plot (svg_nyquist) of the loop response L of analysis `a`: L at the points
// of `grid` (every d-th and the last when there are more than kMaxNyquistPoints) and at
// the frequencies of a's marks (the modulus margin's, the disk margin's, every crossing),
// marked with a's modulus margin 1 / ||S||_inf at the sensitivity peak's frequency (L
// there; `at_infinity` when that frequency is +inf, the limit of L) and its disk margin.
std::string nyquist_plot(const std::string& title, const std::function<cplx(double)>& L,
                         const std::vector<double>& grid, const LoopAnalysis& a, cplx at_infinity = 0.0);

// bode_gdy.svg (with spec_limits), bode_gry.svg, bode_gnu.svg, bode_loop.svg, on the
// points of a.grid within one decade beyond the loop's features on each side (the
// analysis grid holds every resonance and its band, so the notches show at their true
// depth), widened to every crossing of a.margins; bode_loop.svg marks the crossings
// with their margins (bode_margins) and has the margins in its title; nyquist.svg is
// nyquist_plot of L on the whole of a.grid.
Files analysis_plots(const ClosedLoop& loop, const Config& cfg, const LoopAnalysis& a);

// The plots of `export` for the sampled-data loop of `run` (implementation::SampledLoop
// of run.controller on loop's plant), each beside the continuous loop: bode_loop_sampled.svg
// (L(e^{jwT}) up to the Nyquist frequency pi / T and the continuous L, the crossings of
// run.sampled.analysis.margins marked as bode_loop.svg marks them), bode_gdy_sampled.svg
// (both G_d^y with spec_limits), both with a vertical line at pi / T (BodeLine), and
// nyquist_sampled.svg (nyquist_plot of the sampled L over run.sampled.analysis.grid, its
// modulus and disk margins). The continuous curves reach a factor 3 beyond pi / T.
Files sampled_plots(const ClosedLoop& loop, const Config& cfg, const workflow::ExportRun& run);

// compare_gdy.svg (Fig. 6, with spec_limits), compare_gry.svg (Fig. 7), compare_gnu.svg
// (Fig. 8): every observer of the comparison on the union of their analysis grids
// within [1, 1e7] rad/s, points closer than 0.1 % merged.
Files comparison_plots(const comparison::CompareResult& c, const Config& cfg);

// compare_methods_output.svg and compare_methods_input.svg: the output and input
// disturbance responses of every row of `compare --methods`, each up to its top
// frequency (Nyquist for a discrete design), dense around every w_i.
Files method_plots(const std::vector<comparison::Row>& rows, const std::vector<Disturbance>& d);

// bsf_syp.svg: |S_yp| and |S_up| of a BSF design on its analysis grid up to Nyquist,
// -M_i marked at each w_i and the attenuation bands' edges at -M_i / 2.
Files bsf_plots(const bsf::Design& d, const bsf::Analysis& a);

// value_sets.svg like Figure 5: left, the hulls at every sampled frequency (coloured by
// frequency, blue to red) with the origin marked; right, a zoom on the origin at the
// hulls within 3 % of the critical frequency.
std::string value_set_svg(const std::vector<robust::ValueSetSample>& samples, double critical_frequency,
                          const std::string& title);

// tradeoff.svg: the optimal w_o against the goal's limit (the feasible points joined in
// sweep order, each marked), and every infeasible limit marked on the floor of the plot
// (at the lowest feasible w_o, or 0 when none is feasible).
std::string tradeoff_svg(const tuning::TradeoffResult& r, const std::string& unit);

// The estimates and true frequencies of one traced run against time.
std::string anf_trace_svg(const estimation::Trace& trace);

// anf_trace_<method>.svg for every trace.
Files anf_trace_plots(const estimation::CampaignResult& result);

// The simulated tracked output of every stable run against time (theta_m(t) of the DOB
// study): dob_theta.svg over the whole run (Fig. 4) and dob_theta_zoom.svg over
// [start - 0.05, start + 0.25] s (Fig. 6), with the reference as a dashed series.
Files dob_time_response_plots(const dob::TimeResponse& result, double start, double reference);

}  // namespace rgeso::io
