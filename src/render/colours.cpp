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
  // Paul Tol's "muted" qualitative scheme, the nine colours without its pale grey (which would read
  // as unknown space). Source: P. Tol, "Colour Schemes", SRON technical note SRON/EPS/TN/09-002,
  // issue 3.2 (2021), qualitative schemes; https://personal.sron.nl/~pault/. It is built to stay
  // distinct for colour-blind readers and has no orange or black, which are the map's frontier and
  // obstacle colours. Ordered so that small teams get strong colours on white (two-robot figures
  // are common): dark indigo and rose first, the light sand and cyan later, and the three reddish
  // purples (rose, wine, purple) never next to each other.
  static constexpr std::array<std::uint32_t, kRobotColourCount> kMuted{
      0x332288,   // indigo
      0xCC6677,   // rose
      0x44AA99,   // teal
      0xDDCC77,   // sand
      0x882255,   // wine
      0x88CCEE,   // cyan
      0xAA4499,   // purple
      0x117733,   // green
      0x999933};  // olive
  return hexColour(kMuted[static_cast<std::size_t>(index % kRobotColourCount)]);
}

Rgb mix(Rgb base, Rgb tint, double amount) {
  return {base.r + (tint.r - base.r) * amount, base.g + (tint.g - base.g) * amount,
          base.b + (tint.b - base.b) * amount};
}

}  // namespace dc::render
