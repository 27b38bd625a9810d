#include "discoverage/io/png.hpp"

#include <png.h>

#include <csetjmp>
#include <cstring>
#include <vector>

#include "discoverage/io/errors.hpp"
#include "discoverage/io/read_file.hpp"

namespace dc::io {
namespace {

// libpng reports errors by longjmp. To keep that well-defined in C++, everything that must survive
// the jump lives in this context object owned by the caller of the setjmp frame; the setjmp frame
// itself holds only trivially destructible locals.
struct PngContext {
  std::span<const std::uint8_t> bytes;
  std::size_t read_pos = 0;
  char error[256] = {};
  bool too_large = false;
  png_uint_32 width = 0;
  png_uint_32 height = 0;
  int channels = 0;
  std::vector<std::uint8_t>* pixels = nullptr;
  std::vector<png_bytep>* rows = nullptr;
};

void onError(png_structp png, png_const_charp message) {
  auto* ctx = static_cast<PngContext*>(png_get_error_ptr(png));
  std::strncpy(ctx->error, message, sizeof(ctx->error) - 1);
  png_longjmp(png, 1);
}

void onWarning(png_structp, png_const_charp) {}  // warnings (e.g. bad CRC in ancillary chunks) are not fatal

void readFromMemory(png_structp png, png_bytep out, png_size_t length) {
  auto* ctx = static_cast<PngContext*>(png_get_io_ptr(png));
  if (length > ctx->bytes.size() - ctx->read_pos) png_error(png, "truncated PNG data");
  std::memcpy(out, ctx->bytes.data() + ctx->read_pos, length);
  ctx->read_pos += length;
}

// Owns the libpng structures so they are released on every exit path, including exceptions
// (e.g. std::bad_alloc) thrown while the setjmp frame is not active.
struct PngReader {
  png_structp png = nullptr;
  png_infop info = nullptr;
  ~PngReader() { png_destroy_read_struct(&png, info ? &info : nullptr, nullptr); }
};

// Returns false with ctx.error set when libpng fails.
bool decodeInto(PngReader& reader, PngContext& ctx) {
  png_structp png = reader.png;
  png_infop info = reader.info;
  if (setjmp(png_jmpbuf(png))) return false;

  png_set_read_fn(png, &ctx, readFromMemory);
  // Rejects absurd dimensions inside png_read_info, before any row memory exists.
  png_set_user_limits(png, 1u << 24, 1u << 24);
  png_read_info(png, info);

  const png_uint_32 w = png_get_image_width(png, info);
  const png_uint_32 h = png_get_image_height(png, info);
  if (static_cast<std::uint64_t>(w) * h > static_cast<std::uint64_t>(kMaxCells)) {
    ctx.width = w;
    ctx.height = h;
    ctx.too_large = true;
    return false;
  }
  const int color_type = png_get_color_type(png, info);
  const int bit_depth = png_get_bit_depth(png, info);
  if (color_type == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
  if (color_type == PNG_COLOR_TYPE_GRAY && bit_depth < 8) png_set_expand_gray_1_2_4_to_8(png);
  if (png_get_valid(png, info, PNG_INFO_tRNS)) png_set_tRNS_to_alpha(png);
  if (bit_depth == 16) png_set_scale_16(png);
  png_set_interlace_handling(png);
  png_read_update_info(png, info);

  const int channels = png_get_channels(png, info);
  const png_size_t row_bytes = png_get_rowbytes(png, info);
  if (png_get_bit_depth(png, info) != 8 || channels < 1 || channels > 4 ||
      row_bytes != static_cast<png_size_t>(w) * static_cast<png_size_t>(channels))
    png_error(png, "unsupported PNG pixel layout after conversion to 8 bits");

  ctx.width = w;
  ctx.height = h;
  ctx.channels = channels;
  ctx.pixels->resize(static_cast<std::size_t>(row_bytes) * h);
  ctx.rows->resize(h);
  for (png_uint_32 y = 0; y < h; ++y) (*ctx.rows)[y] = ctx.pixels->data() + y * row_bytes;
  png_read_image(png, ctx.rows->data());
  png_read_end(png, nullptr);
  return true;
}

}  // namespace

bool isPng(std::span<const std::uint8_t> bytes) {
  return bytes.size() >= 8 && png_sig_cmp(bytes.data(), 0, 8) == 0;
}

Image8 decodePng(std::span<const std::uint8_t> bytes, const std::string& name,
                 const SizeCheck& check) {
  if (!isPng(bytes)) throw InputError(name, "not a PNG file (bad signature)");
  // IHDR must be the first chunk; checking its size here rejects huge images even when the file
  // is cut short before libpng would look at the dimensions.
  if (bytes.size() >= 24 && std::memcmp(bytes.data() + 12, "IHDR", 4) == 0) {
    auto be32 = [&](std::size_t at) {
      return (std::uint64_t{bytes[at]} << 24) | (std::uint64_t{bytes[at + 1]} << 16) |
             (std::uint64_t{bytes[at + 2]} << 8) | std::uint64_t{bytes[at + 3]};
    };
    const std::uint64_t w = be32(16), h = be32(20);
    if (w * h > static_cast<std::uint64_t>(kMaxCells))
      throw InputError(name, "image size " + std::to_string(w) + " x " + std::to_string(h) +
                                 " exceeds the limit of " + std::to_string(kMaxCells) + " pixels");
    if (check) check(static_cast<std::int64_t>(w), static_cast<std::int64_t>(h));
  } else {
    // Without IHDR first libpng rejects the file before reading any pixel.
  }
  std::vector<std::uint8_t> pixels;
  std::vector<png_bytep> rows;
  PngContext ctx;
  ctx.bytes = bytes;
  ctx.pixels = &pixels;
  ctx.rows = &rows;

  PngReader reader;
  reader.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &ctx, onError, onWarning);
  if (reader.png) reader.info = png_create_info_struct(reader.png);
  if (!reader.png || !reader.info) throw InputError(name, "cannot initialise libpng");

  if (!decodeInto(reader, ctx)) {
    if (ctx.too_large)
      throw InputError(name, "image size " + std::to_string(ctx.width) + " x " +
                                 std::to_string(ctx.height) + " exceeds the limit of " +
                                 std::to_string(kMaxCells) + " pixels");
    throw InputError(name, std::string("invalid PNG: ") + ctx.error);
  }
  Image8 image;
  image.width = static_cast<int>(ctx.width);
  image.height = static_cast<int>(ctx.height);
  image.channels = ctx.channels;
  image.pixels = std::move(pixels);
  return image;
}

Image8 loadPngFile(const std::filesystem::path& path) {
  return decodePng(readFileBytes(path), path.string());
}

}  // namespace dc::io
