// Results declared once, like options (algebra/fields.h): a result struct lists its
// report keys in a visit(), and the archives here write them to report.json, read them
// back (the table reads its point reports so) and make the docs' report-key tables:
//   template <class A> void visit(A& a) {
//     a("phase_margin_deg", phase_margin_deg, "180 + arg L at the crossing", "deg");
//     a.when("index", index, "disturbance, 0-based (per-disturbance constraints only)");
//     a.list("gain_crossings", gain_crossings, "every |L| = 1 crossing");
//     a.section("disk_margin", disk_margin, "the symmetric disk margin");
//   }
// Values: numbers (a non-finite double is null), std::optional<number> (null when
// empty), integers, bools, strings, enums (their to_string names), vectors of numbers or
// strings, complex vectors ([re, im] pairs), JSON as it is (a config embedded), and
// declared structs themselves (an object), so std::optional<S> is null (or, with `when`,
// absent) and std::vector<S> a list of objects. `when` leaves the key out when the
// optional is empty; list and section nest declared structs. Excluding (below) passes a
// declared struct's keys on less some.
#pragma once

#include <complex>
#include <initializer_list>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "io/fields_json.h"
#include "io/format.h"
#include "io/json_reader.h"

namespace rgeso::io {

namespace detail {
template <class T> struct is_complex : std::false_type {};
template <class T> struct is_complex<std::complex<T>> : std::true_type {};
// A declared result struct: one with a visit() template (no archive is instantiated).
struct AnyArchive {};
template <class T, class = void> struct is_declared : std::false_type {};
template <class T>
struct is_declared<T, std::void_t<decltype(std::declval<T&>().visit(std::declval<AnyArchive&>()))>> : std::true_type {};
// The declared struct inside an optional or a vector, if any.
template <class T> struct declared_inner { using type = T; static constexpr const char* suffix = ""; };
template <class T> struct declared_inner<std::optional<T>> : declared_inner<T> {};
template <class T> struct declared_inner<std::vector<T>> { using type = T; static constexpr const char* suffix = "[i]"; };
}  // namespace detail

// Writes every declared key of a result.
class ResultWriter {
 public:
  explicit ResultWriter(json& out) : out_(out) { if (!out_.is_object()) out_ = json::object(); }

  template <class T>
  void operator()(const char* key, const T& v, const char* /*doc*/, const char* /*unit*/ = "") {
    out_[key] = value(v);
  }
  template <class T>
  void when(const char* key, const std::optional<T>& v, const char* /*doc*/, const char* /*unit*/ = "") {
    if (v) out_[key] = value(*v);
  }
  template <class S>
  void section(const char* key, S& sub, const char* /*doc*/) {
    out_[key] = value(sub);  // an object
  }
  template <class S>
  void list(const char* key, std::vector<S>& items, const char* /*doc*/) {
    out_[key] = value(items);  // an array of objects
  }
  template <class S>
  void flatten(S& sub) {
    sub.visit(*this);
  }

  template <class T>
  static json value(const T& v) {
    if constexpr (std::is_same_v<T, json>) {
      return v;
    } else if constexpr (std::is_floating_point_v<T>) {
      return number_or_null(static_cast<double>(v));
    } else if constexpr (std::is_same_v<T, bool> || std::is_integral_v<T> || std::is_same_v<T, std::string>) {
      return v;
    } else if constexpr (std::is_enum_v<T>) {
      return to_string(v);
    } else if constexpr (detail::is_declared<T>::value) {
      json o = json::object();
      ResultWriter w(o);
      const_cast<T&>(v).visit(w);
      return o;
    } else if constexpr (detail::is_optional<T>::value) {
      return v ? value(*v) : json(nullptr);
    } else if constexpr (detail::is_complex<T>::value) {
      return json::array({v.real(), v.imag()});
    } else {
      static_assert(detail::is_vector<T>::value, "a result value is a number, bool, string, enum or a list of them");
      json a = json::array();
      for (const auto& x : v) a.push_back(value(static_cast<typename T::value_type>(x)));
      return a;
    }
  }

