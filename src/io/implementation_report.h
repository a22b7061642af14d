// The export outputs (docs/implementation.md, docs/report.md): the report key
// "implementation", the Markdown section with continuous and discrete figures side by
// side, the stdout summary, controller.json and test_vectors.csv. Strings only; the
// app writes the files. Units: Hz for sampling frequencies, rad/s, dB, degrees, seconds.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "implementation/anf_export.h"
#include "implementation/export.h"
#include "implementation/options.h"
#include "io/analysis_result.h"
#include "io/json_reader.h"
#include "io/matrix_rows.h"
#include "io/result_fields.h"
#include "workflow/export_run.h"

namespace rgeso::io {

// The report key "implementation", declared once (io/result_fields.h): written by
// implementation_json, its key table generated into docs/implementation.md.

// The continuous loop beside the sampled one: its analysis with the computed keys
// (the dB of ||G_d^y||, 1/||S||, the constraints as constraints).
struct ContinuousLoopResult {
  LoopAnalysis analysis;
  double gdy_peak_db = 0.0, modulus_margin = 0.0;
  std::vector<ConstraintResult> constraints;

  template <class A>
  void visit(A& a) {
    a.section("margins", analysis.margins, "margins of the continuous L = C_F G_p (the keys of margins)");
    a("gdy_peak_db", gdy_peak_db, "||G_d^y||_inf of the continuous loop", "dB");
    a("modulus_margin", modulus_margin, "1/||S||_inf of the continuous loop");
    a.section("closed_loop", analysis.poles, "the continuous closed loop's poles");
    a.list("constraints", constraints, "the constraints of (52) on the continuous loop (as constraints)");
  }
};

// precision float: the sampled-data loop with the coefficients rounded to float.
struct RoundedResult {
  implementation::SampledAnalysis loop;
  std::vector<ConstraintResult> constraints;
  std::vector<std::string> requirements_failed;
  std::vector<implementation::SectionShift> section_centres;

  template <class A>
  void visit(A& a) {
    a.section("margins", loop.analysis.margins, "margins of the rounded loop (the keys of margins)");
    a.section("closed_loop", loop, "its closed loop");
    a.list("constraints", constraints, "its constraints (as constraints)");
    a("requirements_failed", requirements_failed, "what the rounded loop fails and the continuous meets");
    a.list("section_centres", section_centres, "per resonance, where its section's centre sits");
  }
};

// The ANF exported beside the controller (an anf section in the config): the export
// with its count of notches and the files written for it.
struct AnfFilesResult {
  implementation::AnfExport anf;
  std::size_t notches = 0;
  std::vector<std::string> files;

  template <class A>
  void visit(A& a) {
    a("method", anf.method, "the estimator: rlm, sgn or cascaded_rpe (docs/anf.md)");
    a("supervision", anf.options.supervision, "the estimates are clamped into the disturbances' [min, max] (46)");
    a("notches", notches, "frequencies it estimates");
    a("sample_time", anf.options.sample_time, "its sample time, the controller's T", "s");
    a("files", files, "the files written for it");
  }
};

// The export (workflow::ExportRun) with the keys io computes: f_s as a number, the whole
// delay, the sections' coefficients, the state space as rows, the dB of the peaks, 1/||S||,
// the constraints as constraints, the continuous, rounded and ANF parts above.
struct ImplementationResult {
  workflow::ExportRun run;
  double sampling_frequency_hz = 0.0, delay_s = 0.0;
  std::vector<std::vector<double>> sections, delta_sections;
  StateSpaceRows state_space;
  double gdy_peak_db = 0.0, modulus_margin = 0.0;
  std::vector<ConstraintResult> constraints;
  ContinuousLoopResult continuous;
  std::optional<std::optional<double>> minimum_sampling_frequency_hz;
  std::optional<RoundedResult> rounded;
  std::optional<AnfFilesResult> anf;

