#pragma once
// PGM (portable graymap) decoding and encoding, 8-bit only.
//
// Accepted: "P5" (binary) and "P2" (ASCII) with `#` comments anywhere in the header (and, for P2,
// between pixel values), width and height >= 1 with width * height <= kMaxCells, maxval 1..255.
// Values are rescaled to 0..255 when maxval != 255 (rounded to nearest). The pixel data must hold
// exactly width * height values, each <= maxval. 16-bit PGM (maxval > 255) is rejected.

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "discoverage/io/errors.hpp"
#include "discoverage/io/image.hpp"

namespace dc::io {

/// Decodes a PGM image from memory; `name` is used in error messages. Returns a 1-channel image.
/// Throws InputError (with the header line where it applies) on any malformed input.
/// `check` sees the declared size before the pixels are allocated or read (and may refuse it).
Image8 decodePgm(std::span<const std::uint8_t> bytes, const std::string& name,
                 const SizeCheck& check = {});

/// Reads and decodes the PGM file at `path` (throws InputError naming the path).
Image8 loadPgmFile(const std::filesystem::path& path);

/// Encodes a 1-channel image as binary PGM (P5, maxval 255). Asserts image.channels == 1.
std::vector<std::uint8_t> encodePgm(const Image8& image);

}  // namespace dc::io
