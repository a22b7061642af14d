#include "io/format.h"

#include "algebra/errors.h"

#include <cmath>
#include <cstdio>

namespace rgeso::io {

std::string format_number(double x, const char* printf_format) {
  if (!std::isfinite(x)) return x > 0 ? "inf" : (x < 0 ? "-inf" : "nan");
  char b[64];
  std::snprintf(b, sizeof b, printf_format, x);
  return b;
}

json number_or_null(double x) { return std::isfinite(x) ? json(x) : json(nullptr); }

std::string csv_number(double x) { return format_number(x, "%.10g"); }

std::vector<double> colon_triple(const std::string& text, const std::string& field, const std::string& rule) {
  std::vector<double> part;
  std::size_t start = 0;
  for (int i = 0; i < 3; ++i) {
    const std::size_t colon = text.find(':', start);
    if ((i < 2) != (colon != std::string::npos)) throw InvalidArgument(field, rule);
    const std::string tok = text.substr(start, i < 2 ? colon - start : std::string::npos);
    std::size_t used = 0;
    double x = 0.0;
    try {
      x = std::stod(tok, &used);
    } catch (const std::exception&) {
      throw InvalidArgument(field, rule);
    }
    if (tok.empty() || used != tok.size() || !std::isfinite(x)) throw InvalidArgument(field, rule);
    part.push_back(x);
    start = colon + 1;
  }
  return part;
}

}  // namespace rgeso::io
