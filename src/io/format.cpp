#include "io/format.h"

#include <cmath>
#include <cstdio>

namespace rgeso::io {

std::string format_number(double x, const char* f) {
  if (!std::isfinite(x)) return x > 0 ? "inf" : (x < 0 ? "-inf" : "nan");
  char b[64];
  std::snprintf(b, sizeof b, f, x);
  return b;
}

json number_or_null(double x) { return std::isfinite(x) ? json(x) : json(nullptr); }

std::string csv_number(double x) { return format_number(x, "%.10g"); }

}  // namespace rgeso::io
