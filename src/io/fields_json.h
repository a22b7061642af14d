// The archives that turn the options' visit() lists (algebra/fields.h) into JSON: the
// strict reader, the writer, the JSON Schema and the docs' key tables; the one enum
// reader; and the one mapping of a field path to where the user wrote it.
#pragma once

#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <type_traits>
#include <vector>

#include "algebra/errors.h"
#include "algebra/fields.h"
#include "io/json_reader.h"

namespace rgeso::io {

// ---- where a field came from --------------------------------------------------------

// Field-path prefixes whose values did not come from the config key of the same path:
// a command-line flag ("--perturb") or another part of the config ("/disturbances").
using Origins = std::map<std::string, std::string>;

// The one mapping of a field path (algebra/errors.h) to what the user wrote: its JSON
// pointer (dots become slashes: robust.plant_perturbation.fraction ->
// /robust/plant_perturbation/fraction), unless a prefix of it (the longest) is in
// `origins`: a flag origin is returned as it is; a pointer origin takes the prefix's
// place ({"tuning": "/x"}: tuning.starts -> /x/starts).
std::string field_location(const std::string& field, const Origins& origins = {});

// The library's InvalidArgument as a ConfigError at field_location(e.field(), origins).
[[noreturn]] void throw_config_error(const InvalidArgument& e, const Origins& origins = {});

// ---- enums ----------------------------------------------------------------------------

// Every value of an enum that appears in a config or a report, in the order of the
// library's one names table (enum_names(E), found by argument-dependent lookup;
// algebra/enum_names.h); its names are to_string(value).
template <class E>
const std::vector<E>& enum_values() {
  static const std::vector<E> values = [] {
    std::vector<E> v;
    for (const auto& entry : enum_names(E{})) v.push_back(entry.first);
    return v;
  }();
  return values;
}

template <class E>
std::string enum_names(const char* quote = "\"") {
  std::string s;
  for (E v : enum_values<E>()) s += (s.empty() ? "" : ", ") + std::string(quote) + to_string(v) + quote;
  return s;
}

// The one enum reader: a string naming a value of E, else ConfigError at ptr.
template <class E>
E parse_enum(const json& j, const std::string& ptr) {
  const std::string s = as_string(j, ptr);
  for (E v : enum_values<E>())
    if (to_string(v) == s) return v;
  throw ConfigError(ptr, "must be one of " + enum_names<E>() + ", got \"" + s + "\"");
}

namespace detail {
template <class T> struct is_optional : std::false_type {};
template <class T> struct is_optional<std::optional<T>> : std::true_type {};
template <class T> struct is_vector : std::false_type {};
template <class T> struct is_vector<std::vector<T>> : std::true_type {};
template <class T>
constexpr bool is_number_v = std::is_arithmetic_v<T> && !std::is_same_v<T, bool>;
}  // namespace detail

// ---- reader ---------------------------------------------------------------------------

// Reads the declared keys of one JSON object into a struct: unknown keys, wrong types and
// values breaking a rule are ConfigError naming the pointer. Absent keys keep the
// struct's value (its default). Call finish() after visit() to reject unknown keys.
class FieldReader {
 public:
  // `scalars` (optional) collects the pointers of per-disturbance entries given as one number.
  FieldReader(const json& j, const std::string& pointer, std::set<std::string>* scalars = nullptr)
      : obj_(j, pointer), scalars_(scalars) {}
  void finish() const { obj_.finish(); }

