#pragma once
/// @file
/// `Result<T>`: a value or an `Error`, for parsers and loaders (std::expected is C++23). Exceptions are kept to
/// the boundaries (CLI, file load, socket set-up) and caught in main.

#include <string>
#include <utility>
#include <variant>

#include "fs/common/assert.h"

namespace fs {

/// What went wrong, for a human: `message` says what and, where known, where (`offset` into the input, or a
/// line number folded into the message by the caller).
struct Error {
  std::string message;
  long offset = -1;  ///< byte offset into the parsed input, -1 when not applicable

  std::string to_string() const {
    return offset < 0 ? message : message + " (at byte " + std::to_string(offset) + ")";
  }
};

template <class T>
class [[nodiscard]] Result {
 public:
  Result(T value) : data_(std::move(value)) {}          // NOLINT: implicit on purpose, `return value;`
  Result(Error error) : data_(std::move(error)) {}      // NOLINT: implicit on purpose, `return Error{...};`

  bool ok() const { return data_.index() == 0; }
  explicit operator bool() const { return ok(); }

  const T& value() const& { FS_DEMAND(ok()); return std::get<0>(data_); }
  T& value() & { FS_DEMAND(ok()); return std::get<0>(data_); }
  T&& value() && { FS_DEMAND(ok()); return std::get<0>(std::move(data_)); }
  const T& operator*() const& { return value(); }
  T& operator*() & { return value(); }
  const T* operator->() const { return &value(); }
  T* operator->() { return &value(); }

  const Error& error() const { FS_DEMAND(!ok()); return std::get<1>(data_); }

 private:
  std::variant<T, Error> data_;
};

/// Result of an operation with no value.
struct Ok {};
using Status = Result<Ok>;
inline Status ok_status() { return Ok{}; }

}  // namespace fs
