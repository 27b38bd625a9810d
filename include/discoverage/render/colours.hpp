#pragma once
// Every colour of the pictures, in one place (the render layer is the only code that knows colours).
//
// Map cells follow the paper's pictures: unknown grey, explored free white, frontier orange,
// obstacles black. Cells that are not part of the environment (Truth::Void, ROS "unknown" 205) are a
// darker grey than unknown cells, so that "not yet seen" and "not there" stay distinguishable.
// Robots use Paul Tol's colour-blind-safe "muted" qualitative scheme without its pale grey (which
// would read as unknown space): indigo, rose, teal, sand, wine, cyan, purple, green, olive,
// repeating after nine robots. Any two differ by at least 20 CIELAB units (ΔE*ab), and by at least
// 15 as seen with protanopia, deuteranopia or tritanopia (Machado et al. 2009 simulation); each
// differs from every map colour by at least 20 (tests/render/colours_test.cpp checks all three).

#include <cstdint>

namespace dc::render {

/// sRGB colour, components in [0, 1].
struct Rgb {
  double r = 0.0;
  double g = 0.0;
  double b = 0.0;
  friend bool operator==(const Rgb&, const Rgb&) = default;
};

/// 0xRRGGBB -> Rgb.
constexpr Rgb hexColour(std::uint32_t rgb) {
  return {((rgb >> 16) & 0xFF) / 255.0, ((rgb >> 8) & 0xFF) / 255.0, (rgb & 0xFF) / 255.0};
}
/// Rgb -> 0xRRGGBB (components rounded to the nearest 8-bit value).
std::uint32_t toHex(Rgb c);

namespace colours {
inline constexpr std::uint32_t kUnknown = 0xBEBEBE;   ///< not yet sensed
inline constexpr std::uint32_t kFree = 0xFFFFFF;      ///< explored free space
inline constexpr std::uint32_t kFrontier = 0xFF8C00;  ///< frontier cells (dark orange)
inline constexpr std::uint32_t kObstacle = 0x000000;  ///< sensed obstacles
inline constexpr std::uint32_t kVoid = 0x6E6E6E;      ///< outside the environment
inline constexpr std::uint32_t kBackground = 0xFFFFFF;  ///< margins and plot background
inline constexpr std::uint32_t kInk = 0x222222;       ///< text, axes, scale bar
inline constexpr std::uint32_t kGridLine = 0xE3E3E3;  ///< plot grid
inline constexpr std::uint32_t kOptimum = 0x555555;   ///< theoretical optimum line
inline constexpr std::uint32_t kLink = 0x0072B2;      ///< communication links (Okabe-Ito blue)
}  // namespace colours

/// Number of distinct robot colours before they repeat.
inline constexpr int kRobotColourCount = 9;
/// Colour of robot (or series) `index` >= 0; repeats every kRobotColourCount.
Rgb robotColour(int index);

/// `base` tinted toward `tint` by `amount` in [0, 1] (0 = base, 1 = tint).
Rgb mix(Rgb base, Rgb tint, double amount);

}  // namespace dc::render
