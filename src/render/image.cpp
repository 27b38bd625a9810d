#include "discoverage/render/image.hpp"

#include <cctype>
#include <string>

namespace dc::render {

std::optional<ImageFormat> parseImageFormat(std::string_view name) {
  if (name == "png") return ImageFormat::Png;
  if (name == "svg") return ImageFormat::Svg;
  if (name == "pdf") return ImageFormat::Pdf;
  return std::nullopt;
}

std::string_view extension(ImageFormat format) {
  switch (format) {
    case ImageFormat::Png: return "png";
    case ImageFormat::Svg: return "svg";
    case ImageFormat::Pdf: return "pdf";
  }
  return "png";
}

}  // namespace dc::render
