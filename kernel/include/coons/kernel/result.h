#pragma once
// Result<T>: a value or an Error. The library never throws across its API and never prints.

#include <cassert>
#include <optional>
#include <type_traits>
#include <utility>
#include <variant>

#include "coons/kernel/error.h"

namespace coons {

/// Holds either a T or an Error. Access to the wrong alternative is a precondition
/// violation (asserted in debug builds).
template <typename T>
class [[nodiscard]] Result {
 public:
  Result(T value) : data_(std::move(value)) {}      // NOLINT: implicit by design
  Result(Error error) : data_(std::move(error)) {}  // NOLINT: implicit by design

  bool ok() const { return data_.index() == 0; }
  explicit operator bool() const { return ok(); }

  /// The value. Precondition: ok().
  T& value() & {
    assert(ok());
    return std::get<0>(data_);
  }
  const T& value() const& {
    assert(ok());
    return std::get<0>(data_);
  }
  T&& value() && {
    assert(ok());
    return std::get<0>(std::move(data_));
  }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }
  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }

  /// The error. Precondition: !ok().
  const Error& error() const& {
    assert(!ok());
    return std::get<1>(data_);
  }
  Error&& error() && {
    assert(!ok());
    return std::get<1>(std::move(data_));
  }

 private:
  std::variant<T, Error> data_;
};

/// Result of an operation that returns nothing on success.
template <>
class [[nodiscard]] Result<void> {
 public:
  Result() = default;
  Result(Error error) : error_(std::move(error)) {}  // NOLINT: implicit by design

  bool ok() const { return !error_.has_value(); }
  explicit operator bool() const { return ok(); }
  const Error& error() const& {
    assert(!ok());
    return *error_;
  }
  Error&& error() && {
    assert(!ok());
    return std::move(*error_);
  }

 private:
  std::optional<Error> error_;
};

using Status = Result<void>;

/// Shorthand to build an error result.
inline Error MakeError(ErrorCode code, std::string message) {
  return Error(code, std::move(message));
}

}  // namespace coons

/// Evaluates `expr` (a Result); on error returns that error from the enclosing function.
#define COONS_RETURN_IF_ERROR(expr)                                 \
  do {                                                              \
    auto coonsStatus_ = (expr);                                     \
    if (!coonsStatus_.ok()) return std::move(coonsStatus_).error(); \
  } while (false)

#define COONS_CONCAT_INNER_(a, b) a##b
#define COONS_CONCAT_(a, b) COONS_CONCAT_INNER_(a, b)
/// `COONS_ASSIGN_OR_RETURN(auto x, Foo());` binds the value or returns the error.
#define COONS_ASSIGN_OR_RETURN(lhs, expr)                            \
  auto COONS_CONCAT_(coonsResult_, __LINE__) = (expr);               \
  if (!COONS_CONCAT_(coonsResult_, __LINE__).ok())                   \
    return std::move(COONS_CONCAT_(coonsResult_, __LINE__)).error(); \
  lhs = std::move(COONS_CONCAT_(coonsResult_, __LINE__)).value()
