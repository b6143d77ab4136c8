#include <gtest/gtest.h>

#include <unordered_set>

#include "core/angles.hpp"
#include "core/check.hpp"
#include "core/error.hpp"
#include "core/geometry.hpp"
#include "core/text.hpp"

namespace navbed {
namespace {

// WrapToPi maps any angle to [-pi, pi) and keeps its direction.
TEST(Angles, WrapToPiLandsInRangeAndKeepsDirection) {
  for (double a = -50.0; a < 50.0; a += 0.37) {
    const double w = WrapToPi(a);
    EXPECT_GE(w, -kPi);
    EXPECT_LT(w, kPi);
    EXPECT_NEAR(std::cos(w), std::cos(a), 1e-12);
    EXPECT_NEAR(std::sin(w), std::sin(a), 1e-12);
  }
  EXPECT_EQ(WrapToPi(kPi), -kPi);
  EXPECT_NEAR(AngleDifference(DegToRad(10), DegToRad(350)), DegToRad(20), 1e-12);
}

// NAVBED_CHECK throws with the condition, the file and the values named.
TEST(Check, FailureNamesConditionAndValues) {
  const int i = 7, n = 5;
  try {
    NAVBED_CHECK(i < n, i, n);
    FAIL() << "no throw";
  } catch (const CheckError& error) {
    const std::string text = error.what();
    EXPECT_NE(text.find("core_test.cpp"), std::string::npos) << text;
    EXPECT_NE(text.find("check failed: i < n [i, n = 7, 5]"), std::string::npos) << text;
  }
  EXPECT_NO_THROW(NAVBED_CHECK(n < i));
}

// A problem prints as file:line:col: field = value: rule, leaving out unknown parts.
TEST(InputError, FormatsEachProblemOnOneLine) {
  ProblemList problems;
  problems.Add(SourceLocation{"a.yaml", 12, 5}, "robot.max_speed_mps", "-0.5", "must be > 0");
  problems.Add(SourceLocation{"b.map", 0, 0}, "", "", "file is empty");
  try {
    problems.ThrowIfAny();
    FAIL();
  } catch (const InputError& error) {
    EXPECT_STREQ(error.what(),
                 "a.yaml:12:5: robot.max_speed_mps = -0.5: must be > 0\nb.map: file is empty");
    EXPECT_EQ(error.problems().size(), 2u);
  }
  EXPECT_NO_THROW(ProblemList{}.ThrowIfAny());
}

// Cells hash and compare by value.
TEST(Cell, HashesAndComparesByValue) {
  std::unordered_set<Cell> cells{{1, 2}, {2, 1}, {1, 2}};
  EXPECT_EQ(cells.size(), 2u);
  EXPECT_TRUE((Cell{0, 1} < Cell{1, 0}) == false);
}

// Number parsing accepts only whole tokens; line splitting accepts CRLF and no final newline.
TEST(Text, StrictParsingAndLineSplitting) {
  EXPECT_EQ(ParseInt("42"), 42);
  EXPECT_FALSE(ParseInt("42x"));
  EXPECT_FALSE(ParseInt(""));
  EXPECT_FALSE(ParseInt("99999999999999999999"));
  EXPECT_EQ(ParseDouble("-0.25"), -0.25);
  EXPECT_FALSE(ParseDouble("1.0.0"));
  const auto lines = SplitLines("a\r\nbb\nccc");
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0], "a");
  EXPECT_EQ(lines[2], "ccc");
  EXPECT_EQ(SplitLines("a\n").size(), 1u);
  EXPECT_FALSE(FindBinaryByte("plain text, caf\xc3\xa9"));
  EXPECT_EQ(FindBinaryByte(std::string_view("ab\0c", 4)), 2u);
  EXPECT_EQ(FindBinaryByte("ab\xff"), 2u);
  EXPECT_EQ(FindBinaryByte("ab\xc3"), 2u);
  EXPECT_EQ(QuoteForMessage("a\nb"), "a\\x0ab");
}

TEST(Problem, IsOneLineWhateverBytesTheInputHeld) {
  // A YAML key may be a quoted string with a line break in it (found by fuzz_scenario).
  const Problem problem{SourceLocation{"a\nb.yaml", 3, 1}, "map.x\ny", "1\r\n2", "unknown key"};
  const std::string line = problem.ToString();
  EXPECT_EQ(line.find('\n'), std::string::npos) << line;
  EXPECT_EQ(line.find('\r'), std::string::npos) << line;
  EXPECT_EQ(line, "a\\x0ab.yaml:3:1: map.x\\x0ay = 1\\x0d\\x0a2: unknown key");
}

}  // namespace
}  // namespace navbed
