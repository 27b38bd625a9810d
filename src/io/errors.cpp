#include "discoverage/io/errors.hpp"

namespace dc::io {
namespace {

std::string formatMessage(const std::string& file, const std::string& message, int line,
                          int column) {
  std::string out = file;
  if (line > 0) {
    out += ':' + std::to_string(line);
    if (column > 0) out += ':' + std::to_string(column);
  }
  out += ": ";
  out += message;
  return out;
}

}  // namespace

InputError::InputError(const std::string& file, const std::string& message, int line, int column)
    : std::runtime_error(formatMessage(file, message, line, column)),
      file_(file),
      message_(message),
      line_(line),
      column_(column) {}

}  // namespace dc::io
