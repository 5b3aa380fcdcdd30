// The did-you-mean search: the banded, early-exit edit distance agrees with the full Levenshtein table wherever it
// reports a distance within its limit; the suggestions are those of the plain definition; the work is bounded and
// a name over the length limit costs no comparison at all.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "marops/core/suggest.hpp"

namespace {

// The textbook full table, as an independent reference.
std::size_t full_distance(const std::string& a, const std::string& b) {
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    for (std::size_t j = 1; j <= b.size(); ++j) {
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
    }
  }
  return d[a.size()][b.size()];
}

std::string random_word(std::mt19937& rng, std::size_t max_length) {
  std::uniform_int_distribution<std::size_t> length(0, max_length);
  std::uniform_int_distribution<int> letter(0, 3);  // a small alphabet makes close words common
  std::string s(length(rng), 'a');
  for (auto& ch : s) ch = static_cast<char>('a' + letter(rng));
  return s;
}

}  // namespace

TEST(Suggest, BoundedDistanceAgreesWithTheFullTable) {
  std::mt19937 rng(7);
  for (int k = 0; k < 3000; ++k) {
    const std::string a = random_word(rng, 12), b = random_word(rng, 12);
    const std::size_t limit = static_cast<std::size_t>(k % 7);
    const std::size_t full = full_distance(a, b);
    const std::size_t bounded = marops::bounded_edit_distance(a, b, limit);
    if (full <= limit) {
      EXPECT_EQ(bounded, full) << a << " / " << b << " limit " << limit;
    } else {
      EXPECT_EQ(bounded, limit + 1) << a << " / " << b << " limit " << limit;
    }
  }
  EXPECT_EQ(marops::bounded_edit_distance("", "", 0), 0u);
  EXPECT_EQ(marops::bounded_edit_distance("kitten", "sitting", 3), 3u);
  EXPECT_EQ(marops::bounded_edit_distance("kitten", "sitting", 2), 3u);
}

TEST(Suggest, SuggestionsAreTheClosestNames) {
  const std::vector<std::string> names{"crane.slewAngle", "crane.luffAngle", "vessel.x", "crane.craneSetPoint1[1]",
                                       "dp.surgeGain"};
  const auto close = marops::closest_names("crane.slewAngel", names);
  ASSERT_FALSE(close.empty());
  EXPECT_EQ(close.front(), "crane.slewAngle");
  // Contained names count as close even when the distance is large.
  const auto contained = marops::closest_names("craneSetPoint1", names);
  ASSERT_EQ(contained.size(), 1u);
  EXPECT_EQ(contained.front(), "crane.craneSetPoint1[1]");
  EXPECT_TRUE(marops::closest_names("zzzzzzzzzzzzzzzzzzzzzzzzz", names).empty());
}

TEST(Suggest, AnOverlongNameIsRefusedBeforeAnyComparison) {
  std::vector<std::string> names;
  for (int i = 0; i < 706; ++i) names.push_back("instance" + std::to_string(i % 40) + ".variable" + std::to_string(i));
  const auto before = marops::suggestion_work();
  EXPECT_TRUE(marops::closest_names(std::string(60000, 'q'), names).empty());
  const auto after = marops::suggestion_work();
  EXPECT_EQ(after.comparisons, before.comparisons);
  EXPECT_EQ(after.cells, before.cells);
}

TEST(Suggest, TheWorkOfALongNameIsBounded) {
  // A name at the length limit against 706 names of about 25 characters: the length filter skips every candidate
  // (the difference, about 230, is over the acceptance limit of 128), so no distance table is computed at all.
  std::vector<std::string> names;
  for (int i = 0; i < 706; ++i) names.push_back("instance" + std::to_string(i % 40) + ".variable" + std::to_string(i));
  const auto before = marops::suggestion_work();
  marops::closest_names(std::string(marops::max_suggestion_name_length, 'q'), names);
  const auto after = marops::suggestion_work();
  EXPECT_EQ(after.comparisons - before.comparisons, names.size());
  EXPECT_EQ(after.cells - before.cells, 0u);
  // A name of ordinary length: each table is at most |name| x (2 limit + 1) cells.
  const std::string query = "instance3.varaible42";
  const auto b2 = marops::suggestion_work();
  const auto close = marops::closest_names(query, names);
  const auto a2 = marops::suggestion_work();
  EXPECT_FALSE(close.empty());
  const std::size_t limit = std::max<std::size_t>(3, query.size() / 2);
  EXPECT_LE(a2.cells - b2.cells, names.size() * query.size() * (2 * limit + 1));
}

TEST(Suggest, QuotedNamesAreShortened) {
  EXPECT_EQ(marops::quoted_name("abc"), "abc");
  const std::string q = marops::quoted_name(std::string(60000, 'x'));
  EXPECT_LT(q.size(), 120u);
  EXPECT_NE(q.find("60000 characters"), std::string::npos);
}
