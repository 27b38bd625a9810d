#include "discoverage/core/closest_name.hpp"

#include <algorithm>
#include <vector>

namespace dc {

std::size_t editDistance(std::string_view a, std::string_view b) {
  // One row of the dynamic programme; error paths only, so the allocation does not matter.
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1] ? 1u : 0u)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

bool likelyTypo(std::string_view text, std::string_view name) {
  const std::size_t d = editDistance(text, name);
  return d <= 2 && 2 * d < std::max(text.size(), name.size());
}

}  // namespace dc