  template <class T>
  void operator()(const char* key, T& v, const char* /*doc*/, const char* /*unit*/ = "", const Rule& rule = {}) {
    if (const json* x = find(key, rule)) read(*x, obj_.pointer(key), v, rule);
  }
  // A number applies to every disturbance: stored as a single value, expanded by the caller.
  void per_disturbance(const char* key, std::vector<double>& v, const char* doc, const char* unit = "",
                       const Rule& rule = {}) {
    const json* x = find(key, rule);
    if (!x) return;
    if (x->is_number()) {
      double one = 0.0;
      read(*x, obj_.pointer(key), one, rule);
      v = {one};
      if (scalars_) scalars_->insert(obj_.pointer(key));
    } else if (x->is_array() && x->empty()) {
      // An empty list would read as the key's absence (the schema's minItems 1).
      throw ConfigError(obj_.pointer(key), "must not be empty (one number, or one per disturbance)");
    } else {
      (*this)(key, v, doc, unit, rule);
    }
  }
  template <class T>
  void section(const char* key, T& sub, const char* /*doc*/, const Rule& rule = {}) {
    const json* x = find(key, rule);
    if (!x) return;
    if constexpr (detail::is_optional<T>::value) {
      sub.emplace();
      nested(*x, obj_.pointer(key), *sub);
    } else {
      nested(*x, obj_.pointer(key), sub);
    }
  }
  template <class F>
  void group(const char* key, const char* /*doc*/, F&& body) {
    if (const json* x = obj_.optional(key)) {
      FieldReader inner(*x, obj_.pointer(key), scalars_);
      body(inner);
      inner.finish();
    }
  }
  template <class T>
  void flatten(T& sub) { sub.visit(*this); }
  // A section read by its own parser later (its JSON kept as given; S declares its keys).
  template <class S>
  void opaque(const char* key, json& v, const char* /*doc*/) {
    if (const json* x = obj_.optional(key)) v = *x;
  }
  template <class T>
  void list(const char* key, std::vector<T>& items, const char* /*doc*/, const Rule& rule = {}) {
    const json* x = find(key, rule);
    if (!x) return;
    const std::string p = obj_.pointer(key);
    if (!x->is_array()) throw ConfigError(p, "must be an array, got " + std::string(x->type_name()));
    if (rule.is_non_empty && x->empty()) throw ConfigError(p, "must not be empty");
    items.assign(x->size(), T{});
    for (std::size_t i = 0; i < x->size(); ++i) nested((*x)[i], child_pointer(p, i), items[i]);
  }

 private:
  const json* find(const char* key, const Rule& rule) { return rule.is_required ? &obj_.required(key) : obj_.optional(key); }

  template <class T>
  void nested(const json& j, const std::string& ptr, T& sub) {
    FieldReader inner(j, ptr, scalars_);
    sub.visit(inner);
    inner.finish();
  }
  // The declared rule, checked by Rule::check (the one place), reported at ptr.
  static void check(const std::string& ptr, double v, const Rule& rule) {
    try {
      rule.check(ptr, v);
    } catch (const InvalidArgument& e) {
      throw ConfigError(ptr, e.rule());
    }
  }
  template <class T>
  static void read(const json& j, const std::string& ptr, T& v, const Rule& rule) {
    if constexpr (std::is_same_v<T, bool>) {
      v = as_bool(j, ptr);
    } else if constexpr (std::is_floating_point_v<T>) {
      if (j.is_null() && rule.infinite_ok) {
        v = std::numeric_limits<T>::infinity();
        return;
      }
      if (j.is_array() && rule.identity_ok) {  // c I written out: the rule applies to c
        v = scaled_identity(j, ptr);
        check(child_pointer(child_pointer(ptr, 0), 0), v, rule);
        return;
      }
      v = as_number(j, ptr);
      check(ptr, v, rule);
    } else if constexpr (std::is_integral_v<T>) {
      const long long x = as_integer(j, ptr);
      check(ptr, static_cast<double>(x), rule);
      if ((std::is_unsigned_v<T> && x < 0) ||
          static_cast<unsigned long long>(x < 0 ? 0 : x) > static_cast<unsigned long long>(std::numeric_limits<T>::max()) ||
          (std::is_signed_v<T> && x < static_cast<long long>(std::numeric_limits<T>::min())))
        throw ConfigError(ptr, "is out of range for this option, got " + j.dump());
      v = static_cast<T>(x);
    } else if constexpr (std::is_enum_v<T>) {
      v = parse_enum<T>(j, ptr);
    } else if constexpr (std::is_same_v<T, std::string>) {
      v = as_string(j, ptr);
    } else if constexpr (detail::is_optional<T>::value) {
      typename T::value_type x{};
      read(j, ptr, x, rule);
      v = x;
    } else if constexpr (detail::is_vector<T>::value) {
      using E = typename T::value_type;
      if constexpr (std::is_same_v<E, bool>) {
        if (j.is_boolean()) {
          v = {j.get<bool>()};
          return;
        }
      }
      if (!j.is_array()) throw ConfigError(ptr, "must be an array, got " + std::string(j.type_name()));
      if (rule.is_non_empty && j.empty()) throw ConfigError(ptr, "must not be empty");
      if constexpr (std::is_floating_point_v<E>) {
        if (rule.column_ok && !j.empty() && j[0].is_array()) {  // n x 1: each row one number
          T out;
          for (std::size_t i = 0; i < j.size(); ++i) {
            const std::string row = child_pointer(ptr, i);
            if (!j[i].is_array() || j[i].size() != 1)
              throw ConfigError(row, "must be a row of one number (the matrix is n x 1, a list of rows like [[1], [0]]), got " +
                                         (j[i].is_array() ? std::to_string(j[i].size()) + " numbers" : j[i].dump()));
            E x{};
            read(j[i][0], child_pointer(row, 0), x, rule);
            out.push_back(x);
          }
          v = std::move(out);
          return;
        }
      }
      T out;
      for (std::size_t i = 0; i < j.size(); ++i) {
        E x{};
        read(j[i], child_pointer(ptr, i), x, rule);
        if (rule.is_distinct)
          for (const E& y : out)
            if (y == x) throw ConfigError(child_pointer(ptr, i), "repeats an earlier element");
        out.push_back(x);
      }
      v = std::move(out);
    } else {
      static_assert(sizeof(T) == 0, "FieldReader: unsupported field type");
    }
  }

