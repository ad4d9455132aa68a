#include "GranOO/Util/StringDistance.hpp"

#include <gtest/gtest.h>

using Util::StringDistance;

// Reference values are hand-computed edit scripts (all distances exact integers).
TEST(StringDistance, LevenshteinClassicPairs) {
  // kitten -> sitten (k/s) -> sittin (e/i) -> sitting (+g): 3.
  EXPECT_EQ(StringDistance::Levenshtein("kitten", "sitting"), 3u);
  // Saturday -> Sunday: delete 'a', 't', substitute 'r' -> 'n': 3.
  EXPECT_EQ(StringDistance::Levenshtein("Saturday", "Sunday"), 3u);
  // flaw -> law (-f) -> lawn (+n): 2.
  EXPECT_EQ(StringDistance::Levenshtein("flaw", "lawn"), 2u);
  // A swap of two letters costs two substitutions: ApplyLoda -> ApplyLoad.
  EXPECT_EQ(StringDistance::Levenshtein("ApplyLoda", "ApplyLoad"), 2u);
}

TEST(StringDistance, LevenshteinEdgeCases) {
  EXPECT_EQ(StringDistance::Levenshtein("", ""), 0u);
  EXPECT_EQ(StringDistance::Levenshtein("", "abc"), 3u); // three insertions
  EXPECT_EQ(StringDistance::Levenshtein("abc", ""), 3u); // three deletions
  EXPECT_EQ(StringDistance::Levenshtein("same", "same"), 0u);
  EXPECT_EQ(StringDistance::Levenshtein("a", "A"), 1u);            // case-sensitive
  EXPECT_EQ(StringDistance::Levenshtein("sitting", "kitten"), 3u); // symmetric
}

TEST(StringDistance, ClosestNamesBestFirstCaseInsensitive) {
  const std::vector<std::string> plugins{"ApplyBondLoad", "ApplyLoad", "Check", "ResetLoad"};
  const auto closest = StringDistance::ClosestNames("ApplyLoda", plugins);
  ASSERT_FALSE(closest.empty());
  EXPECT_EQ(closest.front(), "ApplyLoad");
  EXPECT_EQ(StringDistance::ClosestNames("applyload", plugins).front(), "ApplyLoad");
  EXPECT_TRUE(StringDistance::ClosestNames("Zzzzzzzzzz", plugins).empty());
}

TEST(StringDistance, ClosestNamesFindsContainedNamesAndCapsCount) {
  const std::vector<std::string> names{"YoungModulus", "PoissonRatio", "RadiusRatio"};
  EXPECT_EQ(StringDistance::ClosestNames("Young", names), std::vector<std::string>{"YoungModulus"});
  const std::vector<std::string> many{"Ab1", "Ab2", "Ab3", "Ab4", "Ab5"};
  EXPECT_EQ(StringDistance::ClosestNames("Ab", many, 3).size(), 3u);
}

TEST(StringDistance, DidYouMeanWording) {
  EXPECT_EQ(StringDistance::DidYouMean({}), "");
  EXPECT_EQ(StringDistance::DidYouMean({"A"}), "did you mean 'A'?");
  EXPECT_EQ(StringDistance::DidYouMean({"A", "B"}), "did you mean 'A' or 'B'?");
  EXPECT_EQ(StringDistance::DidYouMean({"A", "B", "C"}), "did you mean 'A', 'B' or 'C'?");
  EXPECT_EQ(StringDistance::QuotedList({"A", "B"}), "'A', 'B'");
}
