#include "discoverage/io/pgm.hpp"

#include <cassert>

#include "discoverage/io/errors.hpp"
#include "discoverage/io/read_file.hpp"

namespace dc::io {
namespace {

bool isSpace(std::uint8_t c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f';
}
bool isDigit(std::uint8_t c) { return c >= '0' && c <= '9'; }

std::string describe(std::uint8_t c) {
  if (c >= 0x20 && c < 0x7f) return std::string("'") + static_cast<char>(c) + "'";
  return "byte " + std::to_string(c);
}

// Walks the header (and P2 body) keeping the line number for error messages.
class Cursor {
 public:
  Cursor(std::span<const std::uint8_t> bytes, const std::string& name)
      : bytes_(bytes), name_(name) {}

  bool atEnd() const { return pos_ >= bytes_.size(); }
  std::size_t pos() const { return pos_; }
  int line() const { return line_; }
  std::uint8_t peek() const { return bytes_[pos_]; }
  void advance() {
    if (bytes_[pos_] == '\n') ++line_;
    ++pos_;
  }

  void skipSpaceAndComments() {
    while (!atEnd()) {
      if (isSpace(peek())) {
        advance();
      } else if (peek() == '#') {
        while (!atEnd() && peek() != '\n') advance();
      } else {
        break;
      }
    }
  }

  /// Reads a decimal integer in [0, max]; `what` names the field in messages.
  std::int64_t readUnsigned(const std::string& what, std::int64_t max) {
    skipSpaceAndComments();
    if (atEnd()) fail("unexpected end of file, expected " + what);
    if (!isDigit(peek()))
      fail("expected " + what + " (a non-negative decimal integer), got " + describe(peek()));
    std::int64_t value = 0;
    while (!atEnd() && isDigit(peek())) {
      value = value * 10 + (peek() - '0');
      if (value > max) fail(what + " is too large (limit " + std::to_string(max) + ")");
      advance();
    }
    if (!atEnd() && !isSpace(peek()) && peek() != '#')
      fail("expected whitespace after " + what + ", got " + describe(peek()));
    return value;
  }

  [[noreturn]] void fail(const std::string& message) const {
    throw InputError(name_, message, line_);
  }

 private:
  std::span<const std::uint8_t> bytes_;
  const std::string& name_;
  std::size_t pos_ = 0;
  int line_ = 1;
};

std::uint8_t rescale(std::int64_t v, std::int64_t maxval) {
  return static_cast<std::uint8_t>((v * 255 + maxval / 2) / maxval);
}

}  // namespace

Image8 decodePgm(std::span<const std::uint8_t> bytes, const std::string& name,
                 const SizeCheck& check) {
  if (bytes.size() < 2 || bytes[0] != 'P' || (bytes[1] != '5' && bytes[1] != '2')) {
    std::string got = bytes.size() >= 2 ? describe(bytes[0]) + " " + describe(bytes[1]) : "end of file";
    throw InputError(name, "bad PGM magic: expected \"P5\" (binary) or \"P2\" (ASCII) graymap, got " +
                               got,
                     1);
  }
  const bool binary = bytes[1] == '5';
  Cursor cur(bytes, name);
  cur.advance();
  cur.advance();
  if (!cur.atEnd() && !isSpace(cur.peek()) && cur.peek() != '#')
    cur.fail("expected whitespace after the PGM magic, got " + describe(cur.peek()));

  const std::int64_t width = cur.readUnsigned("width", kMaxCells);
  const std::int64_t height = cur.readUnsigned("height", kMaxCells);
  if (width == 0 || height == 0)
    cur.fail("image size " + std::to_string(width) + " x " + std::to_string(height) +
             " is empty; width and height must be at least 1");
  if (width * height > kMaxCells)
    cur.fail("image size " + std::to_string(width) + " x " + std::to_string(height) +
             " exceeds the limit of " + std::to_string(kMaxCells) + " pixels");
  if (check) check(width, height);
  const std::int64_t maxval = cur.readUnsigned("maxval", 65535);
  if (maxval < 1 || maxval > 255)
    cur.fail("maxval " + std::to_string(maxval) +
             " out of range: only 8-bit PGM with maxval 1..255 is supported");

  const auto count = static_cast<std::size_t>(width * height);
  Image8 image;
  image.width = static_cast<int>(width);
  image.height = static_cast<int>(height);
  image.channels = 1;

  if (binary) {
    // Exactly one whitespace byte separates maxval from the raster.
    if (cur.atEnd()) cur.fail("truncated pixel data: header ends before the raster");
    if (!isSpace(cur.peek())) cur.fail("expected one whitespace byte after maxval");
    cur.advance();
    const std::size_t available = bytes.size() - cur.pos();
    const std::string header_size = std::to_string(width) + " x " + std::to_string(height) + " = " +
                                    std::to_string(count) + " bytes";
    if (available < count)
      throw InputError(name, "truncated pixel data: header says " + header_size + ", file has " +
                                 std::to_string(available));
    if (available > count)
      throw InputError(name, "pixel data is longer than the header's width x height (" +
                                 header_size + ", file has " + std::to_string(available) +
                                 "): width/height mismatch?");
    image.pixels.assign(bytes.begin() + static_cast<std::ptrdiff_t>(cur.pos()), bytes.end());
    for (std::size_t i = 0; i < count; ++i) {
      const std::uint8_t v = image.pixels[i];
      if (v > maxval)
        throw InputError(name, "pixel value " + std::to_string(v) + " at row " +
                                   std::to_string(i / width + 1) + ", column " +
                                   std::to_string(i % width + 1) + " exceeds maxval " +
                                   std::to_string(maxval));
      if (maxval != 255) image.pixels[i] = rescale(v, maxval);
    }
    return image;
  }

  image.pixels.resize(count);
  for (std::size_t i = 0; i < count; ++i) {
    cur.skipSpaceAndComments();
    if (cur.atEnd())
      cur.fail("truncated pixel data: header says " + std::to_string(width) + " x " +
               std::to_string(height) + " = " + std::to_string(count) + " values, found " +
               std::to_string(i));
    const std::int64_t v = cur.readUnsigned("pixel value", 1'000'000);
    if (v > maxval)
      cur.fail("pixel value " + std::to_string(v) + " exceeds maxval " + std::to_string(maxval));
    image.pixels[i] = maxval == 255 ? static_cast<std::uint8_t>(v) : rescale(v, maxval);
  }
  cur.skipSpaceAndComments();
  if (!cur.atEnd())
    cur.fail("more pixel values than the header's " + std::to_string(width) + " x " +
             std::to_string(height) + ": width/height mismatch?");
  return image;
}

Image8 loadPgmFile(const std::filesystem::path& path) {
  return decodePgm(readFileBytes(path), path.string());
}

std::vector<std::uint8_t> encodePgm(const Image8& image) {
  assert(image.channels == 1);
  assert(image.pixels.size() == static_cast<std::size_t>(image.width) * image.height);
  const std::string header =
      "P5\n" + std::to_string(image.width) + " " + std::to_string(image.height) + "\n255\n";
  std::vector<std::uint8_t> out(header.begin(), header.end());
  out.insert(out.end(), image.pixels.begin(), image.pixels.end());
  return out;
}

}  // namespace dc::io