 private:
  json& out_;
};

// The declared keys of a result as JSON.
template <class T>
json write_result(const T& r) {
  json out = json::object();
  ResultWriter w(out);
  const_cast<T&>(r).visit(w);  // the writer only reads: visit() is non-const for the readers
  return out;
}

// Reads the declared keys of a report object back into a result. Lenient, as a reader
// of reports must be: an absent key leaves the member as it is, null is NaN for a number
// and empty for an optional, keys the result does not declare are ignored. A value of
// the wrong type throws ConfigError at its pointer.
class ResultReader {
 public:
  ResultReader(const json& j, std::string pointer) : j_(j), pointer_(std::move(pointer)) {}

  template <class T>
  void operator()(const char* key, T& v, const char* /*doc*/, const char* /*unit*/ = "") {
    if (const json* x = find(key)) read(*x, pointer_ + "/" + key, v);
  }
  template <class T>
  void when(const char* key, std::optional<T>& v, const char* doc, const char* unit = "") {
    (*this)(key, v, doc, unit);
  }
  template <class S>
  void section(const char* key, S& sub, const char* /*doc*/) {
    if (const json* x = find(key)) {
      ResultReader r(*x, pointer_ + "/" + key);
      sub.visit(r);
    }
  }
  template <class S>
  void list(const char* key, std::vector<S>& items, const char* /*doc*/) {
    const json* x = find(key);
    if (!x || !x->is_array()) return;
    items.assign(x->size(), S{});
    for (std::size_t i = 0; i < x->size(); ++i) {
      ResultReader r((*x)[i], pointer_ + "/" + key + "/" + std::to_string(i));
      items[i].visit(r);
    }
  }
  template <class S>
  void flatten(S& sub) {
    sub.visit(*this);
  }

 private:
  const json* find(const char* key) const { return j_.is_object() && j_.contains(key) ? &j_.at(key) : nullptr; }

  template <class T>
  static void read(const json& x, const std::string& p, T& v) {
    if constexpr (std::is_same_v<T, json>) {
      v = x;
    } else if constexpr (std::is_floating_point_v<T>) {
      if (x.is_null()) v = std::numeric_limits<T>::quiet_NaN();
      else if (x.is_number()) v = x.get<T>();
      else throw ConfigError(p, "must be a number or null in a report");
    } else if constexpr (detail::is_optional<T>::value) {
      if (x.is_null()) {
        v.reset();
      } else {
        typename T::value_type y{};
        read(x, p, y);
        v = y;
      }
    } else if constexpr (std::is_same_v<T, bool>) {
      if (!x.is_boolean()) throw ConfigError(p, "must be true or false in a report");
      v = x.get<bool>();
    } else if constexpr (std::is_integral_v<T>) {
      if (!x.is_number_integer()) throw ConfigError(p, "must be an integer in a report");
      v = x.get<T>();
    } else if constexpr (std::is_same_v<T, std::string>) {
      if (!x.is_string()) throw ConfigError(p, "must be a string in a report");
      v = x.get<std::string>();
    } else if constexpr (std::is_enum_v<T>) {
      v = parse_enum<T>(x, p);
    } else if constexpr (detail::is_declared<T>::value) {
      if (!x.is_object()) throw ConfigError(p, "must be an object in a report");
      ResultReader r(x, p);
      v.visit(r);
    } else if constexpr (detail::is_complex<T>::value) {
      if (!x.is_array() || x.size() != 2) throw ConfigError(p, "must be a pair [re, im] in a report");
      typename T::value_type re{}, im{};
      read(x[0], p + "/0", re);
      read(x[1], p + "/1", im);
      v = T(re, im);
    } else {
      static_assert(detail::is_vector<T>::value, "a result value is a number, bool, string, enum or a list of them");
      if (!x.is_array()) throw ConfigError(p, "must be an array in a report");
      v.assign(x.size(), typename T::value_type{});
      for (std::size_t i = 0; i < x.size(); ++i) {
        typename T::value_type y{};
        read(x[i], p + "/" + std::to_string(i), y);
        v[i] = y;
      }
    }
  }

  const json& j_;
  std::string pointer_;
};

template <class T>
void read_result(const json& j, const std::string& pointer, T& out) {
  ResultReader r(j, pointer);
  out.visit(r);
}

// An archive that passes every declaration on to `a` but the keys in `skip`: a result
// that writes a declared struct's keys less some (`Excluding<A> e(a, {"k"}); m.visit(e);`).
template <class A>
class Excluding {
 public:
  Excluding(A& a, std::initializer_list<const char*> skip) : a_(a), skip_(skip) {}

