#include "io/bsf_report.h"

#include <cmath>
#include <sstream>
#include <tuple>

#include "io/format.h"
#include "io/report.h"

namespace rgeso::io {

namespace {

double db(double g) { return 20.0 * std::log10(g); }

}  // namespace

BezoutResult bezout_result(const bsf::BezoutSolution& b, int paper_size) {
  return {"Sylvester matrix, columns scaled to unit 2-norm, column-pivoted Householder QR, one step of iterative refinement",
          paper_size, b};
}

json bezout_json(const bsf::BezoutSolution& b, int paper_size) { return write_result(bezout_result(b, paper_size)); }

namespace {

// The polynomials as coefficient lists.
void coefficients_into(BsfResult& j, const bsf::Design& d) {
  j.a = d.plant.a.coefficients();
  j.b = d.plant.b.coefficients();
  j.r = d.direct.r.coefficients();
  j.s = d.direct.s.coefficients();
  j.q = d.yk.q.coefficients();
  j.p = d.p.coefficients();
  j.p0 = d.central.p0.coefficients();
  j.r0 = d.central.r0.coefficients();
  j.s0 = d.central.s0.coefficients();
  j.s_bsf = d.s_bsf.coefficients();
  j.p_bsf = d.p_bsf.coefficients();
  for (const auto& f : d.filters) j.filters.push_back({f, f.num.coefficients(), f.den.coefficients()});
}

}  // namespace

BsfResult bsf_result(const bsf::Design& d, const bsf::Analysis& a) {
  BsfResult j;
  j.design = d;
  j.analysis = a;
  j.sampling_frequency_hz = 1.0 / d.plant.sample_time;
  coefficients_into(j, d);
  j.bezout = {bezout_result(d.central.bezout, d.direct.paper_size - 2 * static_cast<int>(d.filters.size())),
              bezout_result(d.direct.bezout, d.direct.paper_size), bezout_result(d.yk.bezout, d.yk.paper_size)};
  j.max_amplification_db = db(a.max_amplification.gain);
  j.margins = {a.margins, a.modulus_margin, db(a.syp_peak.gain), a.syp_peak.frequency, db(a.sup_peak.gain), a.sup_peak.frequency};
  return j;
}

json bsf_json(const bsf::Design& d, const bsf::Analysis& a) { return write_result(bsf_result(d, a)); }

std::string bsf_markdown(const std::string& title, const bsf::Design& d, const bsf::Analysis& a) {
  std::ostringstream o;
  o << "# " << title << "\n\n";
  o << "Plant z^-" << d.plant.d << " B / A at f_s = " << format_number(1.0 / d.plant.sample_time) << " Hz (Nyquist "
    << format_number(a.nyquist) << " rad/s), n_A = " << d.plant.na() << ", n_B = " << d.plant.nb() << ".\n\n";
  o << "## Attenuation at the BSF frequencies (S_yp, output disturbance)\n\n";
  o << "| w_i (rad/s) | -M_i (dB) | BSF alone (dB) | S_yp (dB) | central S_yp (dB) | band (rad/s) |\n";
  o << "|---|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < a.attenuation.size(); ++i) {
    const auto& p = a.attenuation[i];
    o << "| " << format_number(p.frequency) << " | " << format_number(p.target_db) << " | "
      << format_number(p.filter_db) << " | " << format_number(p.value_db) << " | " << format_number(p.central_db)
      << " | " << format_number(a.bands[i].lo) << " - " << format_number(a.bands[i].hi) << " |\n";
  }
  o << "\nLargest |S_yp| outside the bands: " << format_number(db(a.max_amplification.gain)) << " dB at "
    << format_number(a.max_amplification.frequency) << " rad/s.\n\n";
  o << "## Margins\n\n";
  auto opt = [](const std::optional<double>& v) { return v ? format_number(*v) : std::string("none"); };
  o << "- modulus margin " << format_number(a.modulus_margin) << " (||S_yp||_inf = " << format_number(db(a.syp_peak.gain))
    << " dB at " << format_number(a.syp_peak.frequency) << " rad/s)\n";
  o << "- gain margin " << opt(a.margins.gain_margin_db) << " dB, phase margin " << opt(a.margins.phase_margin_deg)
    << " deg at " << opt(a.margins.crossover_frequency) << " rad/s, delay margin " << opt(a.margins.delay_margin_s)
    << " s\n";
  o << "- ||S_up||_inf = " << format_number(db(a.sup_peak.gain)) << " dB\n\n";
  o << "## Bezout equations\n\n| equation | paper size | unknowns | relative residual | reciprocal condition |\n"
       "|---|---|---|---|---|\n";
  const int n = static_cast<int>(d.filters.size());
  for (const auto& [name, b, size] :
       {std::tuple{"central (22)", &d.central.bezout, d.direct.paper_size - 2 * n},
        std::tuple{"direct (18)", &d.direct.bezout, d.direct.paper_size},
        std::tuple{"YK (27)", &d.yk.bezout, d.yk.paper_size}})
    o << "| " << name << " | " << size << " | " << b->dimension << " | " << format_number(b->relative_residual, "%.3g")
      << " | " << format_number(b->reciprocal_condition, "%.3g") << " |\n";
  o << "\nLargest R, S coefficient difference, YK - direct: " << format_number(d.yk_direct_difference, "%.3g") << ".\n\n";
  o << "## Closed loop\n\n"
    << (a.poles.stable ? "Stable" : "UNSTABLE") << ", spectral radius "
    << format_number(a.poles.spectral_radius) << "; state-space poles match the roots of P_0 P_BSF to "
    << format_number(a.poles.discrepancy, "%.3g") << " (relative).\n";
  return o.str();
}

std::string bsf_summary(const bsf::Design& d, const bsf::Analysis& a) {
  std::ostringstream o;
  o << "bsf: f_s " << format_number(1.0 / d.plant.sample_time) << " Hz, R order " << d.direct.r.degree() << ", S order "
    << d.direct.s.degree() << ", Bezout " << d.direct.bezout.dimension << " (direct) / " << d.yk.bezout.dimension
    << " (YK) unknowns, YK - direct " << format_number(d.yk_direct_difference, "%.3g") << "\n";
  for (const auto& p : a.attenuation)
    o << "  w " << format_number(p.frequency) << " rad/s: S_yp " << format_number(p.value_db) << " dB (BSF "
      << format_number(p.filter_db) << " dB)\n";
  o << "  max |S_yp| outside the bands " << format_number(db(a.max_amplification.gain)) << " dB at "
    << format_number(a.max_amplification.frequency) << " rad/s; modulus margin " << format_number(a.modulus_margin)
    << "; " << (a.poles.stable ? "stable" : "UNSTABLE") << "\n";
  return o.str();
}

}  // namespace rgeso::io
