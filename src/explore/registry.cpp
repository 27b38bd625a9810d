#include "discoverage/explore/registry.hpp"

#include <array>
#include <sstream>

#include "discoverage/explore/coordinated_strategy.hpp"
#include "discoverage/explore/discoverage_strategy.hpp"
#include "discoverage/explore/mindist_strategy.hpp"

namespace dc {
namespace {

const std::array<StrategyInfo, 3> kStrategies{{
    {"discoverage", "Haumann et al., ICRA 2011 (non-convex DisCoverage)",
     DisCoverageStrategy::kParameters},
    {"mindist", "Yamauchi, CIRA 1997 (nearest frontier)", MinDistStrategy::kParameters},
    {"coordinated", "Burgard, Moors, Stachniss, Schneider, IEEE T-RO 2005 (cost-utility assignment)",
     CoordinatedStrategy::kParameters},
}};

std::string names() {
  std::string s;
  for (const auto& info : kStrategies) {
    if (!s.empty()) s += ", ";
    s += info.name;
  }
  return s;
}

}  // namespace

std::span<const StrategyInfo> strategies() { return kStrategies; }

const StrategyInfo* findStrategy(std::string_view name) {
  for (const auto& info : kStrategies)
    if (info.name == name) return &info;
  return nullptr;
}

StrategyBuild makeStrategy(std::string_view name, const ParameterOverrides& overrides) {
  StrategyBuild out;
  const StrategyInfo* info = findStrategy(name);
  if (!info) {
    out.error = "unknown strategy '" + std::string(name) + "' (available: " + names() + ")";
    return out;
  }
  for (const ParameterSpec& p : info->parameters) out.values.push_back(p.default_value);
  for (const auto& [key, value] : overrides) {
    bool found = false;
    for (std::size_t i = 0; i < info->parameters.size(); ++i) {
      const ParameterSpec& p = info->parameters[i];
      if (p.name != key) continue;
      found = true;
      if (!(value >= p.min_value && value <= p.max_value)) {
        std::ostringstream msg;
        msg << "strategy '" << name << "': parameter '" << key << "' = " << value
            << " is outside [" << p.min_value << ", " << p.max_value << "] " << p.unit;
        out.error = msg.str();
        return out;
      }
      out.values[i] = value;
    }
    if (!found) {
      std::string known;
      for (const ParameterSpec& p : info->parameters) known += (known.empty() ? "" : ", ") + std::string(p.name);
      out.error = "strategy '" + std::string(name) + "' has no parameter '" + key + "'" +
                  (known.empty() ? std::string(" (it has none)") : " (it has: " + known + ")");
      return out;
    }
  }
  if (name == "discoverage") {
    out.strategy = std::make_unique<DisCoverageStrategy>(out.values);
  } else if (name == "coordinated") {
    out.strategy = std::make_unique<CoordinatedStrategy>(out.values);
  } else {
    out.strategy = std::make_unique<MinDistStrategy>(out.values);
  }
  return out;
}

}  // namespace dc
