#include <gtest/gtest.h>

#include <cmath>
#include <unordered_set>
#include <utility>
#include <vector>

#include "core/angles.hpp"
#include "core/check.hpp"
#include "core/error.hpp"
#include "core/footprint.hpp"
#include "core/geometry.hpp"
#include "core/rng.hpp"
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

// ApproxAtan2 stays within its stated error of std::atan2 all round the circle, at every
// radius from tiny to huge, on the axes and the diagonals, and keeps atan2's signs of zero.
TEST(Angles, ApproxAtan2IsWithinItsBoundOfAtan2) {
  double worst = 0.0;
  for (int k = 0; k < 200000; ++k) {
    const double angle = -kPi + 2.0 * kPi * k / 200000.0;
    for (const double radius : {1e-9, 0.37, 1.0, 1e7}) {
      const double y = radius * std::sin(angle), x = radius * std::cos(angle);
      worst = std::max(worst, std::abs(ApproxAtan2(y, x) - std::atan2(y, x)));
    }
  }
  EXPECT_LE(worst, kApproxAtan2ErrorRad);
  EXPECT_GT(worst, 1e-7);  // the polynomial's error is there to measure: a real bound
  for (const auto& [y, x] : std::vector<std::pair<double, double>>{{0.0, 1.0},
                                                                   {1.0, 0.0},
                                                                   {0.0, -1.0},
                                                                   {-0.0, -1.0},
                                                                   {-1.0, 0.0},
                                                                   {-0.0, 1.0},
                                                                   {1.0, 1.0},
                                                                   {-1.0, -1.0},
                                                                   {0.0, 0.0}}) {
    EXPECT_NEAR(ApproxAtan2(y, x), std::atan2(y, x), kApproxAtan2ErrorRad) << y << " " << x;
    EXPECT_EQ(std::signbit(ApproxAtan2(y, x)), std::signbit(std::atan2(y, x))) << y << " " << x;
  }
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

namespace navbed {
namespace {

// ConvexFootprint::SurfaceLowerBound against a brute force: random rectangles and pentagons at
// random poses among random point obstacles, with the exact distance function: the bound is
// never above the outline's true distance (densely sampled edges, 2000 points per edge) and at
// most kFootprintMinSegmentM / 2 below it.
TEST(ConvexFootprint, SurfaceLowerBoundIsWithinHalfAMinimumSegment) {
  Rng rng(5);
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<Vec2> polygon;
    if (trial % 2 == 0) {
      const double a = rng.Uniform(0.1, 0.4), b = rng.Uniform(0.1, 0.4);
      polygon = {{-a, -b}, {a, -b}, {a, b}, {-a, b}};
    } else {
      for (int k = 0; k < 5; ++k) {
        const double angle = 2.0 * 3.141592653589793 * k / 5 + rng.Uniform(-0.2, 0.2);
        polygon.emplace_back(rng.Uniform(0.15, 0.35) * std::cos(angle),
                             rng.Uniform(0.15, 0.35) * std::sin(angle));
      }
      if (ConvexFootprint::Problem(polygon)) continue;
    }
    const ConvexFootprint footprint(polygon);
    std::vector<Vec2> obstacles;
    for (int k = 0; k < 6; ++k)
      obstacles.emplace_back(rng.Uniform(-1.0, 1.0), rng.Uniform(-1.0, 1.0));
    const auto distance = [&](const Vec2& p) {
      double d = INFINITY;
      for (const Vec2& o : obstacles) d = std::min(d, (p - o).norm());
      return d;
    };
    const double yaw = rng.Uniform(-3.2, 3.2), c = std::cos(yaw), s = std::sin(yaw);
    const Vec2 at(rng.Uniform(-0.2, 0.2), rng.Uniform(-0.2, 0.2));
    const std::vector<Vec2>& v = footprint.vertices();
    double truth = INFINITY;
    for (std::size_t k = 0; k < v.size(); ++k) {
      for (int t = 0; t <= 2000; ++t) {
        const Vec2 local = v[k] + (t / 2000.0) * (v[(k + 1) % v.size()] - v[k]);
        truth = std::min(truth, distance(at + Vec2(c * local.x() - s * local.y(),
                                                   s * local.x() + c * local.y())));
      }
    }
    const double padding = rng.Uniform(0.0, 0.05);
    const double bound = footprint.SurfaceLowerBound(at, c, s, padding, distance, INFINITY);
    // The dense sampling itself may miss the true minimum by a little (edges of <= 1.5 m).
    ASSERT_LE(bound, truth - padding + 1e-3) << trial;
    ASSERT_GE(bound, truth - padding - 0.5 * kFootprintMinSegmentM - 1e-9) << trial;
  }
}

TEST(ConvexFootprint, ProblemsAndRadii) {
  EXPECT_EQ(ConvexFootprint::Problem({{0, 0}, {1, 0}}), "needs at least 3 vertices [x, y]");
  EXPECT_EQ(ConvexFootprint::Problem({{-1, -1}, {1, -1}, {0, 0}, {1, 1}, {-1, 1}}),
            "must be convex, with no repeated or collinear vertex");
  EXPECT_EQ(ConvexFootprint::Problem({{0.1, -1}, {1, -1}, {1, 1}, {0.1, 1}}),
            "must hold the robot's centre (0, 0) strictly inside");
  const ConvexFootprint jackal(
      {{-0.21, 0.165}, {0.21, 0.165}, {0.21, -0.165}, {-0.21, -0.165}});  // clockwise
  EXPECT_NEAR(jackal.circumscribed_m(), std::hypot(0.21, 0.165), 1e-15);
  EXPECT_NEAR(jackal.inscribed_m(), 0.165, 1e-15);
  EXPECT_EQ(jackal.vertices()[0], Vec2(-0.21, -0.165));  // stored counter-clockwise
  EXPECT_EQ(jackal.vertices()[1], Vec2(0.21, -0.165));
}

}  // namespace
}  // namespace navbed
