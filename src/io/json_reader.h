// Strict reading of JSON values for configs: every error names the JSON pointer of the
// offending key and the rule it breaks (ConfigError -> exit code 2).
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace rgeso::io {

using json = nlohmann::json;

class ConfigError : public std::runtime_error {
 public:
  ConfigError(std::string pointer, const std::string& message)
      : std::runtime_error((pointer.empty() ? std::string("/") : pointer) + ": " + message),
        pointer_(std::move(pointer)),
        rule_(message) {}
  // The RFC 6901 pointer of the offending key ("" = the whole document).
  const std::string& pointer() const { return pointer_; }
  // The rule it breaks (what() is "pointer: rule").
  const std::string& rule() const { return rule_; }

 private:
  std::string pointer_;
  std::string rule_;
};

// The one message of a required key that is absent.
inline ConfigError missing_key(std::string pointer) { return ConfigError(std::move(pointer), "required key is missing"); }

// Limits on a config's text, checked before any JSON value is built (docs/config.md).
// A config is a few kilobytes; these only stop hostile or broken input early.
inline constexpr std::size_t kMaxConfigBytes = 8u << 20;    // 8 MiB
inline constexpr std::size_t kMaxNestingDepth = 64;         // arrays and objects
inline constexpr std::size_t kMaxContainerSize = 100000;    // entries of one array or object
inline constexpr std::size_t kMaxConfigValues = 1000000;    // values in all, containers included

// Parses text as JSON; rejects syntax errors, an empty document, duplicate keys and
// numbers that overflow a double, naming where. Text longer than kMaxConfigBytes,
// nesting deeper than kMaxNestingDepth, an array or object with more than
// kMaxContainerSize entries and more than kMaxConfigValues values in all are rejected
// before the document is built. The whole parse takes time linear in the text.
json parse_json_strict(const std::string& text);

// The text of a message as one line of valid UTF-8: control characters (U+0000..U+001F,
// U+007F) shown as JSON escapes (\n, \r, \t, \u0001), a byte that is not part of
// well-formed UTF-8 as \xff; everything else, UTF-8 included, unchanged. Paths written
// into JSON (a report's "config") go through it too, as the file system may hold any
// bytes and JSON only UTF-8. Its output is a fixed point: escaping it again changes nothing.
std::string escape_control(const std::string& text);

// A JSON pointer as shown in a message: escape_control, with a backslash doubled first so
// that the escapes are unambiguous ("" is shown as "/", the whole document).
std::string display_pointer(const std::string& pointer);

std::string child_pointer(const std::string& parent, const std::string& key);
std::string child_pointer(const std::string& parent, std::size_t index);

double as_number(const json& j, const std::string& ptr);           // finite number
double as_positive(const json& j, const std::string& ptr);         // finite, > 0
long long as_integer(const json& j, const std::string& ptr);       // integer literal
bool as_bool(const json& j, const std::string& ptr);
std::string as_string(const json& j, const std::string& ptr);
std::vector<double> as_number_list(const json& j, const std::string& ptr, bool allow_empty = false);

// Reads the keys of one object; finish() rejects every key that was not read.
class ObjectReader {
 public:
  ObjectReader(const json& j, std::string pointer);
  bool has(const std::string& key) const;
  const json& required(const std::string& key);
  const json* optional(const std::string& key);
  std::string pointer(const std::string& key) const { return child_pointer(ptr_, key); }
  const std::string& pointer() const { return ptr_; }
  void finish() const;

 private:
  const json& j_;
  std::string ptr_;
  std::set<std::string> seen_;
};

}  // namespace rgeso::io
