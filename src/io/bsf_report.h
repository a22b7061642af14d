// The report of `rgeso-tune bsf` (docs/bsf.md, docs/report.md): the value of the report
// key "bsf", the Markdown and the stdout summary. Polynomials in ascending powers of
// z^-1, frequencies in rad/s, dB = 20 log10 |.|, non-finite numbers as null.
#pragma once

#include <string>

#include "bsf/analysis.h"
#include "bsf/design.h"
#include "io/json_reader.h"

namespace rgeso::io {

// Report key "bsf" of a design and the analysis of its (direct) controller.
json bsf_json(const bsf::Design& d, const bsf::Analysis& a);

// The Sylvester solve of one Bezout equation: method, dimension, residual, conditioning.
json bezout_json(const bsf::BezoutSolution& b, int paper_size);

std::string bsf_markdown(const std::string& title, const bsf::Design& d, const bsf::Analysis& a);
std::string bsf_summary(const bsf::Design& d, const bsf::Analysis& a);

}  // namespace rgeso::io
