// Nested results a report leaves out, or writes as null, when they are absent, on the
// archives of io/result_fields.h (whose section and list always write their key):
//   optional_section(a, "search", search, "...");     // std::optional<S>: key left out when empty
//   nullable_section(a, "adaptive", adaptive, "...");  // std::optional<S>: null when empty
//   optional_list(a, "changes", changes, "...");       // std::optional<std::vector<S>>: left out when empty
// The docs list the nested keys as for a section or list (the doc says when the key is
// there); the reader fills the optional when the key is in the report (a null object
// reads as S's defaults, an empty list as absent).
#pragma once

#include <optional>
#include <type_traits>
#include <vector>

#include "io/result_fields.h"

namespace rgeso::io {

namespace detail {
// Visited by ResultReader::section only when the key is there: fills the optional then.
template <class S>
struct FillWhenPresent {
  std::optional<S>* target = nullptr;
  template <class A>
  void visit(A& a) {
    target->emplace();
    target->value().visit(a);
  }
};
}  // namespace detail

template <class A, class S>
void optional_section(A& a, const char* key, std::optional<S>& v, const char* doc) {
  if constexpr (std::is_same_v<A, ResultWriter>) {
    if (v) a.section(key, *v, doc);
  } else if constexpr (std::is_same_v<A, ResultDocs>) {
    S d{};
    a.section(key, d, doc);
  } else {
    detail::FillWhenPresent<S> fill{&v};
    a.section(key, fill, doc);
  }
}

template <class A, class S>
void nullable_section(A& a, const char* key, std::optional<S>& v, const char* doc) {
  if constexpr (std::is_same_v<A, ResultWriter>) {
    std::optional<double> null;
    if (v) a.section(key, *v, doc);
    else a(key, null, doc);
  } else {
    optional_section(a, key, v, doc);
  }
}

template <class A, class S>
void optional_list(A& a, const char* key, std::optional<std::vector<S>>& v, const char* doc) {
  if constexpr (std::is_same_v<A, ResultWriter>) {
    if (v) a.list(key, *v, doc);
  } else {
    std::vector<S> items = v.value_or(std::vector<S>{});
    a.list(key, items, doc);
    if (!items.empty()) v = std::move(items);
  }
}

}  // namespace rgeso::io
