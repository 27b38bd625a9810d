#include "discoverage/core/enum_names.hpp"

#include <gtest/gtest.h>

#include "discoverage/core/geodesic.hpp"

namespace dc {
namespace {

TEST(EnumNames, EveryNameReadsBackToItsValue) {
  for (const auto& [value, name] : kDistanceModeNames.entries) {
    EXPECT_EQ(toString(value), name);
    EXPECT_EQ(parseDistanceMode(name), value);
  }
  EXPECT_EQ(parseDistanceMode("Octile"), std::nullopt);  // exact names only
  EXPECT_EQ(parseDistanceMode(""), std::nullopt);
  EXPECT_EQ(kDistanceModeNames.alternatives(), "octile or any-angle");
  constexpr EnumNames<int, 3> three{{{{1, "a"}, {2, "b"}, {3, "c"}}}};
  EXPECT_EQ(three.alternatives(), "a, b or c");
  EXPECT_EQ(three.names(), (std::vector<std::string>{"a", "b", "c"}));
  static_assert(three.parse("b") == 2);
}

}  // namespace
}  // namespace dc