  // c of a square matrix written as c I (Rule::identity_form): ConfigError at the first
  // entry that breaks the form (not square, an off-diagonal entry not 0, a diagonal
  // entry other than the first).
  static double scaled_identity(const json& j, const std::string& ptr);

  ObjectReader obj_;
  std::set<std::string>* scalars_;
};

// Reads a whole section (null -> defaults) into T with visit().
template <class T>
void read_fields(const json& j, const std::string& pointer, T& out) {
  if (j.is_null()) return;
  FieldReader r(j, pointer);
  out.visit(r);
  r.finish();
}

// A section read into T's defaults (null: the defaults).
template <class T>
T read_section(const json& j, const std::string& pointer) {
  T out;
  read_fields(j, pointer, out);
  return out;
}

// ---- writer ---------------------------------------------------------------------------

// Writes every declared field (absent optionals are left out; +-infinity is null).
class FieldWriter {
 public:
  explicit FieldWriter(json& out) : out_(out) { if (!out_.is_object()) out_ = json::object(); }

  template <class T>
  void operator()(const char* key, const T& v, const char* /*doc*/, const char* /*unit*/ = "", const Rule& rule = {}) {
    if constexpr (detail::is_vector<T>::value) {
      if (rule.is_non_empty && v.empty()) return;  // an empty list that must not be empty is absent
    }
    if constexpr (detail::is_optional<T>::value) {
      if (v) out_[key] = value(*v);
    } else {
      out_[key] = value(v);
    }
  }
  void per_disturbance(const char* key, const std::vector<double>& v, const char* doc, const char* unit = "",
                       const Rule& rule = {}) {
    if (!v.empty()) (*this)(key, v, doc, unit, rule);
  }
  template <class T>
  void section(const char* key, T& sub, const char* /*doc*/, const Rule& = {}) {
    if constexpr (detail::is_optional<T>::value) {
      if (sub) nested(key, *sub);
    } else {
      nested(key, sub);
    }
  }
  template <class F>
  void group(const char* key, const char* /*doc*/, F&& body) {
    FieldWriter inner(out_[key]);
    body(inner);
  }
  template <class T>
  void flatten(T& sub) { sub.visit(*this); }
  template <class S>
  void opaque(const char* key, const json& v, const char* /*doc*/) {
    if (!v.is_null()) out_[key] = v;
  }
  template <class T>
  void list(const char* key, std::vector<T>& items, const char* /*doc*/, const Rule& = {}) {
    json a = json::array();
    for (T& x : items) {
      json o = json::object();
      FieldWriter w(o);
      x.visit(w);
      a.push_back(o);
    }
    out_[key] = a;
  }

