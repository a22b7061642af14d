// Helpers every test program may use. Depends on GoogleTest and the standard library
// only (no project header), so each area's test program links only its own area;
// helpers that need the observer (the VCM of the paper) are in vcm_fixture.h.
//
//   Close(actual, expected, rel, abs_floor)  the one comparison: relative with an
//                                            absolute floor, printing both sides
//   test_seed(fallback)                      seed of a randomised test (RGESO_TEST_SEED)
//   test_count(fallback)                     size of a randomised test (RGESO_TEST_COUNT)
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <complex>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>

namespace rgeso::test {

namespace detail {

// |a - b| <= max(abs_floor, rel * max(|a|, |b|)): the tolerance is relative to the larger
// magnitude and never below abs_floor (for values that should be 0, or whose rounding
// error scales with something other than their own size).
template <typename T>
::testing::AssertionResult close(const T& actual, const T& expected, double rel, double abs_floor) {
  const double diff = std::abs(actual - expected);
  const double tol = std::max(abs_floor, rel * std::max(std::abs(actual), std::abs(expected)));
  if (diff <= tol) return ::testing::AssertionSuccess();
  std::ostringstream o;
  o.precision(17);
  o << "actual " << actual << " vs expected " << expected << ": |diff| " << diff << " > tolerance " << tol << " (rel "
    << rel << ", floor " << abs_floor << ")";
  return ::testing::AssertionFailure() << o.str();
}

// Unsigned integer from the environment variable `name`; nullopt when unset. A value
// that is not a whole unsigned number throws (the test fails naming the variable).
inline std::optional<std::uint64_t> unsigned_from_environment(const char* name) {
  const char* s = std::getenv(name);
  if (s == nullptr) return std::nullopt;
  errno = 0;
  char* end = nullptr;
  const unsigned long long v = std::strtoull(s, &end, 10);
  if (*s == '\0' || *s == '-' || *end != '\0' || errno == ERANGE)
    throw std::invalid_argument(std::string(name) + "='" + s + "' is not an unsigned integer");
  return static_cast<std::uint64_t>(v);
}

}  // namespace detail

// EXPECT_TRUE(Close(actual, expected, rel, abs_floor)).
inline ::testing::AssertionResult Close(double actual, double expected, double rel, double abs_floor = 0.0) {
  return detail::close(actual, expected, rel, abs_floor);
}
inline ::testing::AssertionResult Close(std::complex<double> actual, std::complex<double> expected, double rel,
                                        double abs_floor = 0.0) {
  return detail::close(actual, expected, rel, abs_floor);
}

// The seed of a randomised test: RGESO_TEST_SEED when set (read once per program),
// otherwise the test's own `fallback`. Printed, with the test's name, so a failure can
// be replayed with RGESO_TEST_SEED=<seed>.
inline std::uint64_t test_seed(std::uint64_t fallback) {
  static const std::optional<std::uint64_t> from_env = detail::unsigned_from_environment("RGESO_TEST_SEED");
  const std::uint64_t seed = from_env.value_or(fallback);
  const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::printf("[     SEED ] %s.%s: %llu (%s)\n", info ? info->test_suite_name() : "?", info ? info->name() : "?",
              static_cast<unsigned long long>(seed), from_env ? "from RGESO_TEST_SEED" : "default; RGESO_TEST_SEED overrides");
  ::testing::Test::RecordProperty("seed", std::to_string(seed));
  return seed;
}

// The number of random cases: RGESO_TEST_COUNT when set (read once), else `fallback`.
inline int test_count(int fallback) {
  static const std::optional<std::uint64_t> from_env = detail::unsigned_from_environment("RGESO_TEST_COUNT");
  return from_env ? static_cast<int>(std::min<std::uint64_t>(*from_env, 1000000)) : fallback;
}

}  // namespace rgeso::test
