// Errors in four tiers (design.md §3): CURTAIN_CHECK for invariants (a bug: print and abort),
// VK_CHECK for Vulkan (host/vk), and Result<T> for user-caused failures, which carry a message
// naming the file, the place and the problem; main prints it once and exits non-zero.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <variant>

namespace curtain {

// A user-facing failure: "<where>: <what>", e.g. "scene.json: /camera/fov: expected a number".
struct Error {
  std::string message;
};

inline Error makeError(const std::string& where, const std::string& what) {
  return Error{where.empty() ? what : where + ": " + what};
}

// Either a value or an Error. Deliberately small: value(), error(), ok(), and operator bool.
// [[nodiscard]]: a caller that drops a Result drops its error with it.
template <typename T>
class [[nodiscard]] Result {
 public:
  Result(T value) : state_(std::move(value)) {}
  Result(Error error) : state_(std::move(error)) {}
  bool ok() const { return std::holds_alternative<T>(state_); }
  explicit operator bool() const { return ok(); }
  T& value() & { return std::get<T>(state_); }
  T&& value() && { return std::get<T>(std::move(state_)); }
  const T& value() const& { return std::get<T>(state_); }
  const Error& error() const { return std::get<Error>(state_); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }

 private:
  std::variant<T, Error> state_;
};

// Result<void>: success, or an Error; [[nodiscard]] like Result.
class [[nodiscard]] Status {
 public:
  Status() = default;
  Status(Error error) : error_(std::move(error)) {}
  bool ok() const { return !error_.has_value(); }
  explicit operator bool() const { return ok(); }
  const Error& error() const { return *error_; }

 private:
  std::optional<Error> error_;
};

// Propagate an error from a Result/Status-returning expression.
#define CURTAIN_TRY(expr)                         \
  do {                                            \
    auto&& curtainTryResult_ = (expr);            \
    if (!curtainTryResult_.ok()) return curtainTryResult_.error(); \
  } while (0)

[[noreturn]] inline void checkFailed(const char* file, int line, const std::string& what) {
  std::fprintf(stderr, "%s:%d: internal check failed: %s\n", file, line, what.c_str());
  std::fflush(stderr);
  std::abort();
}

}  // namespace curtain

// Invariant checks: on in every build; they print the expression and both values.
#define CURTAIN_CHECK(cond)                                                  \
  do {                                                                       \
    if (!(cond)) ::curtain::checkFailed(__FILE__, __LINE__, #cond);          \
  } while (0)

#define CURTAIN_CHECK_OP(a, op, b)                                           \
  do {                                                                       \
    auto&& curtainA_ = (a);                                                  \
    auto&& curtainB_ = (b);                                                  \
    if (!(curtainA_ op curtainB_)) {                                         \
      std::ostringstream curtainS_;                                          \
      curtainS_ << #a " " #op " " #b " (" << curtainA_ << " vs " << curtainB_ << ")"; \
      ::curtain::checkFailed(__FILE__, __LINE__, curtainS_.str());           \
    }                                                                        \
  } while (0)
#define CURTAIN_CHECK_EQ(a, b) CURTAIN_CHECK_OP(a, ==, b)
#define CURTAIN_CHECK_LT(a, b) CURTAIN_CHECK_OP(a, <, b)
#define CURTAIN_CHECK_LE(a, b) CURTAIN_CHECK_OP(a, <=, b)
