// Numbers as text: for people (Markdown, stdout, plot labels), for reports (JSON) and
// for CSV files. The one place these rules live.
#pragma once

#include <string>
#include <vector>

#include "io/json_reader.h"

namespace rgeso::io {

// A number for people: printf format, "inf"/"-inf"/"nan" when not finite.
std::string format_number(double x, const char* printf_format = "%.6g");

// Numbers in reports: finite doubles as numbers, non-finite as null.
json number_or_null(double x);

// CSV numbers: full precision ("%.10g"), non-finite as nan / inf / -inf.
std::string csv_number(double x);

// The three finite numbers of "A:B:C" (command-line ranges such as --sweep, --values);
// throws InvalidArgument(field, rule) for anything else (rule: the expected form).
std::vector<double> colon_triple(const std::string& text, const std::string& field, const std::string& rule);

}  // namespace rgeso::io
