#include <gtest/gtest.h>

#include <array>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include "discoverage/core/closest_name.hpp"

namespace dc {
namespace {

// The textbook recursion, exponential but exact on short strings.
std::size_t naiveDistance(std::string_view a, std::string_view b) {
  if (a.empty()) return b.size();
  if (b.empty()) return a.size();
  const std::size_t replace = naiveDistance(a.substr(1), b.substr(1)) + (a[0] != b[0] ? 1 : 0);
  const std::size_t drop_a = naiveDistance(a.substr(1), b) + 1;
  const std::size_t drop_b = naiveDistance(a, b.substr(1)) + 1;
  return std::min({replace, drop_a, drop_b});
}

TEST(EditDistance, KnownPairs) {
  EXPECT_EQ(editDistance("", ""), 0u);
  EXPECT_EQ(editDistance("abc", ""), 3u);
  EXPECT_EQ(editDistance("", "ab"), 2u);
  EXPECT_EQ(editDistance("kitten", "sitting"), 3u);
  EXPECT_EQ(editDistance("rnage", "range"), 2u);  // a transposition is two edits
  EXPECT_EQ(editDistance("speed", "speeds"), 1u);
}

TEST(EditDistance, MatchesTheRecursionOnRandomShortStrings) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> length(0, 6), letter(0, 2);
  for (int trial = 0; trial < 300; ++trial) {
    std::string a(static_cast<std::size_t>(length(rng)), 'a'), b(static_cast<std::size_t>(length(rng)), 'a');
    for (char& c : a) c = static_cast<char>('a' + letter(rng));
    for (char& c : b) c = static_cast<char>('a' + letter(rng));
    ASSERT_EQ(editDistance(a, b), naiveDistance(a, b)) << a << " / " << b;
    ASSERT_EQ(editDistance(a, b), editDistance(b, a)) << a << " / " << b;
  }
}

TEST(LikelyTypo, AtMostTwoEditsAndLessThanHalfTheWord) {
  EXPECT_TRUE(likelyTypo("rnage", "range"));
  EXPECT_TRUE(likelyTypo("collect_alon", "collect_alone"));
  EXPECT_FALSE(likelyTypo("ab", "cd"));        // two edits of two letters: anything matches
  EXPECT_FALSE(likelyTypo("abc", "xbz"));      // two of three letters changed
  EXPECT_FALSE(likelyTypo("max_iters", "max_iterations"));  // five edits
}

TEST(DidYouMean, NamesTheNearestLikelyTypo) {
  const std::array<std::string_view, 4> keys{"count", "range", "radius", "speed"};
  EXPECT_EQ(didYouMean("rnage", keys), "; did you mean 'range'?");
  EXPECT_EQ(didYouMean("cuont", keys), "; did you mean 'count'?");
  EXPECT_EQ(didYouMean("range", keys), "");  // a valid name is no typo
  EXPECT_EQ(didYouMean("wander", keys), "");
  // The nearest wins over the first; of equally near ones the first.
  const std::vector<std::string> names{"theta_x", "theta", "thetb"};
  EXPECT_EQ(didYouMean("thetaa", names), "; did you mean 'theta'?");
  EXPECT_EQ(didYouMean("thetc", std::vector<std::string>{"theta", "thetb"}), "; did you mean 'theta'?");
}

}  // namespace
}  // namespace dc