  template <class A>
  void visit(A& a) {
    a("sampling_frequency_hz", sampling_frequency_hz, "f_s = 1/T", "Hz");
    a("method", run.options.method, "the discretisation: tustin or zoh");
    a("delay_samples", run.controller.delay_samples, "K, the computation delay's whole samples");
    a("delay_s", delay_s, "the whole delay (K + f) T", "s");
    a("compensation", run.controller.compensation, "none or predictor (docs/implementation.md)");
    a("predictor", run.controller.predictor, "the predictor's taps p_0..p_{2N-1} (empty without)");
    a("precision", run.options.precision, "the generated code's arithmetic: double or float");
    a("section_form", run.section_form, "the generated sections: direct or delta (auto decided)");
    a("sample_time", run.controller.sample_time, "T", "s");
    a("sections", sections, "[b0, b1, b2, a1, a2] per resonance: y = b0 x + b1 x1 + b2 x2 - a1 y1 - a2 y2");
    a("delta_sections", delta_sections, "[g0, g1, g2, d1, d2] per resonance, the delta form of the same section");
    a.section("state_space", state_space,
              "the assembled controller, x[k+1] = A x[k] + B v[k], u[k] = C x[k] + D v[k] "
              "(inputs v = (r, y, ..., y^(q-1)); output u)");
    a.section("margins", run.sampled.analysis.margins, "margins of the sampled-data loop L(z) (the keys of margins)");
    a("gdy_peak_db", gdy_peak_db, "||G_d^y||_inf of the sampled-data loop over [0, pi/T]", "dB");
    a("gdy_peak_frequency", run.sampled.analysis.gdy_peak.frequency, "where it peaks", "rad/s");
    a("modulus_margin", modulus_margin, "1/||S||_inf of the sampled-data loop");
    a.section("closed_loop", run.sampled, "the sampled-data closed loop");
    a.list("constraints", constraints, "the constraints of (52) on the sampled-data loop (discrete G_d^y)");
    a.section("continuous", continuous, "the continuous loop, side by side");
    a("requirements_failed", run.degradation.failed, "what the sampled loop fails and the continuous meets");
    a("warnings", run.warnings, "what float coefficients move, and the float ANF");
    a("continuous_rule_sampling_frequency_hz", run.continuous.margins.sampling_frequency_hz,
      "W_c / pi of the continuous loop (null without a gain crossing)", "Hz");
    a.when("minimum_sampling_frequency_hz", minimum_sampling_frequency_hz,
           "the lowest f_s meeting the requirements (--fs auto; null when none up to the top of the scan)", "Hz");
    a.when("search", run.search, "the --fs auto search (absent without it)");
    a.when("rounded", rounded, "precision float: the loop with rounded coefficients (absent with double)");
    a.when("anf", anf, "the ANF of estimation in C (absent without an anf section)");
  }
};
ImplementationResult implementation_result(const workflow::ExportRun& f);

// Warnings where float coefficients move a resonance (centre by > 1e-4 relative) or a
// margin (> 0.1 dB, 0.1 deg) or a constraint value (> 0.1 dB).
std::vector<std::string> float_warnings(const workflow::ExportRun& f);

// The key "implementation" of report.json: write_result(implementation_result(f)).
json implementation_json(const workflow::ExportRun& f);
std::string implementation_markdown(const workflow::ExportRun& f);
std::string implementation_summary(const workflow::ExportRun& f);

// controller.json: sample time, method, delay, precision, the core state space, the
// sections (direct and delta form, with their continuous factors), the reference taps
// and the assembled state space.
// The generated C's section form and the f_hat output rows (core and assembled) too.
json controller_json(const implementation::DiscreteController& c, implementation::Precision precision,
                     implementation::SectionForm form);

// anf.json: the exported estimator (method, supervision, sample time, initial estimates,
// bounds in rad/s and rad/sample, the adaptation parameters, the prefilter's sections).
json anf_json(const implementation::AnfExport& a, implementation::Precision precision);

// anf_vectors.csv: k,v,omega0..omega{N-1},true0..true{N-1} (17 significant digits).
std::string anf_vectors_csv(const implementation::AnfVectors& v);

// test_vectors.csv: signal,k,r,y0..y{q-1},f_hat,u (17 significant digits).
std::string test_vectors_csv(const implementation::TestVectors& v, int q);

}  // namespace rgeso::io
