// Declared option fields: the rule a field obeys, and the checker that turns an options
// struct's visit() list into its validate().
//
// Every options struct lists its fields once, Drake-Serialize style:
//   template <class Archive> void visit(Archive& a) {
//     a("starts", starts, "Ipopt solves, from the best polished points", "", in(1, 1000));
//     a.section("prefilter", prefilter, "band-pass before the ANF");
//   }
// An archive implements: operator()(key, member, doc, unit, rule) for numbers, bools,
// enums, strings and vectors of them; section(key, sub, doc) for a nested struct (or an
// std::optional of one); group(key, doc, body) for a nested object whose members live in
// the enclosing struct (rule: required or not); flatten(sub) for a struct whose fields
// sit at this level;
// list(key, items, doc) for an array of structs; per_disturbance(key, v, doc, unit, rule)
// for a list given as one number or one value per disturbance. The reader, writer, JSON
// Schema and docs tables of src/io and FieldChecker below are such archives, so keys,
// docs and ranges live in one place. Field paths follow algebra/errors.h.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "algebra/errors.h"

namespace rgeso {

// The values a numeric field (or each element of a numeric list) may take, and the
// presence rules of any field.
struct Rule {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false, hi_open = false;
  bool infinite_ok = false;  // +-infinity allowed (written as null in JSON)
  bool is_required = false;  // the key must be present
  bool is_non_empty = false; // a list needs at least one element
  bool is_distinct = false;  // a list must not repeat an element
  bool column_ok = false;    // a list of numbers may also be written as rows of one number (n x 1)
  bool identity_ok = false;  // a number c may also be written as a square matrix equal to c I
  const char* extra = "";    // appended to the rule text, e.g. "0 = automatic"

  Rule required() const { Rule r = *this; r.is_required = true; return r; }
  Rule non_empty() const { Rule r = *this; r.is_non_empty = true; return r; }
  Rule distinct() const { Rule r = *this; r.is_distinct = true; return r; }
  Rule infinity_allowed() const { Rule r = *this; r.infinite_ok = true; return r; }
  Rule note(const char* text) const { Rule r = *this; r.extra = text; return r; }
  Rule column_form() const { Rule r = *this; r.column_ok = true; return r; }
  Rule identity_form() const { Rule r = *this; r.identity_ok = true; return r; }

  bool bounded() const { return std::isfinite(lo) || std::isfinite(hi); }
  bool holds(double v) const {
    if (std::isnan(v)) return false;
    if (std::isinf(v)) return infinite_ok && (v > 0 ? !std::isfinite(hi) : !std::isfinite(lo));
    return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
  }
  // "must be in [1, 1000]", "must be > 0", "must be finite".
  std::string text() const {
    std::string t;
    if (std::isfinite(lo) && std::isfinite(hi))
      t = "must be in " + std::string(lo_open ? "(" : "[") + format_value(lo) + ", " + format_value(hi) + (hi_open ? ")" : "]");
    else if (lo == 0.0 && lo_open) t = "must be positive";
    else if (std::isfinite(lo)) t = std::string("must be ") + (lo_open ? "> " : ">= ") + format_value(lo);
    else if (std::isfinite(hi)) t = std::string("must be ") + (hi_open ? "< " : "<= ") + format_value(hi);
    else t = "must be finite";
    if (*extra) t += std::string(" (") + extra + ")";
    return t;
  }
  // Throws InvalidArgument(field, "<text>, got <v>") unless v holds.
  void check(const std::string& field, double v) const {
    if (!holds(v)) throw InvalidArgument(field, text() + ", got " + format_value(v));
  }
};

inline Rule any_value() { return {}; }
inline Rule at_least(double lo) { Rule r; r.lo = lo; return r; }
inline Rule above(double lo) { Rule r; r.lo = lo; r.lo_open = true; return r; }
inline Rule in(double lo, double hi) { Rule r; r.lo = lo; r.hi = hi; return r; }             // [lo, hi]
inline Rule in_right_open(double lo, double hi) { Rule r = in(lo, hi); r.hi_open = true; return r; }  // [lo, hi)
inline Rule in_left_open(double lo, double hi) { Rule r = in(lo, hi); r.lo_open = true; return r; }   // (lo, hi]
inline Rule in_open(double lo, double hi) { Rule r = in(lo, hi); r.lo_open = r.hi_open = true; return r; }  // (lo, hi)

// The archive behind validate(): checks every declared numeric field against its rule
// and the list rules, naming the field by its path below `root`.
class FieldChecker {
 public:
  explicit FieldChecker(std::string root) : path_(std::move(root)) {}

  template <class T>
  void operator()(const char* key, const T& v, const char* /*doc*/, const char* /*unit*/ = "", const Rule& rule = {}) {
    check(field_path(path_, key), v, rule);
  }
  template <class T>
  void per_disturbance(const char* key, const std::vector<T>& v, const char* doc, const char* unit = "", const Rule& rule = {}) {
    (*this)(key, v, doc, unit, rule);
  }
  template <class T>
  void section(const char* key, T& sub, const char* /*doc*/, const Rule& = {}) {
    if constexpr (is_optional<T>::value) {
      if (sub) nested(key, *sub);
    } else {
      nested(key, sub);
    }
  }
  template <class F>
  void group(const char* key, const char* /*doc*/, F&& body) {
    FieldChecker inner(field_path(path_, key));
    body(inner);
  }
  template <class T>
  void flatten(T& sub) { sub.visit(*this); }
  template <class T>
  void list(const char* key, std::vector<T>& items, const char* /*doc*/, const Rule& rule = {}) {
    const std::string p = field_path(path_, key);
    if (rule.is_non_empty && items.empty()) throw InvalidArgument(p, "must not be empty");
    for (std::size_t i = 0; i < items.size(); ++i) {
      FieldChecker inner(field_path(p, i));
      items[i].visit(inner);
    }
  }

 private:
  template <class T> struct is_optional : std::false_type {};
  template <class T> struct is_optional<std::optional<T>> : std::true_type {};
  template <class T> struct is_vector : std::false_type {};
  template <class T> struct is_vector<std::vector<T>> : std::true_type {};

  template <class T>
  void nested(const char* key, T& sub) {
    FieldChecker inner(field_path(path_, key));
    sub.visit(inner);
  }
  template <class T>
  static void check(const std::string& field, const T& v, const Rule& rule) {
    if constexpr (std::is_arithmetic_v<T> && !std::is_same_v<T, bool>) {
      rule.check(field, static_cast<double>(v));
    } else if constexpr (is_optional<T>::value) {
      if (v) check(field, *v, rule);
    } else if constexpr (is_vector<T>::value) {
      if (rule.is_non_empty && v.empty()) throw InvalidArgument(field, "must not be empty");
      for (std::size_t i = 0; i < v.size(); ++i) {
        if constexpr (std::is_arithmetic_v<typename T::value_type> && !std::is_same_v<typename T::value_type, bool>)
          rule.check(field_path(field, i), static_cast<double>(v[i]));
        if (rule.is_distinct)
          for (std::size_t j = 0; j < i; ++j)
            if (v[j] == v[i]) throw InvalidArgument(field_path(field, i), "repeats an earlier element");
      }
    }
    // enums, strings, bools: their type is the rule (the readers check it).
  }

  std::string path_;
};

// validate() of a struct with visit(): every declared rule, fields named below `root`.
template <class T>
void check_fields(const T& options, const std::string& root) {
  FieldChecker c(root);
  const_cast<T&>(options).visit(c);
}

}  // namespace rgeso
