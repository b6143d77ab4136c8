// Refuges from movers (control/refuge.hpp) in a corridor of 1 m cells with a side alcove, a
// body coming down the corridor at 1 m/s: the refuge is the alcove's far cell (the near one is
// within the body's grown disc as it passes), reached through free cells; without the alcove
// there is none; with no mover the robot's own cell is one.

#include "control/refuge.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace navbed::control {
namespace {

// Row 1 is the corridor (x 0..12); column 4 has an alcove two cells deep (rows 2 and 3).
map::OccupancyGrid Corridor(bool alcove) {
  map::OccupancyGrid grid(12, 5, 1.0);
  for (int j = 0; j < 5; ++j) {
    for (int i = 0; i < 12; ++i) {
      const bool free = j == 1 || (alcove && i == 4 && (j == 2 || j == 3));
      grid.SetBlocked(Cell{i, j}, !free);
    }
  }
  return grid;
}

Prediction OncomingBody() {
  TrackedObstacle body;
  body.p_m = Vec2(9.5, 1.5);  // at the robot in 6 s, its disc grown to 0.9 m
  body.v_mps = Vec2(-1.0, 0.0);
  body.radius_m = 0.25;
  return Prediction({body}, PredictionConfig{});
}

TEST(FindRefuge, IsTheAlcovesFarCellReachedThroughFreeCells) {
  const map::OccupancyGrid grid = Corridor(true);
  const auto way = FindRefuge(grid, Vec2(3.5, 1.5), 0.25, OncomingBody());
  ASSERT_TRUE(way.has_value());
  ASSERT_FALSE(way->points_m.empty());
  EXPECT_EQ(way->points_m.back(), Vec2(4.5, 3.5));
  // Free, 8-connected cells from the robot's cell on; 1 + 1 + 1 m by the alcove's geometry
  // (a diagonal into it would cut the corridor wall's corner).
  Vec2 previous(3.5, 1.5);
  for (const Vec2& p : way->points_m) {
    EXPECT_FALSE(grid.IsBlocked(*grid.CellContaining(p)));
    EXPECT_LE((p - previous).cwiseAbs().maxCoeff(), 1.0 + 1e-12);
    previous = p;
  }
  EXPECT_NEAR(way->length_m, 3.0, 1e-12);
}

TEST(FindRefuge, NoneWhereTheBodySweepsEveryReachableCell) {
  EXPECT_FALSE(FindRefuge(Corridor(false), Vec2(3.5, 1.5), 0.25, OncomingBody()).has_value());
}

TEST(FindRefuge, TheRobotsOwnCellWithNoMover) {
  const auto way = FindRefuge(Corridor(false), Vec2(3.5, 1.5), 0.25, Prediction());
  ASSERT_TRUE(way.has_value());
  EXPECT_TRUE(way->points_m.empty());
  EXPECT_EQ(way->length_m, 0.0);
}

TEST(FindRefuge, NoneOffTheGrid) {
  EXPECT_FALSE(FindRefuge(Corridor(true), Vec2(-3.0, 1.5), 0.25, OncomingBody()).has_value());
}

}  // namespace
}  // namespace navbed::control
