// Warnings beyond a few dozen are counted by kind with the first lines of each kind.
#include <gtest/gtest.h>

#include "bodymodel/warning_summary.hpp"

using namespace bodymodel;

namespace {
std::string kindOf(const std::string& message) { return warningKind(Warning{SourceLocation{"session.txt", 1, 0}, message}); }

Warning duplicate(std::size_t line, const std::string& curve) {
  return {{"session.txt", line, 0}, "duplicate point in '" + curve + "' removed (repeats line " + std::to_string(line - 1) + ")"};
}
}  // namespace

TEST(WarningSummary, AKindIsTheMessageWithNamesAndNumbersMasked) {
  EXPECT_EQ(warningKind(duplicate(12, "dorsal rail")), "duplicate point in '…' removed (repeats line #)");
  EXPECT_EQ(kindOf("the body is -12.5 mm long; are the units right (mm, cm or in)?"),
            "the body is # mm long; are the units right (mm, cm or in)?");
  EXPECT_EQ(kindOf("section 5-6 at x = 3.25e mm"), "section #-# at x = #e mm") << "a hyphen after a word is no sign";
  EXPECT_EQ(kindOf("an unpaired ' quote stays"), "an unpaired ' quote stays");
}

TEST(WarningSummary, AFewDozenAreListedOneByOne) {
  Warnings w;
  for (std::size_t i = 0; i < 30; ++i) w.push_back(duplicate(i + 2, "dorsal"));
  const WarningSummary s = summariseWarnings(w);
  EXPECT_TRUE(s.complete);
  EXPECT_EQ(s.total, 30u);
  ASSERT_EQ(s.listed.size(), 30u);
  EXPECT_EQ(s.listed[3], w[3].str());
  const auto report = warningReport(s);
  ASSERT_EQ(report.size(), 30u);
  EXPECT_EQ(report[0], "warning: " + w[0].str());
}

TEST(WarningSummary, BeyondThemTheyAreCountedByKindWithTheFirstOfEach) {
  Warnings w;
  for (std::size_t i = 0; i < 100000; ++i) w.push_back(duplicate(i + 2, i % 2 ? "dorsal" : "section 3"));
  const Warning slip{SourceLocation{"session.txt", 7, 0}, "stylus slip in 'ventral' removed: point lies 4.20 mm off its neighbours"};
  w.push_back(slip);
  const WarningSummary s = summariseWarnings(w);
  EXPECT_FALSE(s.complete);
  EXPECT_EQ(s.total, 100001u);
  ASSERT_EQ(s.kinds.size(), 2u);
  EXPECT_EQ(s.kinds[0].count, 100000u);
  EXPECT_EQ(s.kinds[0].first, (std::vector<std::string>{w[0].str(), w[1].str(), w[2].str(), w[3].str(), w[4].str()}));
  EXPECT_EQ(s.kinds[1].kind, "stylus slip in '…' removed: point lies # mm off its neighbours");
  EXPECT_EQ(s.kinds[1].count, 1u);
  EXPECT_EQ(s.listed.size(), 6u);
  const auto report = warningReport(s);
  EXPECT_EQ(report.front(), "100001 warnings of 2 kind(s); the first of each kind:");
  EXPECT_EQ(report[1], "  100000 x duplicate point in '…' removed (repeats line #)");
  EXPECT_EQ(report[7], "    ... and 99995 more of this kind");
  EXPECT_EQ(report.size(), 10u);
}
