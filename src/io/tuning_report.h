// The report keys of `tune` and `compare`: `tuning`, `realisation` (Theorem 1
// (11)-(12)) and `comparison`. Strings and JSON values only; the app writes the files.
#pragma once

#include <string>

#include "comparison/geso.h"
#include "io/json_reader.h"
#include "tuning/options.h"
#include "tuning/realisation.h"
#include "tuning/tune.h"

namespace rgeso::io {

// Report key `tuning`: status, message, solver, effort, the global phase and every
// local attempt with its Ipopt code.
json tuning_json(const tuning::Result& r, const tuning::TuningOptions& o);

// Report key `realisation`: A_z, B_1z, B_2z, C_z, D_1z, alpha, beta, A_M, B_1M, B_2M, L_M
// (matrices as lists of rows), and the observer input y^(d).
json realisation_json(const RgesoRealisation& r);

// Report key `comparison`: one object per observer (GESO_1..4, RGESO).
json comparison_json(const comparison::CompareResult& c);

// What the tuner's message says beyond its status: tuning::Result::message without a
// leading "<status>: " (the message names the status itself, and people should read
// it once).
std::string tuning_outcome(const tuning::Result& r);

// The stdout line "tuning <status>: <outcome>\n".
std::string tuning_summary(const tuning::Result& r);

// Markdown sections for report.md ("Status: **<status>**: <outcome>.").
std::string tuning_markdown(const tuning::Result& r);
std::string comparison_markdown(const comparison::CompareResult& c);

// The stdout table of `compare`: one line per observer (omega_o, GM, PM, t_m, W_c,
// f_s, |G_n^u| at 1e4 rad/s).
std::string comparison_summary(const comparison::CompareResult& c);

}  // namespace rgeso::io