  template <class T>
  void operator()(const char* key, T& v, const char* doc, const char* unit = "") {
    if (!skipped(key)) a_(key, v, doc, unit);
  }
  template <class T>
  void when(const char* key, T& v, const char* doc, const char* unit = "") {
    if (!skipped(key)) a_.when(key, v, doc, unit);
  }
  template <class S>
  void section(const char* key, S& sub, const char* doc) {
    if (!skipped(key)) a_.section(key, sub, doc);
  }
  template <class S>
  void list(const char* key, S& items, const char* doc) {
    if (!skipped(key)) a_.list(key, items, doc);
  }
  template <class S>
  void flatten(S& sub) {
    sub.visit(*this);
  }

 private:
  bool skipped(const char* key) const {
    for (const char* k : skip_)
      if (std::string_view(k) == key) return true;
    return false;
  }
  A& a_;
  std::vector<const char*> skip_;
};

// One row of a report-key table.
struct ResultKeyRow {
  std::string key, type, unit, doc;
};

// The rows of a result's declared keys (nested keys dotted, list items as key[i]).
class ResultDocs {
 public:
  ResultDocs(std::vector<ResultKeyRow>& rows, std::string prefix) : rows_(rows), prefix_(std::move(prefix)) {}

  template <class T>
  void operator()(const char* key, T& /*v*/, const char* doc, const char* unit = "") {
    rows_.push_back({path(key), type_name<T>(), unit, doc});
    nested<T>(key);
  }
  template <class T>
  void when(const char* key, std::optional<T>& /*v*/, const char* doc, const char* unit = "") {
    rows_.push_back({path(key), type_name<T>() + " (or absent)", unit, doc});
    nested<T>(key);
  }
  template <class S>
  void section(const char* key, S& /*sub*/, const char* doc) {
    rows_.push_back({path(key), "object", "", doc});
    S d{};
    ResultDocs inner(rows_, path(key));
    d.visit(inner);
  }
  template <class S>
  void list(const char* key, std::vector<S>& /*items*/, const char* doc) {
    rows_.push_back({path(key), "array of objects", "", doc});
    S d{};
    ResultDocs inner(rows_, path(key) + "[i]");
    d.visit(inner);
  }
  template <class S>
  void flatten(S& sub) {
    sub.visit(*this);
  }

 private:
  std::string path(const char* key) const { return prefix_.empty() ? key : prefix_ + "." + key; }

  // The rows of a declared struct held as a value (alone, in an optional or a vector).
  template <class T>
  void nested(const char* key) {
    using D = detail::declared_inner<T>;
    if constexpr (detail::is_declared<typename D::type>::value) {
      typename D::type d{};
      ResultDocs inner(rows_, path(key) + D::suffix);
      d.visit(inner);
    }
  }

  template <class T>
  static std::string type_name() {
    if constexpr (std::is_same_v<T, json>) return "JSON";
    else if constexpr (std::is_floating_point_v<T>) return "number";
    else if constexpr (detail::is_optional<T>::value) return type_name<typename T::value_type>() + " or null";
    else if constexpr (std::is_same_v<T, bool>) return "boolean";
    else if constexpr (std::is_integral_v<T>) return "integer";
    else if constexpr (std::is_same_v<T, std::string>) return "string";
    else if constexpr (std::is_enum_v<T>) return "string";
    else if constexpr (detail::is_declared<T>::value) return "object";
    else if constexpr (detail::is_complex<T>::value) return "[re, im]";
    else return "array of " + type_name<typename T::value_type>();
  }

  std::vector<ResultKeyRow>& rows_;
  std::string prefix_;
};

// The rows of T's declared keys under `prefix` (e.g. "margins").
template <class T>
std::vector<ResultKeyRow> result_keys(const std::string& prefix) {
  std::vector<ResultKeyRow> rows;
  T d{};
  ResultDocs w(rows, prefix);
  d.visit(w);
  return rows;
}

// A Markdown report-key table: | key | type | unit | meaning |.
std::string markdown_result_table(const std::vector<ResultKeyRow>& rows);

}  // namespace rgeso::io
