#include "discoverage/render/colours.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

namespace dc::render {
namespace {

// Naive references: sRGB -> linear -> CIE XYZ (D65) -> CIELAB, and the colour-vision-deficiency
// simulation of Machado, Oliveira & Fernandes (2009), severity 1, on linear RGB.
using Vec3 = std::array<double, 3>;
using Mat3 = std::array<Vec3, 3>;

double toLinear(double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); }

Vec3 linearRgb(Rgb c) { return {toLinear(c.r), toLinear(c.g), toLinear(c.b)}; }

Vec3 lab(Vec3 lin) {
  const double x = (0.4124 * lin[0] + 0.3576 * lin[1] + 0.1805 * lin[2]) / 0.95047;
  const double y = 0.2126 * lin[0] + 0.7152 * lin[1] + 0.0722 * lin[2];
  const double z = (0.0193 * lin[0] + 0.1192 * lin[1] + 0.9505 * lin[2]) / 1.08883;
  auto f = [](double t) { return t > 216.0 / 24389.0 ? std::cbrt(t) : (24389.0 / 27.0 * t + 16.0) / 116.0; };
  return {116.0 * f(y) - 16.0, 500.0 * (f(x) - f(y)), 200.0 * (f(y) - f(z))};
}

double deltaE(Vec3 a, Vec3 b) {
  return std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
}

Vec3 simulate(const Mat3& m, Vec3 lin) {
  Vec3 out{};
  for (int i = 0; i < 3; ++i)
    out[i] = std::clamp(m[i][0] * lin[0] + m[i][1] * lin[1] + m[i][2] * lin[2], 0.0, 1.0);
  return out;
}

const std::array<std::pair<const char*, Mat3>, 3> kDeficiencies{{
    {"protanopia", {{{0.152286, 1.052583, -0.204868}, {0.114503, 0.786281, 0.099216}, {-0.003882, -0.048116, 1.051998}}}},
    {"deuteranopia", {{{0.367322, 0.860646, -0.227968}, {0.280085, 0.672501, 0.047413}, {-0.011820, 0.042940, 0.968881}}}},
    {"tritanopia", {{{1.255528, -0.076749, -0.178779}, {-0.078411, 0.930809, 0.147602}, {0.004733, 0.691367, 0.303900}}}},
}};

TEST(Colours, AtLeastEightRobotsBeforeTheColoursRepeat) {
  EXPECT_GE(kRobotColourCount, 8);
  EXPECT_EQ(robotColour(0), robotColour(kRobotColourCount));
  EXPECT_EQ(robotColour(3), robotColour(3 + 2 * kRobotColourCount));
}

TEST(Colours, RobotColoursArePairwiseApartAlsoForColourBlindEyes) {
  for (int a = 0; a < kRobotColourCount; ++a)
    for (int b = a + 1; b < kRobotColourCount; ++b) {
      const Vec3 la = linearRgb(robotColour(a)), lb = linearRgb(robotColour(b));
      EXPECT_GE(deltaE(lab(la), lab(lb)), 20.0) << "robots " << a << " and " << b;
      for (const auto& [name, m] : kDeficiencies)
        EXPECT_GE(deltaE(lab(simulate(m, la)), lab(simulate(m, lb))), 15.0)
            << "robots " << a << " and " << b << " with " << name;
    }
}

TEST(Colours, RobotColoursStandOutFromTheMapColours) {
  for (const std::uint32_t map : {colours::kUnknown, colours::kFree, colours::kFrontier,
                                  colours::kObstacle, colours::kVoid})
    for (int r = 0; r < kRobotColourCount; ++r)
      EXPECT_GE(deltaE(lab(linearRgb(robotColour(r))), lab(linearRgb(hexColour(map)))), 20.0)
          << "robot " << r << " against map colour " << std::hex << map;
}

TEST(Colours, HexRoundTrip) {
  for (int r = 0; r < kRobotColourCount; ++r) EXPECT_EQ(hexColour(toHex(robotColour(r))), robotColour(r));
  EXPECT_EQ(toHex(mix(hexColour(0x000000), hexColour(0xFFFFFF), 0.5)), 0x808080u);
}

}  // namespace
}  // namespace dc::render
