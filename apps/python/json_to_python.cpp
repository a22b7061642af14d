#include "json_to_python.h"

#include <pybind11/numpy.h>

#include <cstdint>

namespace py = pybind11;

namespace rgeso::python {

namespace {

bool is_number(const io::json& j) { return j.is_number(); }  // booleans are not numbers in nlohmann::json

// The row length when j is a non-empty list of numbers (0 otherwise); `integers` is
// cleared when one of them is not an integer.
std::size_t numeric_row(const io::json& j, bool& integers) {
  if (!j.is_array() || j.empty()) return 0;
  for (const auto& e : j) {
    if (!is_number(e)) return 0;
    if (!e.is_number_integer()) integers = false;
  }
  return j.size();
}

// rows x cols of j as a numpy array of T (cols 0: 1-D).
template <class T>
py::array fill(const io::json& j, std::size_t rows, std::size_t cols) {
  if (cols == 0) {
    py::array_t<T> a(static_cast<py::ssize_t>(rows));
    auto v = a.template mutable_unchecked<1>();
    for (std::size_t i = 0; i < rows; ++i) v(static_cast<py::ssize_t>(i)) = j[i].get<T>();
    return std::move(a);
  }
  py::array_t<T> a({static_cast<py::ssize_t>(rows), static_cast<py::ssize_t>(cols)});
  auto v = a.template mutable_unchecked<2>();
  for (std::size_t i = 0; i < rows; ++i)
    for (std::size_t k = 0; k < cols; ++k) v(static_cast<py::ssize_t>(i), static_cast<py::ssize_t>(k)) = j[i][k].get<T>();
  return std::move(a);
}

// j as a numpy array when it is a vector or a matrix of numbers; None otherwise.
py::object as_array(const io::json& j) {
  bool integers = true;
  std::size_t rows = numeric_row(j, integers), cols = 0;
  if (rows == 0) {
    if (!j.is_array() || j.empty()) return py::none();
    cols = numeric_row(j.front(), integers);
    if (cols == 0) return py::none();
    for (const auto& row : j)
      if (numeric_row(row, integers) != cols) return py::none();
    rows = j.size();
  }
  if (integers) return fill<std::int64_t>(j, rows, cols);
  return fill<double>(j, rows, cols);
}

}  // namespace

// Recursive in the depth of the report, which the library writes (a few levels).
py::object json_to_python(const io::json& j) {  // NOLINT(misc-no-recursion)
  switch (j.type()) {
    case io::json::value_t::null: return py::none();
    case io::json::value_t::boolean: return py::bool_(j.get<bool>());
    case io::json::value_t::number_integer: return py::int_(j.get<std::int64_t>());
    case io::json::value_t::number_unsigned: return py::int_(j.get<std::uint64_t>());
    case io::json::value_t::number_float: return py::float_(j.get<double>());
    case io::json::value_t::string: return py::str(j.get<std::string>());
    case io::json::value_t::object: {
      py::dict d;
      for (const auto& [k, v] : j.items()) d[py::str(k)] = json_to_python(v);
      return std::move(d);
    }
    case io::json::value_t::array: {
      py::object a = as_array(j);
      if (!a.is_none()) return a;
      py::list l;
      for (const auto& e : j) l.append(json_to_python(e));
      return std::move(l);
    }
    default: return py::none();  // binary and discarded values do not occur in reports
  }
}

}  // namespace rgeso::python
