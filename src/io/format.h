// Numbers as text: for people (Markdown, stdout, plot labels), for reports (JSON) and
// for CSV files. The one place these rules live.
#pragma once

#include <string>

#include "io/json_reader.h"

namespace rgeso::io {

// A number for people: printf format, "inf"/"-inf"/"nan" when not finite.
std::string format_number(double x, const char* printf_format = "%.6g");

// Numbers in reports: finite doubles as numbers, non-finite as null.
json number_or_null(double x);

// CSV numbers: full precision ("%.10g"), non-finite as nan / inf / -inf.
std::string csv_number(double x);

}  // namespace rgeso::io
