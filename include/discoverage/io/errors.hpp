#pragma once
// Exceptions thrown at the io boundary and the size limits that guard every loader.

#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>

namespace dc::io {

/// Largest map or image accepted by any loader, in cells (pixels): 2^28 (268 million cells,
/// e.g. 16384 x 16384). Declared sizes above this are rejected before anything is allocated.
inline constexpr std::int64_t kMaxCells = std::int64_t{1} << 28;

/// Called by a loader with the declared width and height [cells] of a map or image, after the
/// kMaxCells check and before any cell or pixel memory is allocated or any pixel decoded; it may
/// throw InputError to refuse the size (apps refuse a map a run on which would not fit in the
/// memory budget, include/discoverage/io/memory_budget.hpp). Empty: no check.
using SizeCheck = std::function<void(std::int64_t width, std::int64_t height)>;

/// Largest file any loader reads [bytes]: 1 GiB.
inline constexpr std::int64_t kMaxFileBytes = std::int64_t{1} << 30;

/// A file could not be read or does not hold what was expected. The message has the form
/// "file:line:column: what was expected" (line and column 1-based and left out when they do not
/// apply), so it can be shown to the user as is. Loaders never return a half-loaded result: they
/// either return a complete value or throw this.
class InputError : public std::runtime_error {
 public:
  /// `file` is the display name of the input (usually its path); line/column 0 = not applicable.
  InputError(const std::string& file, const std::string& message, int line = 0, int column = 0);

  const std::string& file() const { return file_; }
  const std::string& message() const { return message_; }  ///< without the file and line
  int line() const { return line_; }      ///< 1-based, 0 when not applicable
  int column() const { return column_; }  ///< 1-based, 0 when not applicable

 private:
  std::string file_;
  std::string message_;
  int line_;
  int column_;
};

/// A file could not be written (the message names the file and the system error). Because every
/// write is atomic (see atomic_file.hpp), the previous content of the target is then untouched.
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace dc::io