  template <class T>
  static json value(const T& v) {
    if constexpr (std::is_floating_point_v<T>) {
      return std::isfinite(v) ? json(v) : json(nullptr);
    } else if constexpr (std::is_enum_v<T>) {
      return to_string(v);
    } else if constexpr (detail::is_vector<T>::value) {
      json a = json::array();
      for (const auto& x : v) a.push_back(value(static_cast<typename T::value_type>(x)));
      return a;
    } else {
      return json(v);
    }
  }

 private:
  template <class T>
  void nested(const char* key, T& sub) {
    FieldWriter inner(out_[key]);
    sub.visit(inner);
  }
  json& out_;
};

template <class T>
json write_fields(const T& options) {
  json out = json::object();
  FieldWriter w(out);
  const_cast<T&>(options).visit(w);
  return out;
}

// ---- JSON Schema and docs tables ------------------------------------------------------

// One declared key, flattened for a docs table: `key` is dotted below the section.
struct KeyRow {
  std::string key, type, default_value, unit, doc;
};

// The JSON Schema (draft 2020-12) of one object's declared keys, built from a
// default-constructed T (its values are the defaults).
class SchemaWriter {
 public:
  explicit SchemaWriter(json& schema, std::vector<KeyRow>* rows = nullptr, std::string prefix = "");

  template <class T>
  void operator()(const char* key, const T& v, const char* doc, const char* unit = "", const Rule& rule = {}) {
    json s = type_schema<T>(rule);
    // A default the rule does not allow means "absent" (derived from other keys).
    bool has_default = !detail::is_optional<T>::value;
    if constexpr (detail::is_number_v<T>) has_default = rule.holds(static_cast<double>(v));
    if constexpr (detail::is_vector<T>::value) has_default = !(rule.is_non_empty && v.empty());
    if constexpr (std::is_same_v<T, std::string>) has_default = !v.empty();
    if constexpr (!detail::is_optional<T>::value) {
      if (has_default) s["default"] = FieldWriter::value(v);
    }
    add(key, s, doc, unit, rule, has_default ? default_text(v) : "none", type_text<T>(rule));
  }
  void per_disturbance(const char* key, const std::vector<double>& v, const char* doc, const char* unit = "",
                       const Rule& rule = {});
  template <class T>
  void section(const char* key, T& sub, const char* doc, const Rule& rule = {}) {
    json s;
    if constexpr (detail::is_optional<T>::value) {
      typename T::value_type d{};
      SchemaWriter inner(s, rows_, field_path(prefix_, key));
      d.visit(inner);
    } else {
      SchemaWriter inner(s, rows_, field_path(prefix_, key));
      sub.visit(inner);
    }
    add_object(key, s, doc, rule);
  }
  template <class F>
  void group(const char* key, const char* doc, F&& body) {
    json s;
    SchemaWriter inner(s, rows_, field_path(prefix_, key));
    body(inner);
    add_object(key, s, doc, Rule{});
  }
  template <class T>
  void flatten(T& sub) { sub.visit(*this); }
  template <class S>
  void opaque(const char* key, const json& /*v*/, const char* doc) {
    json s;
    S d{};
    SchemaWriter inner(s);
    d.visit(inner);
    add_object(key, s, doc, Rule{});
    if (rows_) rows_->push_back({field_path(prefix_, key), "object", "none", "", doc});
  }
  template <class T>
  void list(const char* key, std::vector<T>& /*items*/, const char* doc, const Rule& rule = {}) {
    json item;
    T d{};
    SchemaWriter inner(item, rows_, field_path(prefix_, key) + "[i]");
    d.visit(inner);
    json s = {{"type", "array"}, {"items", item}};
    if (rule.is_non_empty) s["minItems"] = 1;
    add_object(key, s, doc, rule);
  }
  // A key whose schema is given (a section declared elsewhere).
  void add_object(const char* key, json s, const char* doc, const Rule& rule);

 private:
  void add(const char* key, json s, const char* doc, const char* unit, const Rule& rule, const std::string& def,
           const std::string& type);
  static json number_schema(bool integer, const Rule& rule);
  static std::string rule_text(const Rule& rule);

