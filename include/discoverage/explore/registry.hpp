#pragma once
// The strategy registry: every strategy by name, with its citation and tunables, and how to build
// it. The built-in strategies are always there; a program adds its own with registerStrategy(),
// after which scenario files, `batch` sweeps and summaries use it exactly like a built-in one.
//
//   dc::registerStrategy({"straight", "my lab, 2026", {{"turn", 0.1, 0.0, 1.0, "rad", "..."}},
//                         [](const dc::ParameterValues& v) { return std::make_unique<Straight>(v); }});
//
// Thread safety: registration and look-ups may run concurrently (batch workers build strategies
// while a program registers). Entries are never removed, so the string views and spans handed out
// stay valid until the program ends.

#include <functional>
#include <optional>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "discoverage/core/result.hpp"
#include "discoverage/explore/strategy.hpp"

namespace dc {

/// One registered strategy. The views point into the registry's own storage.
struct StrategyInfo {
  std::string_view name;
  std::string_view citation;
  std::span<const ParameterSpec> parameters;
};

/// Builds a strategy from resolved values (one per declared parameter, in declaration order, each
/// within its range). Must not return null.
using StrategyFactory = std::function<std::unique_ptr<Strategy>(const ParameterValues& values)>;

/// A tunable as registerStrategy() takes it: a ParameterSpec that owns its strings, so that a
/// registration built from temporary strings stays valid.
struct ParameterDeclaration {
  std::string name;
  double default_value = 0.0;
  double min_value = 0.0;
  double max_value = 0.0;
  std::string unit;  ///< e.g. "rad", "m", "-" (dimensionless), "bool"
  std::string doc;
  std::string zero_word;  ///< see ParameterSpec::zero_word

  ParameterDeclaration() = default;
  ParameterDeclaration(std::string name_, double default_value_, double min_value_,
                       double max_value_, std::string unit_, std::string doc_,
                       std::string zero_word_ = {})
      : name(std::move(name_)),
        default_value(default_value_),
        min_value(min_value_),
        max_value(max_value_),
        unit(std::move(unit_)),
        doc(std::move(doc_)),
        zero_word(std::move(zero_word_)) {}
  /// A copy of a spec (e.g. of a strategy's constexpr kParameters).
  ParameterDeclaration(const ParameterSpec& s)  // NOLINT(google-explicit-constructor)
      : ParameterDeclaration(std::string(s.name), s.default_value, s.min_value, s.max_value,
                             std::string(s.unit), std::string(s.doc), std::string(s.zero_word)) {}
};

/// What registerStrategy() takes.
struct StrategyRegistration {
  std::string name;  ///< letters, digits, '_' and '-'; not taken yet
  std::string citation;
  std::vector<ParameterDeclaration> parameters;  ///< unique plain names, min <= default <= max
  StrategyFactory factory;
};

/// Adds a strategy. Errors (a name already taken or malformed, a bad parameter spec, no factory)
/// leave the registry unchanged.
Status registerStrategy(StrategyRegistration registration);

/// Every registered strategy: the built-in ones in a fixed order, then the registered ones in
/// registration order.
std::vector<StrategyInfo> strategies();
/// The strategy with that name, or nullopt.
std::optional<StrategyInfo> findStrategy(std::string_view name);

/// Named parameter overrides, e.g. {"theta", 0.3}.
using ParameterOverrides = std::vector<std::pair<std::string, double>>;

/// Resolves defaults plus overrides and constructs the strategy (never null); its
/// parameterValues() are the resolved values. Errors (Error::where "strategy") name the strategy
/// and the parameter: an unknown strategy or parameter name, a value outside its range.
Result<std::unique_ptr<Strategy>> makeStrategy(std::string_view name,
                                               const ParameterOverrides& overrides);

/// The values of `strategy` by name, in declaration order (what summary.json records).
ParameterOverrides namedParameterValues(const Strategy& strategy);

}  // namespace dc
