#pragma once
// Shared by the libFuzzer targets: the input as text, and the one outcome a parser may have
// besides success. Any other exception escapes and libFuzzer reports it as a crash; so do
// sanitizer findings and asserts.

#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

#include "discoverage/io/errors.hpp"

namespace dc::fuzz {

inline std::string_view text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

inline std::span<const std::uint8_t> bytes(const std::uint8_t* data, std::size_t size) { return {data, size}; }

/// Runs `parse`; an InputError (the documented answer to bad input) is fine.
template <class F>
int expectParsedOrInputError(F&& parse) {
  try {
    parse();
  } catch (const io::InputError&) {
  }
  return 0;
}

}  // namespace dc::fuzz
