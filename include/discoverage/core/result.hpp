#pragma once
// Expected outcomes that can fail: a value or an Error, never an empty string meaning success.
//
//   Result<std::unique_ptr<Simulation>> made = makeSimulation(truth, config);
//   if (!made) { std::cerr << made.error().message << '\n'; return 2; }
//   Simulation& sim = *made.value();
//
// Contract violations (calling value() on an error) assert; exceptions are for the io/app boundary.

#include <cassert>
#include <optional>
#include <string>
#include <utility>
#include <variant>

namespace dc {

/// What went wrong, in words a user can act on.
struct Error {
  /// The setting, input or stage the message is about, e.g. "configuration", "strategy",
  /// "starts"; lets an application prefix a file or flag name. May be empty.
  std::string where;
  /// The message itself, naming the offending setting and value.
  std::string message;
};

/// Either a T or an Error.
template <class T>
class [[nodiscard]] Result {
 public:
  Result(T value) : state_(std::move(value)) {}  // NOLINT(google-explicit-constructor)
  Result(Error error) : state_(std::move(error)) {}  // NOLINT(google-explicit-constructor)

  bool ok() const { return state_.index() == 0; }
  explicit operator bool() const { return ok(); }

  T& value() & {
    assert(ok());
    return std::get<0>(state_);
  }
  const T& value() const& {
    assert(ok());
    return std::get<0>(state_);
  }
  T&& value() && {
    assert(ok());
    return std::get<0>(std::move(state_));
  }
  const Error& error() const {
    assert(!ok());
    return std::get<1>(state_);
  }

 private:
  std::variant<T, Error> state_;
};

/// Success without a value, or an Error.
template <>
class [[nodiscard]] Result<void> {
 public:
  Result() = default;
  Result(Error error) : error_(std::move(error)) {}  // NOLINT(google-explicit-constructor)

  bool ok() const { return !error_.has_value(); }
  explicit operator bool() const { return ok(); }
  const Error& error() const {
    assert(!ok());
    return *error_;
  }

 private:
  std::optional<Error> error_;
};

using Status = Result<void>;

}  // namespace dc
