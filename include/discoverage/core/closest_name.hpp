#pragma once
// Suggestions for misspelt names in messages ("did you mean 'range'?"): the strategy, parameter
// and file-key readers name the nearest valid name when a given one is a likely typo of it.

#include <cstddef>
#include <string>
#include <string_view>

namespace dc {

/// Levenshtein distance between `a` and `b`: the fewest single-character insertions, deletions
/// and substitutions that turn one into the other.
std::size_t editDistance(std::string_view a, std::string_view b);

/// True when `text` is near enough to `name` to be a likely typo of it: at most 2 edits, and
/// fewer edits than half of the longer one's length (so that short words do not match anything).
bool likelyTypo(std::string_view text, std::string_view name);

/// "; did you mean 'NAME'?" for the name in `names` (any range of things convertible to
/// std::string_view) nearest to `text` by editDistance among the likely typos, the first of
/// equally near ones; "" when none is, or when `text` is one of them.
template <class Names>
std::string didYouMean(std::string_view text, const Names& names) {
  std::string_view best;
  std::size_t best_distance = 0;
  for (const auto& entry : names) {
    const std::string_view name = entry;
    if (name == text) return {};
    if (!likelyTypo(text, name)) continue;
    const std::size_t d = editDistance(text, name);
    if (best.empty() || d < best_distance) {
      best = name;
      best_distance = d;
    }
  }
  return best.empty() ? std::string() : "; did you mean '" + std::string(best) + "'?";
}

}  // namespace dc
