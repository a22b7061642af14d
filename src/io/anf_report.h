// The report of `rgeso-tune anf` (docs/anf.md): the report JSON (key "anf"), a Markdown
// summary, CSV tables and, among the files, the SVG plots of the traced estimates
// (Fig. 11-like, drawn by io/plots.h). Strings only; the app writes the files. Units:
// rad/s, s, dB as in docs/anf.md; non-finite numbers are written as null.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "estimation/monte_carlo.h"
#include "io/json_reader.h"

namespace rgeso::io {

// The value of the report key "anf": parameters, `results` (Table 2), `tracking`
// (Table 3) and `requirement` (estimation/requirement.h).
json anf_json(const estimation::CampaignOptions& options, const estimation::CampaignResult& result);

// report.md body and the stdout summary.
std::string anf_markdown(const std::string& title, const estimation::CampaignOptions& options,
                         const estimation::CampaignResult& result);
std::string anf_summary(const estimation::CampaignResult& result);

// Extra output files: anf_results.csv (Table 2), anf_tracking.csv (Table 3),
// anf_traces.csv (estimates over time, one run per method) and the plots
// anf_trace_<method>.svg (io/plots.h).
std::map<std::string, std::string> anf_files(const estimation::CampaignResult& result);

// anf_traces.csv alone.
std::string anf_traces_csv(const estimation::CampaignResult& result);

}  // namespace rgeso::io
