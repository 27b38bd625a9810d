#pragma once
// Lists the strategies by name with their tunables and builds them.

#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "discoverage/explore/strategy.hpp"

namespace dc {

struct StrategyInfo {
  std::string_view name;
  std::string_view citation;
  std::span<const ParameterSpec> parameters;
};

/// Every registered strategy, in a fixed order.
std::span<const StrategyInfo> strategies();
/// The strategy with that name, or nullptr.
const StrategyInfo* findStrategy(std::string_view name);

/// Named parameter overrides, e.g. {"theta", 0.3}.
using ParameterOverrides = std::vector<std::pair<std::string, double>>;

struct StrategyBuild {
  std::unique_ptr<Strategy> strategy;  ///< null on error
  ParameterValues values;              ///< resolved values, in declaration order
  std::string error;                   ///< what is wrong, naming the strategy/parameter
};

/// Resolves defaults plus overrides (unknown names and out-of-range values are errors) and
/// constructs the strategy.
StrategyBuild makeStrategy(std::string_view name, const ParameterOverrides& overrides);

}  // namespace dc
