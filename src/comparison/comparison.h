// Side-by-side comparison of disturbance-rejection methods on one plant and one set of
// narrow-band disturbances (docs/compare.md): one method-neutral row per design. A new
// method is one entry of methods() (and, if it needs inputs of its own, a field of
// Context). Frequencies in rad/s, dB = 20 log10 |.|.
//
// Each row carries two responses, so that like is compared with like: the output
// response (disturbance added at the plant output -> y: S = 1 / (1 + L), which is S_yp
// for the RST loop) and the input response (disturbance at the plant input -> y: the
// RGESO's G_d^y, G S_yp for the RST loop).
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "bsf/design.h"
#include "dob/options.h"
#include "dob/plant.h"
#include "lti/frequency_response.h"
#include "observer/loop.h"
#include "observer/spec.h"

namespace rgeso::comparison {

struct Context {
  LoopStructure structure;  // the RGESO's plant, b0, n, q, gains (GESOs share them)
  ObserverDesign rgeso;     // the RGESO design
  std::vector<Disturbance> disturbances;
  Spec spec;                                    // attenuation_db (GESO bandwidths (66)), band_fraction
  std::optional<bsf::DiscretePlant> bsf_plant;  // the BSF design's plant and options
  std::optional<bsf::BsfOptions> bsf_options;
  std::optional<dob::Plant> dob_plant;  // the DOB's plant (y and its measured derivatives) and options
  std::optional<dob::DobOptions> dob_options;  // with controller (the nominal control (37))
};

struct Row {
  std::string method;                                 // RGESO, GESO_1..4, BSF, DOB
  std::string family;                                 // the methods() entry that made it: rgeso, geso, bsf, dob
  std::string time_domain;                            // "continuous" or "discrete"
  std::string output_response, input_response;        // what the two responses are, by name
  std::vector<double> output_db, input_db;            // at each w_i
  std::vector<double> output_band_db, input_band_db;  // worst (largest) over w_i (1 -+ gamma_i)
  std::vector<double> band_fraction;                  // gamma_i of those bands (band_fractions())
  double worst_amplification_db = 0;                  // max |output response| outside the bands, (0, top]
  double worst_amplification_frequency = 0;
  double top_frequency = 0;   // top of the search: Nyquist (discrete) or 100 max w_i
  double modulus_margin = 0;  // 1 / ||S||_inf
  std::optional<double> gain_margin_db, phase_margin_deg, delay_margin_s;
  int controller_order = 0;
  int redesign_system_size = 0;  // unknowns of the linear system solved when one w_i moves (0: none)
  std::string redesign;          // what a redesign for a moved w_i costs
  bool stable = false;
  Response output, input;  // for the overlay plots (valid while the rows live)

  // Its report keys, one row of `compare --methods`' `comparison` (docs/compare.md).
  template <class A>
  void visit(A& a) {
    a("method", method, "RGESO, GESO_1..4, BSF or DOB");
    a("family", family, "the methods() entry that made the row: rgeso, geso, bsf or dob");
    a("time_domain", time_domain, "continuous or discrete");
    a("output_response", output_response, "what the output-disturbance response is (S; S_yp of the RST loop)");
    a("input_response", input_response, "what the input-disturbance response is (G_d^y; G S_yp of the RST loop)");
    a("output_db", output_db, "the output response at each w_i", "dB");
    a("input_db", input_db, "the input response at each w_i", "dB");
    a("output_band_db", output_band_db, "its worst (largest) over each band w_i (1 -+ gamma_i)", "dB");
    a("input_band_db", input_band_db, "the input response's worst over each band", "dB");
    a("band_fraction", band_fraction, "gamma_i, the bands' half-widths relative to w_i");
    a("worst_amplification_db", worst_amplification_db, "max of the output response outside the bands, up to top_frequency", "dB");
    a("worst_amplification_frequency", worst_amplification_frequency, "where", "rad/s");
    a("top_frequency", top_frequency, "top of that search: Nyquist (discrete) or 100 max w_i", "rad/s");
    a("modulus_margin", modulus_margin, "1 / ||S||_inf");
    a("gain_margin_db", gain_margin_db, "gain margin (null: none)", "dB");
    a("phase_margin_deg", phase_margin_deg, "phase margin (null: none)", "deg");
    a("delay_margin_s", delay_margin_s, "delay margin (null: none)", "s");
    a("controller_order", controller_order, "the controller's order");
    a("redesign_system_size", redesign_system_size, "unknowns of the linear system solved when one w_i moves (0: none)");
    a("redesign", redesign, "what a redesign for a moved w_i costs");
    a("stable", stable, "the closed loop is stable");
  }
};

struct Method {
  std::string name;  // as given to --methods
  std::function<std::vector<Row>(const Context&)> rows;
};

// rgeso, geso (GESO_1..4 of (62) with bandwidths from (66)), bsf, dob (Kim and Son's
// low-order DOB (15) with the nominal control (37): dob::analyse_dob_loop).
const std::vector<Method>& methods();

// The band half-widths gamma_i: spec.band_fraction, else the disturbance's range
// max(w_i - min_i, max_i - w_i) / w_i, else 2 %.
std::vector<double> band_fractions(const Context& c);

// The rows of the named methods, in the order given. InvalidArgument("methods") for an
// unknown name, "bsf" without a bsf section, "dob" without a dob plant and options (with a
// controller); the DOB design's own InvalidArgument (at dob, dob.controller...) when no
// low-order DOB of this form exists.
std::vector<Row> compare(const Context& c, const std::vector<std::string>& names);

}  // namespace rgeso::comparison
