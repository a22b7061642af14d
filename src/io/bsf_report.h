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
// The Sylvester solve of one Bezout equation with how it is solved and its size as the
// paper counts it.
struct BezoutResult {
  std::string method;
  int paper_size = 0;
  bsf::BezoutSolution solve;
  template <class A>
  void visit(A& a) {
    a("method", method, "how it is solved");
    a("paper_size", paper_size, "its size as the paper counts it (n_Bez of (19), n_Bez_YK of (28))");
    a.flatten(solve);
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

// One BSF with its polynomials as coefficient lists.
struct BsfFilterResult {
  bsf::BandStopFilter filter;
  std::vector<double> num, den;
  template <class A>
  void visit(A& a) {
    a.flatten(filter);
    a("num", num, "S_BSF_i, ascending powers of z^-1");
    a("den", den, "P_BSF_i, ascending powers of z^-1");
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

// The design and its analysis with the keys io computes: f_s, the polynomials as
// coefficient lists, the Bezout solves with their sizes, the dB of the peaks.
struct BsfResult {
  bsf::Design design;
  bsf::Analysis analysis;
  double sampling_frequency_hz = 0.0;
  std::vector<double> a, b, r, s, q, p, p0, r0, s0, s_bsf, p_bsf;
  std::vector<BsfFilterResult> filters;
  BsfBezoutResults bezout;
  double max_amplification_db = 0.0;
  BsfMarginsResult margins;
  template <class A>
  void visit(A& x) {
    x("sampling_frequency_hz", sampling_frequency_hz, "1 / T", "Hz");
    x("nyquist_frequency", analysis.nyquist, "pi / T", "rad/s");
    x("a", a, "plant A, ascending powers of z^-1");
    x("b", b, "plant B, ascending powers of z^-1");
    x("d", design.plant.d, "plant delay, samples");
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
    x("bezout_size_direct", design.direct.paper_size, "n_Bez of (19)");
    x("bezout_size_yk", design.yk.paper_size, "n_Bez_YK of (28)");
    x.section("bezout", bezout, "the Sylvester solves of the Bezout equations");
    x("yk_direct_difference", design.yk_direct_difference, "largest R, S coefficient difference, YK - direct");
    x.list("attenuation", analysis.attenuation, "S_yp at the BSF frequencies (output disturbance)");
    x.list("bands", analysis.bands, "the attenuation bands, one per frequency");
    x("max_amplification_db", max_amplification_db, "largest |S_yp| outside the bands over [0, pi / T]", "dB");
    x("max_amplification_frequency", analysis.max_amplification.frequency, "where", "rad/s");
    x.section("margins", margins, "margins of L, broken at the plant input (delay margin in s)");
    x.section("closed_loop", analysis.poles, "the closed loop's poles");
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
