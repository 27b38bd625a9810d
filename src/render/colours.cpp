#include "discoverage/render/colours.hpp"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>

namespace dc::render {

std::uint32_t toHex(Rgb c) {
  auto byte = [](double v) {
    return static_cast<std::uint32_t>(std::lround(std::clamp(v, 0.0, 1.0) * 255.0));
  };
  return (byte(c.r) << 16) | (byte(c.g) << 8) | byte(c.b);
}

Rgb robotColour(int index) {
  assert(index >= 0);
  // Paul Tol, "bright" qualitative scheme (colour-blind safe), grey left out.
  static constexpr std::array<std::uint32_t, kRobotColourCount> kBright{
      0x4477AA, 0xEE6677, 0x228833, 0xAA3377, 0x66CCEE, 0xCCBB44};
  return hexColour(kBright[static_cast<std::size_t>(index % kRobotColourCount)]);
}

Rgb mix(Rgb base, Rgb tint, double amount) {
  return {base.r + (tint.r - base.r) * amount, base.g + (tint.g - base.g) * amount,
          base.b + (tint.b - base.b) * amount};
}

}  // namespace dc::render
