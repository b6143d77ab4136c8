#include "control/rolling_window.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/angles.hpp"

namespace navbed::control {
namespace {

// A scan that sees an obstacle missing from the known map: its cells are reported unknown,
// the window holds both it and the known walls, and the clearance is measured to it.
TEST(RollingWindow, FusesTheKnownMapWithTheScan) {
  map::OccupancyGrid known(20, 20, 1.0);
  for (int j = 0; j < 20; ++j) known.SetBlocked(Cell{8, j}, true);  // a known wall, x in [8, 9]
  // The robot at (10.5, 10.5) facing +x; one beam ahead hits something at x = 12 (unknown).
  const std::vector<double> angles{0.0, kPi};
  const std::vector<double> ranges{1.5, 1.5};  // ahead: unknown box; behind: the known wall
  RollingWindow window(RollingWindowConfig{6.0, 0.1});
  window.Update(ScanView{Pose2{Vec2(10.5, 10.5), 0.0}, &angles, &ranges, 6.0}, known);
  ASSERT_EQ(window.unknown_cells().size(), 1u);
  EXPECT_EQ(window.unknown_cells()[0], (Cell{12, 10}));
  // The window spans x, y in [7.5, 13.5]: the hit and the known wall are both in it.
  const auto hit = window.grid().CellContaining(Vec2(12.02, 10.5));
  const auto wall = window.grid().CellContaining(Vec2(8.5, 10.5));
  ASSERT_TRUE(hit && wall);
  EXPECT_TRUE(window.grid().IsBlocked(*hit));
  EXPECT_TRUE(window.grid().IsBlocked(*wall));
  // Clearance from the robot's centre: 1.5 m to the hit, as a lower bound within one window
  // cell diagonal (the point lies off the window's cell centres).
  EXPECT_LE(window.Clearance(Vec2(10.5, 10.5)), 1.5 + 1e-9);
  EXPECT_GE(window.Clearance(Vec2(10.5, 10.5)), 1.5 - 0.1 * std::sqrt(2.0) - 1e-9);
  EXPECT_TRUE(std::isinf(window.Clearance(Vec2(0.5, 0.5))));  // outside the window
}

// A beam that returns nothing marks nothing; the known map alone remains.
TEST(RollingWindow, MaxRangeBeamsMarkNothing) {
  const map::OccupancyGrid known(20, 20, 1.0);
  const std::vector<double> angles{0.0};
  const std::vector<double> ranges{6.0};
  RollingWindow window;
  window.Update(ScanView{Pose2{Vec2(10.0, 10.0), 0.0}, &angles, &ranges, 6.0}, known);
  EXPECT_TRUE(window.unknown_cells().empty());
  EXPECT_EQ(window.grid().BlockedCount(), 0u);
}

}  // namespace
}  // namespace navbed::control
