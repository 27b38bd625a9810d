#include "discoverage/explore/registry.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <deque>
#include <mutex>
#include <shared_mutex>
#include <sstream>
#include <string>
#include <vector>

#include "discoverage/core/closest_name.hpp"
#include "discoverage/explore/coordinated_strategy.hpp"
#include "discoverage/explore/discoverage_endgame_strategy.hpp"
#include "discoverage/explore/discoverage_strategy.hpp"
#include "discoverage/explore/mindist_strategy.hpp"

namespace dc {
namespace {

// A registered strategy owning every string its StrategyInfo views.
struct Entry {
  std::string name;
  std::string citation;
  std::deque<std::string> texts;  // parameter names, units and docs; a deque never moves them
  std::vector<ParameterSpec> parameters;
  StrategyFactory factory;

  StrategyInfo info() const { return {name, citation, parameters}; }
};

template <class S>
std::unique_ptr<Entry> builtIn(std::string_view name, std::string_view citation) {
  auto e = std::make_unique<Entry>();
  e->name = name;
  e->citation = citation;
  // The built-ins' specs are constexpr arrays of string literals: no copy needed.
  e->parameters.assign(S::kParameters.begin(), S::kParameters.end());
  e->factory = [](const ParameterValues& v) { return std::make_unique<S>(v); };
  return e;
}

class Registry {
 public:
  Registry() {
    (void)add(builtIn<DisCoverageStrategy>("discoverage",
                                     "Haumann et al., ICRA 2011 (non-convex DisCoverage)"));
    (void)add(builtIn<MinDistStrategy>("mindist", "Yamauchi, CIRA 1997 (nearest frontier)"));
    (void)add(builtIn<CoordinatedStrategy>(
        "coordinated", "Burgard, Moors, Stachniss, Schneider, IEEE T-RO 2005 (cost-utility assignment)"));
    (void)add(builtIn<DisCoverageEndgameStrategy>(
        "discoverage-endgame",
        "Haumann et al., ICRA 2011 objective on half its distance scale; nearest frontier for remnants "
        "after Yamauchi, CIRA 1997; robots without frontier seek another's after Yamauchi, Agents "
        "1998 (a variant beyond the paper)"));
  }

  Status add(std::unique_ptr<Entry> e) {
    std::unique_lock lock(mutex_);
    if (findLocked(e->name))
      return Error{"strategy", "a strategy named '" + e->name + "' is already registered"};
    entries_.push_back(std::move(e));
    return {};
  }

  std::vector<StrategyInfo> all() const {
    std::shared_lock lock(mutex_);
    std::vector<StrategyInfo> out;
    for (const auto& e : entries_) out.push_back(e->info());
    return out;
  }

  // Entries are never removed, so the pointer outlives the lock.
  const Entry* find(std::string_view name) const {
    std::shared_lock lock(mutex_);
    return findLocked(name);
  }

  std::vector<std::string> names() const {
    std::shared_lock lock(mutex_);
    std::vector<std::string> out;
    for (const auto& e : entries_) out.push_back(e->name);
    return out;
  }

 private:
  const Entry* findLocked(std::string_view name) const {
    for (const auto& e : entries_)
      if (e->name == name) return e.get();
    return nullptr;
  }

  mutable std::shared_mutex mutex_;
  std::vector<std::unique_ptr<Entry>> entries_;
};

Registry& registry() {
  static Registry r;
  return r;
}

bool plainName(std::string_view s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char ch) {
    return (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') ||
           ch == '_' || ch == '-';
  });
}

std::optional<Error> checkSpecs(const std::string& strategy, std::span<const ParameterSpec> specs) {
  for (std::size_t i = 0; i < specs.size(); ++i) {
    const ParameterSpec& p = specs[i];
    const std::string where = "strategy '" + strategy + "' parameter '" + std::string(p.name) + "'";
    if (!plainName(p.name))
      return Error{"strategy", "strategy '" + strategy + "': parameter names must be plain names (letters, digits, '_', '-'), got '" + std::string(p.name) + "'"};
    if (p.name == "name")
      return Error{"strategy", where + ": 'name' is reserved for the strategy's own name"};
    for (std::size_t j = 0; j < i; ++j)
      if (specs[j].name == p.name) return Error{"strategy", where + " is declared twice"};
    if (!std::isfinite(p.min_value) || !std::isfinite(p.max_value) || !std::isfinite(p.default_value) ||
        !(p.min_value <= p.default_value && p.default_value <= p.max_value)) {
      std::ostringstream m;
      m << where << ": needs finite min <= default <= max (got " << p.min_value << " <= " << p.default_value
        << " <= " << p.max_value << ")";
      return Error{"strategy", m.str()};
    }
  }
  return std::nullopt;
}

}  // namespace

