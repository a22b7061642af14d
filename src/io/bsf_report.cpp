#include "io/bsf_report.h"

#include <cmath>
#include <sstream>
#include <tuple>

#include "io/format.h"
#include "io/report.h"

namespace rgeso::io {

namespace {

double db(double g) { return 20.0 * std::log10(g); }

json coefficients(const Polynomial& p) { return p.coefficients(); }

json poles_json(const std::vector<cplx>& z) {
  json a = json::array();
  for (const cplx& x : z) a.push_back(json::array({x.real(), x.imag()}));
  return a;
}

}  // namespace

json bezout_json(const bsf::BezoutSolution& b, int paper_size) {
  return json{{"method",
               "Sylvester matrix, columns scaled to unit 2-norm, column-pivoted Householder QR, one step of "
               "iterative refinement"},
              {"paper_size", paper_size},
              {"dimension", b.dimension},
              {"relative_residual", b.relative_residual},
              {"reciprocal_condition", b.reciprocal_condition}};
}

json bsf_json(const bsf::Design& d, const bsf::Analysis& a) {
  json j;
  j["sampling_frequency_hz"] = 1.0 / d.plant.sample_time;
  j["nyquist_frequency"] = a.nyquist;
  j["a"] = coefficients(d.plant.a);
  j["b"] = coefficients(d.plant.b);
  j["d"] = d.plant.d;
  j["r"] = coefficients(d.direct.r);
  j["s"] = coefficients(d.direct.s);
  j["q"] = coefficients(d.yk.q);
  j["p"] = coefficients(d.p);
  j["p0"] = coefficients(d.central.p0);
  j["r0"] = coefficients(d.central.r0);
  j["s0"] = coefficients(d.central.s0);
  j["s_bsf"] = coefficients(d.s_bsf);
  j["p_bsf"] = coefficients(d.p_bsf);
  json filters = json::array();
  for (const auto& f : d.filters)
    filters.push_back({{"frequency", f.omega}, {"attenuation_db", f.attenuation_db}, {"zeta_n", f.zeta_n}, {"zeta_d", f.zeta_d}, {"num", coefficients(f.num)}, {"den", coefficients(f.den)}});
  j["filters"] = filters;
  j["bezout_size_direct"] = d.direct.paper_size;
  j["bezout_size_yk"] = d.yk.paper_size;
  j["bezout"] = json{{"central", bezout_json(d.central.bezout, d.direct.paper_size - 2 * static_cast<int>(d.filters.size()))},
                     {"direct", bezout_json(d.direct.bezout, d.direct.paper_size)},
                     {"yk", bezout_json(d.yk.bezout, d.yk.paper_size)}};
  j["yk_direct_difference"] = d.yk_direct_difference;
  json att = json::array();
  for (const auto& p : a.attenuation)
    att.push_back({{"frequency", p.frequency}, {"value_db", number_or_null(p.value_db)}, {"target_db", p.target_db}, {"filter_db", number_or_null(p.filter_db)}, {"central_db", number_or_null(p.central_db)}});
  j["attenuation"] = att;
  json bands = json::array();
  for (const auto& b : a.bands) bands.push_back({{"lo", b.lo}, {"hi", b.hi}});
  j["bands"] = bands;
  j["max_amplification_db"] = number_or_null(db(a.max_amplification.gain));
  j["max_amplification_frequency"] = a.max_amplification.frequency;
  j["margins"] = margins_json(a.margins);
  j["margins"].erase("sampling_frequency_hz");  // W_c / pi has no meaning for a sampled loop
  j["margins"]["modulus_margin"] = number_or_null(a.modulus_margin);
  j["margins"]["syp_peak_db"] = number_or_null(db(a.syp_peak.gain));
  j["margins"]["syp_peak_frequency"] = number_or_null(a.syp_peak.frequency);
  j["margins"]["sup_peak_db"] = number_or_null(db(a.sup_peak.gain));
  j["margins"]["sup_peak_frequency"] = number_or_null(a.sup_peak.frequency);
  j["closed_loop"] = json{{"stable", a.poles.stable},
                          {"spectral_radius", a.poles.spectral_radius},
                          {"poles", poles_json(a.poles.eigenvalues)},
                          {"expected_poles", poles_json(a.poles.expected)},
                          {"pole_cross_check", a.poles.discrepancy}};
  return j;
}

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
