#pragma once
// Reading whole files into memory, with errors that name the file.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace dc::io {

/// Reads the whole file at `path`. Throws InputError naming the path when the file does not exist,
/// is not a regular file, cannot be read, or is larger than kMaxFileBytes.
std::vector<std::uint8_t> readFileBytes(const std::filesystem::path& path);

/// Same as readFileBytes, as text (no newline translation).
std::string readFileText(const std::filesystem::path& path);

}  // namespace dc::io