  template <class T>
  static json type_schema(const Rule& rule) {
    if constexpr (std::is_same_v<T, bool>) {
      return {{"type", "boolean"}};
    } else if constexpr (std::is_floating_point_v<T>) {
      json s = number_schema(false, rule);
      if (rule.infinite_ok) s["type"] = json::array({"number", "null"});
      if (rule.identity_ok)
        return {{"oneOf", json::array({s, json{{"type", "array"},
                                              {"minItems", 1},
                                              {"items", {{"type", "array"}, {"minItems", 1}, {"items", s}}}}})}};
      return s;
    } else if constexpr (std::is_integral_v<T>) {
      Rule r = rule;
      if (std::is_unsigned_v<T> && !(r.lo >= 0)) r.lo = 0;
      return number_schema(true, r);
    } else if constexpr (std::is_enum_v<T>) {
      json e = json::array();
      for (T x : enum_values<T>()) e.push_back(to_string(x));
      return {{"type", "string"}, {"enum", e}};
    } else if constexpr (std::is_same_v<T, std::string>) {
      return {{"type", "string"}};
    } else if constexpr (detail::is_optional<T>::value) {
      return type_schema<typename T::value_type>(rule);
    } else if constexpr (detail::is_vector<T>::value) {
      Rule element = rule;
      element.is_non_empty = element.is_distinct = false;
      json s = {{"type", "array"}, {"items", type_schema<typename T::value_type>(element)}};
      if (rule.is_non_empty) s["minItems"] = 1;
      if (rule.is_distinct) s["uniqueItems"] = true;
      if constexpr (std::is_same_v<typename T::value_type, bool>)
        return {{"oneOf", json::array({json{{"type", "boolean"}}, s})}};
      if (rule.column_ok) {
        // The column form's items, built key by key: clang 14 leaks the nodes of the braced
        // form {{..}, {"items", s["items"]}} assigned here (LeakSanitizer, not GCC's).
        json column = {{"type", "array"}, {"minItems", 1}, {"maxItems", 1}};
        column["items"] = s["items"];
        json rows = s;
        rows["items"] = std::move(column);
        rows.erase("uniqueItems");
        return {{"oneOf", json::array({s, rows})}};
      }
      return s;
    }
  }
  template <class T>
  static std::string type_text(const Rule& rule) {
    if constexpr (std::is_same_v<T, bool>) {
      return "bool";
    } else if constexpr (std::is_floating_point_v<T>) {
      return "number" + rule_text(rule) + (rule.identity_ok ? ", or a square matrix equal to it times I" : "");
    } else if constexpr (std::is_integral_v<T>) {
      return "integer" + rule_text(rule);
    } else if constexpr (std::is_enum_v<T>) {
      return enum_names<T>("`");
    } else if constexpr (std::is_same_v<T, std::string>) {
      return "string";
    } else if constexpr (detail::is_optional<T>::value) {
      return type_text<typename T::value_type>(rule);
    } else {
      Rule element = rule;
      element.is_non_empty = element.is_distinct = false;
      std::string t = "list of " + type_text<typename T::value_type>(element);
      if constexpr (std::is_same_v<typename T::value_type, bool>) t = "bool or " + t;
      if (rule.is_non_empty) t += ", non-empty";
      if (rule.is_distinct) t += ", distinct";
      if (rule.column_ok) t += ", or rows of one number (n x 1)";
      return t;
    }
  }
  template <class T>
  static std::string default_text(const T& v) {
    if constexpr (detail::is_optional<T>::value) {
      return v ? default_text(*v) : "none";
    } else {
      const json j = FieldWriter::value(v);
      if (j.is_string()) return "`" + j.get<std::string>() + "`";
      if (j.is_number_float()) return format_value(j.get<double>());
      if (j.is_array()) {
        std::string s;
        for (const json& x : j) s += (s.empty() ? "" : ", ") + (x.is_number_float() ? format_value(x.get<double>()) : x.dump());
        return "[" + s + "]";
      }
      return j.dump();
    }
  }

  json& schema_;
  std::vector<KeyRow>* rows_;
  std::string prefix_;
};

// The schema object of a default-constructed T; `rows` (optional) gets its docs table rows.
template <class T>
json schema_of(std::vector<KeyRow>* rows = nullptr) {
  json s;
  T d{};
  SchemaWriter w(s, rows);
  d.visit(w);
  return s;
}

// A Markdown key table: | key | type | default | unit | meaning |.
std::string markdown_key_table(const std::vector<KeyRow>& rows);

}  // namespace rgeso::io
