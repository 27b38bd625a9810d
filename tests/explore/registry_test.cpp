#include "discoverage/explore/registry.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <string>

namespace dc {
namespace {

// Always heads in one direction, given in its only tunable; just enough to be registered.
class FixedHeading final : public Strategy {
 public:
  static constexpr ParameterSpec kHeading{"heading", 0.0, -3.2, 3.2, "rad", "direction of travel"};
  explicit FixedHeading(const ParameterValues& v) : heading_(v.at(0)) {}
  std::string_view name() const override { return "fixed_heading_test"; }
  std::span<const ParameterSpec> parameters() const override { return {&kHeading, 1}; }
  ParameterValues parameterValues() const override { return {heading_}; }
  void decide(const TeamView& view, std::span<Decision> decisions) override {
    for (int i = 0; i < view.robotCount(); ++i) decisions[i] = {RobotMode::Explore, heading_, view.speed};
  }

 private:
  double heading_;
};

StrategyRegistration fixedHeading(std::string name) {
  // Strings built at run time: the registry must keep its own copies.
  std::string unit = "r";
  unit += "ad";
  return {std::move(name), "test only", {{"heading", 0.5, -3.2, 3.2, unit, "direction"}},
          [](const ParameterValues& v) { return std::make_unique<FixedHeading>(v); }};
}

TEST(Registry, BuiltInsComeFirstInAFixedOrder) {
  const std::vector<StrategyInfo> all = strategies();
  ASSERT_GE(all.size(), 3u);
  EXPECT_EQ(all[0].name, "discoverage");
  EXPECT_EQ(all[1].name, "mindist");
  EXPECT_EQ(all[2].name, "coordinated");
}

TEST(Registry, ARegisteredStrategyIsFoundListedAndBuilt) {
  ASSERT_TRUE(registerStrategy(fixedHeading("registry_test_a")).ok());
  const std::optional<StrategyInfo> info = findStrategy("registry_test_a");
  ASSERT_TRUE(info.has_value());
  EXPECT_EQ(info->citation, "test only");
  ASSERT_EQ(info->parameters.size(), 1u);
  EXPECT_EQ(info->parameters[0].name, "heading");
  EXPECT_EQ(info->parameters[0].unit, "rad");
  EXPECT_EQ(info->parameters[0].default_value, 0.5);
  EXPECT_EQ(strategies().back().name, "registry_test_a");

  auto b = makeStrategy("registry_test_a", {{"heading", 1.25}});
  ASSERT_TRUE(b.ok()) << (b.ok() ? "" : b.error().message);
  EXPECT_EQ(b.value()->parameterValues(), ParameterValues{1.25});
  EXPECT_EQ(b.value()->parameterValues(), ParameterValues{1.25});
  // Range checks and unknown names work as for the built-ins.
  EXPECT_NE(makeStrategy("registry_test_a", {{"heading", 4.0}}).error().message.find("outside"), std::string::npos);
  EXPECT_NE(makeStrategy("registry_test_a", {{"speed", 1.0}}).error().message.find("it has: heading"),
            std::string::npos);
  EXPECT_NE(makeStrategy("nope", {}).error().message.find("registry_test_a"), std::string::npos);
}

TEST(Registry, RejectsTakenNamesAndBadSpecs) {
  EXPECT_NE(registerStrategy(fixedHeading("discoverage")).error().message.find("already registered"),
            std::string::npos);
  EXPECT_NE(registerStrategy(fixedHeading("has space")).error().message.find("plain names"),
            std::string::npos);
  StrategyRegistration r = fixedHeading("registry_test_bad");
  r.parameters[0].default_value = 5.0;  // outside [min, max]
  EXPECT_NE(registerStrategy(r).error().message.find("min <= default <= max"), std::string::npos);
  r = fixedHeading("registry_test_bad");
  r.parameters.push_back(r.parameters[0]);
  EXPECT_NE(registerStrategy(r).error().message.find("declared twice"), std::string::npos);
  r = fixedHeading("registry_test_bad");
  r.factory = nullptr;
  EXPECT_NE(registerStrategy(r).error().message.find("no factory"), std::string::npos);
  EXPECT_FALSE(findStrategy("registry_test_bad").has_value());  // nothing half-registered
}

TEST(Registry, NamedParameterValuesComeFromTheObject) {
  const auto b = makeStrategy("discoverage", {{"theta", 0.3}});
  ASSERT_TRUE(b.ok());
  const ParameterOverrides named = namedParameterValues(*b.value());
  ASSERT_EQ(named.size(), b.value()->parameters().size());
  EXPECT_EQ(named[0].first, "theta");
  EXPECT_EQ(named[0].second, 0.3);
}

}  // namespace
}  // namespace dc
