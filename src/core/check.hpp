#pragma once
/// NAVBED_CHECK: the channel for broken invariants (bugs), always on, in every build type.
/// Bad user input is never checked with it: that is InputError (error.hpp).
///
///   NAVBED_CHECK(i < n, i, n);   // throws CheckError "src/x.cpp:12: check failed: i < n [i, n = 7, 5]"

#include <sstream>
#include <stdexcept>
#include <string>

namespace navbed {

/// Thrown when an internal invariant does not hold. Caught only by the CLI's last-resort
/// handler (exit 3, "internal error") and by tests that provoke it on purpose.
class CheckError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

namespace internal {

inline void AppendValues(std::ostringstream&) {}
template <typename T, typename... Rest>
void AppendValues(std::ostringstream& out, const T& first, const Rest&... rest) {
  out << first;
  if constexpr (sizeof...(rest) > 0) {
    out << ", ";
    AppendValues(out, rest...);
  }
}

template <typename... Values>
[[noreturn]] void FailCheck(const char* file, int line, const char* condition, const char* names,
                            const Values&... values) {
  std::ostringstream out;
  out << file << ":" << line << ": check failed: " << condition;
  if constexpr (sizeof...(values) > 0) {
    out << " [" << names << " = ";
    AppendValues(out, values...);
    out << "]";
  }
  throw CheckError(out.str());
}

}  // namespace internal
}  // namespace navbed

#define NAVBED_CHECK(condition, ...)                                                          \
  do {                                                                                        \
    if (!(condition)) {                                                                       \
      ::navbed::internal::FailCheck(__FILE__, __LINE__, #condition, #__VA_ARGS__ __VA_OPT__(, ) \
                                        __VA_ARGS__);                                         \
    }                                                                                         \
  } while (false)
