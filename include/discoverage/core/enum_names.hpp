#pragma once
// Names of enum values for files, flags and messages, from one table per enum kept next to the
// enum, so that writing and reading a value always agree:
//
//   inline constexpr EnumNames<DistanceMode, 2> kDistanceModeNames{{
//       {DistanceMode::Octile, "octile"}, {DistanceMode::AnyAngle, "any-angle"}}};
//   inline std::string_view toString(DistanceMode m) { return kDistanceModeNames.name(m); }
//   inline std::optional<DistanceMode> parseDistanceMode(std::string_view s) {
//     return kDistanceModeNames.parse(s);
//   }

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace dc {

template <class E, std::size_t N>
struct EnumNames {
  std::array<std::pair<E, std::string_view>, N> entries;

  /// The name of `value` ("" for a value outside the table, which is a contract violation).
  constexpr std::string_view name(E value) const {
    for (const auto& [v, n] : entries)
      if (v == value) return n;
    return {};
  }
  /// The value named `text` exactly, or nullopt.
  constexpr std::optional<E> parse(std::string_view text) const {
    for (const auto& [v, n] : entries)
      if (n == text) return v;
    return std::nullopt;
  }
  /// Every name, in table order (for option checks and completion).
  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const auto& e : entries) out.emplace_back(e.second);
    return out;
  }
  /// "a, b or c", for messages.
  std::string alternatives() const {
    std::string out;
    for (std::size_t i = 0; i < N; ++i) {
      if (i > 0) out += i + 1 == N ? " or " : ", ";
      out += entries[i].second;
    }
    return out;
  }
};

}  // namespace dc
