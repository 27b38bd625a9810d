#pragma once
// PNG decoding through libpng.
//
// Every PNG colour type is accepted and normalised to 8 bits per channel: gray (1, 2, 4, 8, 16
// bit), gray + alpha, RGB, RGBA and palette images. Palettes are expanded to RGB, a tRNS chunk
// becomes an alpha channel, 16-bit samples are scaled to 8 bits, interlacing is undone. Gamma and
// colour-space chunks are ignored (map values are used as stored, like map_server does).

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>

#include "discoverage/io/errors.hpp"
#include "discoverage/io/image.hpp"

namespace dc::io {

/// True when `bytes` start with the 8-byte PNG signature.
bool isPng(std::span<const std::uint8_t> bytes);

/// Decodes a PNG image from memory; `name` is used in error messages. The result has 1 (gray),
/// 2 (gray + alpha), 3 (RGB) or 4 (RGBA) channels. Images with more than kMaxCells pixels are
/// rejected from the header, before any pixel memory is allocated; so is a size `check` refuses
/// (called with the header's size before libpng starts). Throws InputError on any corrupt,
/// truncated or unsupported input.
Image8 decodePng(std::span<const std::uint8_t> bytes, const std::string& name,
                 const SizeCheck& check = {});

/// Reads and decodes the PNG file at `path` (throws InputError naming the path).
Image8 loadPngFile(const std::filesystem::path& path);

}  // namespace dc::io
