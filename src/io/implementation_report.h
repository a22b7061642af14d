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
#include "io/json_reader.h"
#include "workflow/export_run.h"

namespace rgeso::io {

// Warnings where float coefficients move a resonance (centre by > 1e-4 relative) or a
// margin (> 0.1 dB, 0.1 deg) or a constraint value (> 0.1 dB).
std::vector<std::string> float_warnings(const workflow::ExportRun& f);

// The key "implementation" of report.json (contract keys plus continuous, degradation,
// requirements_failed, delta_sections, rounded, section_form, anf, warnings).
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