Status registerStrategy(StrategyRegistration reg) {
  if (!plainName(reg.name))
    return Error{"strategy", "strategy names must be plain names (letters, digits, '_', '-'), got '" + reg.name + "'"};
  if (!reg.factory) return Error{"strategy", "strategy '" + reg.name + "' has no factory"};
  // Built in place: the specs view strings of the entry's own deque, which never moves.
  auto e = std::make_unique<Entry>();
  e->name = std::move(reg.name);
  e->citation = std::move(reg.citation);
  e->factory = std::move(reg.factory);
  for (const ParameterDeclaration& d : reg.parameters) {
    ParameterSpec p{};
    p.name = e->texts.emplace_back(d.name);
    p.default_value = d.default_value;
    p.min_value = d.min_value;
    p.max_value = d.max_value;
    p.unit = e->texts.emplace_back(d.unit);
    p.doc = e->texts.emplace_back(d.doc);
    p.zero_word = e->texts.emplace_back(d.zero_word);
    e->parameters.push_back(p);
  }
  if (auto err = checkSpecs(e->name, e->parameters)) return *err;
  return registry().add(std::move(e));
}

std::vector<StrategyInfo> strategies() { return registry().all(); }

std::optional<StrategyInfo> findStrategy(std::string_view name) {
  const Entry* e = registry().find(name);
  if (!e) return std::nullopt;
  return e->info();
}

Result<std::unique_ptr<Strategy>> makeStrategy(std::string_view name,
                                               const ParameterOverrides& overrides) {
  ParameterValues values;
  const Entry* entry = registry().find(name);
  if (!entry) {
    const std::vector<std::string> known = registry().names();
    std::string list;
    for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
    return Error{"strategy", "unknown strategy '" + std::string(name) + "' (available: " + list +
                                 ")" + didYouMean(name, known)};
  }
  const std::vector<ParameterSpec>& params = entry->parameters;
  for (const ParameterSpec& p : params) values.push_back(p.default_value);
  for (const auto& [key, value] : overrides) {
    bool found = false;
    for (std::size_t i = 0; i < params.size(); ++i) {
      const ParameterSpec& p = params[i];
      if (p.name != key) continue;
      found = true;
      if (!(value >= p.min_value && value <= p.max_value)) {
        std::ostringstream msg;
        msg << "strategy '" << name << "': parameter '" << key << "' = " << value
            << " is outside [" << p.min_value << ", " << p.max_value << "] " << p.unit;
        return Error{"strategy", msg.str()};
      }
      values[i] = value;
    }
    if (!found) {
      std::string known;
      std::vector<std::string_view> names;
      for (const ParameterSpec& p : params) {
        known += (known.empty() ? "" : ", ") + std::string(p.name);
        names.push_back(p.name);
      }
      return Error{"strategy", "strategy '" + std::string(name) + "' has no parameter '" + key + "'" +
                                   (known.empty() ? std::string(" (it has none)") : " (it has: " + known + ")") +
                                   didYouMean(key, names)};
    }
  }
  std::unique_ptr<Strategy> strategy = entry->factory(values);
  assert(strategy && "a strategy factory returned null");
  assert(strategy->parameterValues() == values && "a strategy must report the values it was built with");
  return strategy;
}

ParameterOverrides namedParameterValues(const Strategy& strategy) {
  const std::span<const ParameterSpec> specs = strategy.parameters();
  const ParameterValues values = strategy.parameterValues();
  assert(specs.size() == values.size());
  ParameterOverrides out;
  for (std::size_t i = 0; i < specs.size() && i < values.size(); ++i)
    out.emplace_back(std::string(specs[i].name), values[i]);
  return out;
}

}  // namespace dc
