// The report of `rgeso-tune bsf` (docs/bsf.md, docs/report.md): the value of the report
// key "bsf", the Markdown and the stdout summary. Polynomials in ascending powers of
// z^-1, frequencies in rad/s, dB = 20 log10 |.|, non-finite numbers as null.
#pragma once

#include <string>
#include <vector>

#include "bsf/analysis.h"
#include "bsf/design.h"
#include "io/json_reader.h"
#include "io/result_fields.h"
#include "lti/frequency_response.h"

namespace rgeso::io {

// The report key "bsf", declared once (io/result_fields.h).
// The Sylvester solve of one Bezout equation: method, dimension, residual, conditioning.
struct BezoutResult {
  std::string method;
  int paper_size = 0, dimension = 0;
  double relative_residual = 0.0, reciprocal_condition = 0.0;
  template <class A>
  void visit(A& a) {
    a("method", method, "how it is solved");
    a("paper_size", paper_size, "its size as the paper counts it (n_Bez of (19), n_Bez_YK of (28))");
    a("dimension", dimension, "unknowns and equations, deg X + deg Y");
    a("relative_residual", relative_residual, "||X U + Y V - P||_inf / (||X|| ||U|| + ||Y|| ||V|| + ||P||)_inf");
    a("reciprocal_condition", reciprocal_condition, "reciprocal condition estimate of the scaled Sylvester matrix");
  }
};
BezoutResult bezout_result(const bsf::BezoutSolution& b, int paper_size);

struct BsfBezoutResults {
  BezoutResult central, direct, yk;
  template <class A>
  void visit(A& a) {
    a.section("central", central, "the central controller's equation (22)");
    a.section("direct", direct, "the direct design's equation (18)");
    a.section("yk", yk, "the Youla-Kucera equation (27)");
  }
};

struct BsfFilterResult {
  double frequency = 0.0, attenuation_db = 0.0, zeta_n = 0.0, zeta_d = 0.0;
  std::vector<double> num, den;
  template <class A>
  void visit(A& a) {
    a("frequency", frequency, "w_i, the filter's centre", "rad/s");
    a("attenuation_db", attenuation_db, "M_i, the attenuation asked for", "dB");
    a("zeta_n", zeta_n, "zeta_n of (11), numerator damping");
    a("zeta_d", zeta_d, "zeta_d of (11), denominator damping");
    a("num", num, "S_BSF_i, ascending powers of z^-1");
    a("den", den, "P_BSF_i, ascending powers of z^-1");
  }
};

struct BsfAttenuationResult {
  double frequency = 0.0, value_db = 0.0, target_db = 0.0, filter_db = 0.0, central_db = 0.0;
  template <class A>
  void visit(A& a) {
    a("frequency", frequency, "w_i", "rad/s");
    a("value_db", value_db, "20 log10 |S_yp| at w_i", "dB");
    a("target_db", target_db, "-M_i", "dB");
    a("filter_db", filter_db, "the BSF alone, 20 log10 |S_BSF_i / P_BSF_i| at w_i", "dB");
    a("central_db", central_db, "20 log10 |S_yp| of the central controller at w_i", "dB");
  }
};

struct BsfBandResult {
  double lo = 0.0, hi = 0.0;
  template <class A>
  void visit(A& a) {
    a("lo", lo, "lower end of the attenuation band around w_i", "rad/s");
    a("hi", hi, "upper end", "rad/s");
  }
};

// margins: those of L (without the sampling rule, which has no meaning for a sampled
// loop) with the modulus margin and the peaks of S_yp and S_up.
struct BsfMarginsResult {
  Margins margins;
  double modulus_margin = 0.0, syp_peak_db = 0.0, syp_peak_frequency = 0.0, sup_peak_db = 0.0, sup_peak_frequency = 0.0;
  template <class A>
  void visit(A& a) {
    Excluding<A> e(a, {"sampling_frequency_hz"});
    margins.visit(e);
    a("modulus_margin", modulus_margin, "1 / ||S_yp||_inf = min |1 + L|");
    a("syp_peak_db", syp_peak_db, "||S_yp||_inf", "dB");
    a("syp_peak_frequency", syp_peak_frequency, "where |S_yp| peaks", "rad/s");
    a("sup_peak_db", sup_peak_db, "||S_up||_inf", "dB");
    a("sup_peak_frequency", sup_peak_frequency, "where |S_up| peaks", "rad/s");
  }
};

struct BsfClosedLoopResult {
  bool stable = false;
  double spectral_radius = 0.0;
  std::vector<cplx> poles, expected_poles;
  double pole_cross_check = 0.0;
  template <class A>
  void visit(A& a) {
    a("stable", stable, "spectral radius < 1");
    a("spectral_radius", spectral_radius, "max |expected root|");
    a("poles", poles, "eigenvalues of the balanced state-space closed loop, in z");
    a("expected_poles", expected_poles, "roots in z of P_0 P_BSF");
    a("pole_cross_check", pole_cross_check, "max relative distance of the eigenvalues from the expected roots");
  }
};

struct BsfResult {
  double sampling_frequency_hz = 0.0, nyquist_frequency = 0.0;
  std::vector<double> a, b;
  int d = 0;
  std::vector<double> r, s, q, p, p0, r0, s0, s_bsf, p_bsf;
  std::vector<BsfFilterResult> filters;
  int bezout_size_direct = 0, bezout_size_yk = 0;
  BsfBezoutResults bezout;
  double yk_direct_difference = 0.0;
  std::vector<BsfAttenuationResult> attenuation;
  std::vector<BsfBandResult> bands;
  double max_amplification_db = 0.0, max_amplification_frequency = 0.0;
  BsfMarginsResult margins;
  BsfClosedLoopResult closed_loop;
  template <class A>
  void visit(A& x) {
    x("sampling_frequency_hz", sampling_frequency_hz, "1 / T", "Hz");
    x("nyquist_frequency", nyquist_frequency, "pi / T", "rad/s");
    x("a", a, "plant A, ascending powers of z^-1");
    x("b", b, "plant B, ascending powers of z^-1");
    x("d", d, "plant delay, samples");
    x("r", r, "R of the direct controller");
    x("s", s, "S of the direct controller");
    x("q", q, "Q of the YK controller");
    x("p", p, "P = P_0 P_BSF, the closed-loop characteristic polynomial");
    x("p0", p0, "P_0 of the central controller");
    x("r0", r0, "R_0 of the central controller");
    x("s0", s0, "S_0 of the central controller");
    x("s_bsf", s_bsf, "S_BSF, the product of the filters' numerators");
    x("p_bsf", p_bsf, "P_BSF, the product of the filters' denominators");
    x.list("filters", filters, "one band-stop filter per frequency");
    x("bezout_size_direct", bezout_size_direct, "n_Bez of (19)");
    x("bezout_size_yk", bezout_size_yk, "n_Bez_YK of (28)");
    x.section("bezout", bezout, "the Sylvester solves of the Bezout equations");
    x("yk_direct_difference", yk_direct_difference, "largest R, S coefficient difference, YK - direct");
    x.list("attenuation", attenuation, "S_yp at the BSF frequencies (output disturbance)");
    x.list("bands", bands, "the attenuation bands, one per frequency");
    x("max_amplification_db", max_amplification_db, "largest |S_yp| outside the bands over [0, pi / T]", "dB");
    x("max_amplification_frequency", max_amplification_frequency, "where", "rad/s");
    x.section("margins", margins, "margins of L, broken at the plant input (delay margin in s)");
    x.section("closed_loop", closed_loop, "the closed loop's poles");
  }
};
BsfResult bsf_result(const bsf::Design& d, const bsf::Analysis& a);

// Report key "bsf" of a design and the analysis of its (direct) controller.
json bsf_json(const bsf::Design& d, const bsf::Analysis& a);
// The Sylvester solve of one Bezout equation as JSON.
json bezout_json(const bsf::BezoutSolution& b, int paper_size);

std::string bsf_markdown(const std::string& title, const bsf::Design& d, const bsf::Analysis& a);
std::string bsf_summary(const bsf::Design& d, const bsf::Analysis& a);

}  // namespace rgeso::io
