#include "planning/smoothing.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <queue>

#include "core/rng.hpp"
#include "map/test_grids.hpp"
#include "planning/line_of_sight.hpp"
#include "planning/path_metrics.hpp"
#include "planning/planners.hpp"

namespace navbed::planning {
namespace {

using map::OccupancyGrid;

// --- Independent geometry, written from DESIGN.md's definitions. ---------------------------

// Does segment a-b (cell units) meet the open interior of the unit square at (i, j)?
bool MeetsOpenSquare(const Vec2& a, const Vec2& b, int i, int j) {
  double t0 = 0.0, t1 = 1.0;
  const Vec2 d = b - a, lo(i, j), hi(i + 1, j + 1);
  for (int axis = 0; axis < 2; ++axis) {
    if (d[axis] == 0.0) {
      if (!(a[axis] > lo[axis] && a[axis] < hi[axis])) return false;
      continue;
    }
    double ta = (lo[axis] - a[axis]) / d[axis], tb = (hi[axis] - a[axis]) / d[axis];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  return t1 - t0 > 1e-12;
}

// DESIGN.md's rule by brute force: no blocked interior touched, and at every grid vertex the
// segment passes through, not both diagonal neighbours blocked.
bool BruteLineOfSight(const OccupancyGrid& grid, Cell a, Cell b) {
  if (grid.IsBlocked(a) || grid.IsBlocked(b)) return false;
  const Vec2 p(a.i + 0.5, a.j + 0.5), q(b.i + 0.5, b.j + 0.5);
  for (int j = -1; j <= grid.height(); ++j) {
    for (int i = -1; i <= grid.width(); ++i) {
      if (grid.IsBlocked(Cell{i, j}) && MeetsOpenSquare(p, q, i, j)) return false;
    }
  }
  const int sx = (b.i > a.i) - (b.i < a.i), sy = (b.j > a.j) - (b.j < a.j);
  if (sx == 0 || sy == 0) return true;
  for (int vy = 0; vy <= grid.height(); ++vy) {
    for (int vx = 0; vx <= grid.width(); ++vx) {
      const Vec2 v(vx, vy);
      const Vec2 d = q - p, e = v - p;
      if (std::abs(d.x() * e.y() - d.y() * e.x()) > 1e-12) continue;
      const double t = e.dot(d) / d.squaredNorm();
      if (t <= 0.0 || t >= 1.0) continue;
      const Cell before{vx + (sx > 0 ? -1 : 0), vy + (sy > 0 ? -1 : 0)};
      const Cell after{vx + (sx > 0 ? 0 : -1), vy + (sy > 0 ? 0 : -1)};
      if (grid.IsBlocked(Cell{after.i, before.j}) && grid.IsBlocked(Cell{before.i, after.j})) {
        return false;
      }
    }
  }
  return true;
}

// Clearance of a segment by dense sampling and exact point-to-square distances (m).
double SampledClearance(const OccupancyGrid& grid, const Vec2& p, const Vec2& q, int samples) {
  double best = std::numeric_limits<double>::infinity();
  const double res = grid.resolution_m();
  for (int k = 0; k <= samples; ++k) {
    const Vec2 x = (p + (q - p) * (double(k) / samples) - grid.origin_m()) / res;
    for (int j = -1; j <= grid.height(); ++j) {
      for (int i = -1; i <= grid.width(); ++i) {
        if (!grid.IsBlocked(Cell{i, j})) continue;
        const double dx = std::max({i - x.x(), x.x() - (i + 1), 0.0});
        const double dy = std::max({j - x.y(), x.y() - (j + 1), 0.0});
        best = std::min(best, res * std::hypot(dx, dy));
      }
    }
  }
  return best;
}

// The true any-angle optimum's lower bound: Dijkstra over the visibility graph of the start,
// the goal and every corner of every blocked cell, where an edge may touch but not enter a
// blocked square (so this admits at least every path navbed's planners could return).
double VisibilityGraphOptimum(const OccupancyGrid& grid, Cell start, Cell goal) {
  std::vector<Vec2> nodes{Vec2(start.i + 0.5, start.j + 0.5), Vec2(goal.i + 0.5, goal.j + 0.5)};
  for (int j = 0; j < grid.height(); ++j) {
    for (int i = 0; i < grid.width(); ++i) {
      if (!grid.IsBlocked(Cell{i, j})) continue;
      for (int c = 0; c < 4; ++c) nodes.emplace_back(i + (c & 1), j + (c >> 1));
    }
  }
  auto visible = [&](const Vec2& a, const Vec2& b) {
    for (int j = -1; j <= grid.height(); ++j) {
      for (int i = -1; i <= grid.width(); ++i) {
        if (grid.IsBlocked(Cell{i, j}) && MeetsOpenSquare(a, b, i, j)) return false;
      }
    }
    return true;
  };
  std::vector<double> cost(nodes.size(), std::numeric_limits<double>::infinity());
  std::vector<bool> done(nodes.size(), false);
  cost[0] = 0.0;
  for (std::size_t round = 0; round < nodes.size(); ++round) {
    std::size_t u = nodes.size();
    for (std::size_t k = 0; k < nodes.size(); ++k) {
      if (!done[k] && (u == nodes.size() || cost[k] < cost[u])) u = k;
    }
    if (u == nodes.size() || std::isinf(cost[u])) break;
    done[u] = true;
    if (u == 1) break;
    for (std::size_t v = 0; v < nodes.size(); ++v) {
      if (done[v]) continue;
      const double next = cost[u] + (nodes[v] - nodes[u]).norm();
      if (next < cost[v] && visible(nodes[u], nodes[v])) cost[v] = next;
    }
  }
  return cost[1];
}

// --- Tests. ----------------------------------------------------------------------------------

// LineOfSight agrees with the brute-force reading of DESIGN.md's rule on random grids.
TEST(LineOfSight, MatchesBruteForceOnRandomGrids) {
  Rng rng(3);
  for (int trial = 0; trial < 60; ++trial) {
    const OccupancyGrid grid = map::testing::RandomGrid(rng, 12, 10, rng.Uniform(0.05, 0.4), 1.0);
    for (int k = 0; k < 40; ++k) {
      const Cell a{static_cast<int>(rng.UniformInt(0, 11)), static_cast<int>(rng.UniformInt(0, 9))};
      const Cell b{static_cast<int>(rng.UniformInt(0, 11)), static_cast<int>(rng.UniformInt(0, 9))};
      ASSERT_EQ(LineOfSight(grid, a, b), BruteLineOfSight(grid, a, b))
          << trial << " (" << a.i << "," << a.j << ")-(" << b.i << "," << b.j << ")";
    }
  }
}

// With the grid's field (balls proving long clear segments) the same answers, on grids sparse
// enough that most segments are long and clear, and dense ones where the cells decide.
TEST(LineOfSight, WithAFieldMatchesBruteForce) {
  Rng rng(5);
  int clear = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const double fill = trial % 2 == 0 ? rng.Uniform(0.0, 0.03) : rng.Uniform(0.05, 0.3);
    const double res = trial % 3 == 0 ? 1.0 : 0.05;
    const OccupancyGrid grid = map::testing::RandomGrid(rng, 90, 70, fill, res);
    const map::DistanceField field(grid);
    for (int k = 0; k < 200; ++k) {
      const Cell a{static_cast<int>(rng.UniformInt(0, 89)),
                   static_cast<int>(rng.UniformInt(0, 69))};
      const Cell b{static_cast<int>(rng.UniformInt(0, 89)),
                   static_cast<int>(rng.UniformInt(0, 69))};
      const bool expected = BruteLineOfSight(grid, a, b);
      ASSERT_EQ(LineOfSight(grid, field, a, b), expected)
          << trial << " (" << a.i << "," << a.j << ")-(" << b.i << "," << b.j << ")";
      clear += expected;
    }
  }
  EXPECT_GT(clear, 1000);  // the balls had long clear segments to prove
}

// On a grid inflated from a map (map::Inflate, ends freed as PlanForDisc frees them), the
// bound from the map's field (a ClearanceHint) gives the walk's answers, at radii from a
// fraction of a cell to several cells, where long segments pass near inflated corners.
TEST(LineOfSight, WithAnInflationHintMatchesBruteForce) {
  Rng rng(31);
  int clear = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const double res = trial % 3 == 0 ? 1.0 : 0.05;
    const OccupancyGrid map = map::testing::RandomGrid(rng, 90, 70, rng.Uniform(0.0, 0.01), res);
    const map::DistanceField field(map);
    const double radius_m = res * rng.Uniform(0.2, 4.0);
    OccupancyGrid inflated = map::Inflate(map, field, radius_m);
    const Cell freed{static_cast<int>(rng.UniformInt(0, 89)),
                     static_cast<int>(rng.UniformInt(0, 69))};
    inflated.SetBlocked(freed, false);
    const std::optional<ClearanceBound> bound =
        ClearanceBound::FromHint(inflated, ClearanceHint{&map, &field, radius_m});
    ASSERT_TRUE(bound.has_value());
    for (int k = 0; k < 300; ++k) {
      const Cell a = k % 10 == 0 ? freed
                                 : Cell{static_cast<int>(rng.UniformInt(0, 89)),
                                        static_cast<int>(rng.UniformInt(0, 69))};
      const Cell b{static_cast<int>(rng.UniformInt(0, 89)),
                   static_cast<int>(rng.UniformInt(0, 69))};
      const bool expected = BruteLineOfSight(inflated, a, b);
      ASSERT_EQ(LineOfSight(inflated, *bound, a, b), expected)
          << trial << " (" << a.i << "," << a.j << ")-(" << b.i << "," << b.j << ")";
      clear += expected;
    }
  }
  EXPECT_GT(clear, 1000);  // the balls had long clear segments to prove
}

// A hint that does not fit the grid (another size, a capped field) is not used.
TEST(LineOfSight, AHintThatDoesNotFitIsRefused) {
  const OccupancyGrid map(10, 10, 0.1, Vec2(0, 0)), other(10, 11, 0.1, Vec2(0, 0));
  const map::DistanceField field(map), capped(map, map::DistanceFieldOptions{true, 0.3});
  EXPECT_TRUE(ClearanceBound::FromHint(map, ClearanceHint{&map, &field, 0.2}).has_value());
  EXPECT_FALSE(ClearanceBound::FromHint(other, ClearanceHint{&map, &field, 0.2}).has_value());
  EXPECT_FALSE(ClearanceBound::FromHint(map, ClearanceHint{&map, &capped, 0.2}).has_value());
  EXPECT_FALSE(ClearanceBound::FromHint(map, ClearanceHint{}).has_value());
}

// Two blocked cells touching at a corner block a diagonal through that corner; one does not.
TEST(LineOfSight, CornerRule) {
  const OccupancyGrid both = map::testing::GridFromRows({"#.", ".#"});
  EXPECT_FALSE(LineOfSight(both, Cell{0, 0}, Cell{1, 1}));
  const OccupancyGrid one = map::testing::GridFromRows({"#.", ".."});
  EXPECT_TRUE(LineOfSight(one, Cell{0, 0}, Cell{1, 1}));
}

// SegmentClearance equals dense sampling to within the sampling error.
TEST(SegmentClearance, MatchesSampledDistances) {
  Rng rng(8);
  for (int trial = 0; trial < 40; ++trial) {
    const OccupancyGrid grid = map::testing::RandomGrid(rng, 10, 8, 0.15, 0.5);
    const Vec2 p = grid.origin_m() + Vec2(rng.Uniform(0, 5), rng.Uniform(0, 4));
    const Vec2 q = grid.origin_m() + Vec2(rng.Uniform(0, 5), rng.Uniform(0, 4));
    const int samples = 2000;
    const double sampled = std::min(1.0, SampledClearance(grid, p, q, samples));
    const double exact = SegmentClearance(grid, p, q, 1.0);
    EXPECT_LE(exact, sampled + 1e-12) << trial;
    EXPECT_GE(exact, sampled - (q - p).norm() / samples) << trial;
  }
}

// SegmentClearance is, to the bit, the least SegmentBoxDistance over every blocked cell (the
// outside blocked) capped: a brute force over all cells around the grid, on grids of every
// density and segments of every length and direction, axis-aligned and points among them.
TEST(SegmentClearance, IsTheLeastCellDistanceToTheBit) {
  Rng rng(12);
  int below_cap = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const double res = trial % 2 ? 0.05 : 1.0;
    const OccupancyGrid grid =
        map::testing::RandomGrid(rng, 30, 24, trial % 3 == 0 ? 0.01 : rng.Uniform(0.0, 0.3), res);
    const Vec2 size = res * Vec2(30, 24);
    Vec2 p = grid.origin_m() +
             Vec2(rng.Uniform(-0.1, 1.1) * size.x(), rng.Uniform(-0.1, 1.1) * size.y());
    Vec2 q = grid.origin_m() +
             Vec2(rng.Uniform(-0.1, 1.1) * size.x(), rng.Uniform(-0.1, 1.1) * size.y());
    if (trial % 7 == 0) q.y() = p.y();
    if (trial % 11 == 0) q = p;
    const double cap_m = res * rng.Uniform(0.5, 12.0);
    double best = cap_m / res;
    for (int j = -20; j < 24 + 20; ++j) {
      for (int i = -20; i < 30 + 20; ++i) {
        if (!grid.IsBlocked(Cell{i, j})) continue;
        const Vec2 a = (p - grid.origin_m()) / res, b = (q - grid.origin_m()) / res;
        best = std::min(best, SegmentBoxDistance(a, b, Vec2(i, j), Vec2(i + 1, j + 1)));
      }
    }
    const double expected = std::min(cap_m, best * res);
    ASSERT_EQ(SegmentClearance(grid, p, q, cap_m), expected) << trial;
    below_cap += expected < cap_m;
  }
  EXPECT_GT(below_cap, 200);  // segments with cells near them: where the minimum is decided
}

// DropCollinear keeps the ends and the turning cells only.
TEST(DropCollinear, KeepsEndsAndInflections) {
  const std::vector<Cell> cells{{0, 0}, {1, 0}, {2, 0}, {3, 1}, {4, 2}, {4, 3}, {4, 4}};
  const std::vector<Cell> expected{{0, 0}, {2, 0}, {4, 2}, {4, 4}};
  EXPECT_EQ(DropCollinear(cells), expected);
}

// An L-shaped corner in free space becomes a quarter arc tangent to both legs, of the
// maximum radius, and the length is the two legs less 2R plus the quarter circle.
TEST(FitArcs, QuarterArcAtARightAngle) {
  OccupancyGrid grid(20, 20, 1.0);
  SmoothingConfig config;
  config.safety_distance_m = 0.2;
  config.max_arc_radius_m = 2.0;
  const SmoothPath path = FitArcs(grid, {Vec2(5, 5), Vec2(15, 5), Vec2(15, 15)}, config);
  ASSERT_EQ(path.pieces.size(), 3u);
  const PathPiece& arc = path.pieces[1];
  EXPECT_EQ(arc.kind, PathPiece::Kind::kArc);
  EXPECT_NEAR(arc.radius_m, 2.0, 1e-12);
  EXPECT_NEAR((arc.start_m - Vec2(13, 5)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((arc.end_m - Vec2(15, 7)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((arc.centre_m - Vec2(13, 7)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(path.length_m(), 20.0 - 4.0 + 3.14159265358979323846, 1e-9);
  const PathMetrics metrics = MeasurePath(grid, path, 0.05);
  EXPECT_EQ(metrics.bends, 1);
  EXPECT_EQ(metrics.sharp_corners, 0);
  EXPECT_NEAR(metrics.total_turning_rad, 3.14159265358979323846 / 2, 1e-9);
  EXPECT_NEAR(metrics.max_arc_curvature_per_m, 0.5, 1e-12);
  EXPECT_NEAR(metrics.min_clearance_m, 5.0, 1e-9);  // capped at 5 m, never closer here
}

// Key points from geometry: a right-angle bend at (15, 5) with a 2 m arc has its key point at
// the arc's midpoint, centre (13, 7) + 2 (cos -45deg, sin -45deg), 8 m + pi/2 along the path;
// with sharp corners (radius 0) the corners themselves; the goal always last; a straight
// path has only the goal.
TEST(KeyPoints, BendsAndTheGoal) {
  OccupancyGrid grid(20, 20, 1.0);
  SmoothingConfig config;
  config.safety_distance_m = 0.2;
  config.max_arc_radius_m = 2.0;
  const std::vector<Vec2> corners{Vec2(5, 5), Vec2(15, 5), Vec2(15, 15), Vec2(5, 15)};
  const std::vector<KeyPoint> arcs = KeyPoints(FitArcs(grid, corners, config));
  ASSERT_EQ(arcs.size(), 3u);
  const double h = std::sqrt(0.5) * 2.0, quarter = 3.14159265358979323846;
  EXPECT_NEAR((arcs[0].p_m - Vec2(13 + h, 7 - h)).norm(), 0.0, 1e-9);
  EXPECT_NEAR(arcs[0].s_m, 8.0 + quarter / 2, 1e-9);
  EXPECT_NEAR((arcs[1].p_m - Vec2(13 + h, 13 + h)).norm(), 0.0, 1e-9);
  EXPECT_NEAR(arcs[1].s_m, 8.0 + quarter + 6.0 + quarter / 2, 1e-9);
  EXPECT_NEAR((arcs[2].p_m - Vec2(5, 15)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(arcs[2].s_m, 30.0 - 8.0 + 2 * quarter, 1e-9);

  config.max_arc_radius_m = 0.0;
  const std::vector<KeyPoint> sharp = KeyPoints(FitArcs(grid, corners, config));
  ASSERT_EQ(sharp.size(), 3u);
  EXPECT_NEAR((sharp[0].p_m - Vec2(15, 5)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(sharp[0].s_m, 10.0, 1e-12);
  EXPECT_NEAR((sharp[1].p_m - Vec2(15, 15)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(sharp[1].s_m, 20.0, 1e-12);
  EXPECT_NEAR(sharp[2].s_m, 30.0, 1e-12);

  const std::vector<KeyPoint> straight = KeyPoints(FitArcs(grid, {Vec2(1, 1), Vec2(9, 1)}, config));
  ASSERT_EQ(straight.size(), 1u);
  EXPECT_NEAR((straight[0].p_m - Vec2(9, 1)).norm(), 0.0, 1e-12);
  EXPECT_TRUE(KeyPoints(SmoothPath{}).empty());
}

// An obstacle inside the bend limits the arc radius so that the clearance holds.
TEST(FitArcs, ObstacleInsideTheBendShrinksTheRadius) {
  OccupancyGrid grid(20, 20, 1.0);
  // Inside the corner at (15.5, 5.5), 0.5 m from both legs: the 2 m arc would pass through it.
  grid.SetBlocked(Cell{14, 6}, true);
  SmoothingConfig config;
  config.safety_distance_m = 0.3;
  const SmoothPath path = FitArcs(grid, {Vec2(5.5, 5.5), Vec2(15.5, 5.5), Vec2(15.5, 15.5)}, config);
  const PathMetrics metrics = MeasurePath(grid, path, 0.01);
  EXPECT_GE(metrics.min_clearance_m, 0.3 - 1e-9);
  ASSERT_EQ(path.pieces.size(), 3u);
  EXPECT_LT(path.pieces[1].radius_m, 2.0);
}

// Smoothed paths of every planner on random grids: never shorter than the true any-angle
// optimum, never longer than the raw path, every segment at least the safety distance from
// obstacles unless it is an unchanged raw segment; smoothing A*'s optimal path never gives
// more than the 8-connected optimum. Theta*'s raw path obeys the same lower bound.
TEST(Smoothing, BoundsOnRandomGrids) {
  Rng rng(21);
  SmoothingConfig config;
  config.safety_distance_m = 0.0;
  for (int trial = 0; trial < 40; ++trial) {
    const OccupancyGrid grid = map::testing::RandomGrid(rng, 10, 10, 0.2, 1.0);
    const Cell start{0, 0}, goal{9, 9};
    if (grid.IsBlocked(start) || grid.IsBlocked(goal)) continue;
    const auto astar = MakeGridPlanner("astar")->Plan(grid, PlanRequest{start, goal, {}});
    if (astar.status != PlanStatus::kSuccess) continue;
    const double lower = VisibilityGraphOptimum(grid, start, goal);
    for (const std::string& name : GridPlannerNames()) {
      const auto raw = MakeGridPlanner(name)->Plan(grid, PlanRequest{start, goal, {}});
      ASSERT_EQ(raw.status, PlanStatus::kSuccess);
      EXPECT_GE(raw.length_cells, lower - 1e-9) << name << " " << trial;
      const SmoothPath smoothed = SmoothCells(grid, raw.cells, config);
      EXPECT_GE(smoothed.length_m(), lower - 1e-9) << name << " " << trial;
      EXPECT_LE(smoothed.length_m(), raw.length_cells + 1e-9) << name << " " << trial;
      for (const PathPiece& piece : smoothed.pieces) {
        if (piece.kind != PathPiece::Kind::kLine || piece.length_m() <= 1e-9) continue;
        if (raw.any_angle) {
          // Theta*'s own segments may graze a corner (DESIGN.md's rule allows it) and are
          // kept when no shortcut is clear; no segment may enter a blocked cell.
          for (int j = -1; j <= grid.height(); ++j) {
            for (int i = -1; i <= grid.width(); ++i) {
              ASSERT_FALSE(grid.IsBlocked(Cell{i, j}) &&
                           MeetsOpenSquare(piece.start_m - grid.origin_m(),
                                           piece.end_m - grid.origin_m(), i, j));  // res 1 m
            }
          }
        } else {
          EXPECT_GT(SegmentClearance(grid, piece.start_m, piece.end_m, 1.0), 0.0) << name;
        }
      }
      if (name == "astar") {
        EXPECT_LE(smoothed.length_m(), astar.length_cells + 1e-9);
      }
    }
  }
}

// With a safety distance, every shortcut keeps it: on the paper's kind of map, every planner's
// smoothed path never comes closer than the safety distance (grid segments are 0.5 m from the
// walls, farther than 0.3 m, so nothing is kept unchanged below it; Theta*'s segments that
// graze a corner are replaced by grid moves first, RegridUnsafeSegments). Measured against
// the exact segment-to-square clearance, sampled every centimetre.
TEST(Smoothing, KeepsTheSafetyDistance) {
  Rng rng(5);
  SmoothingConfig config;
  config.safety_distance_m = 0.3;
  for (int trial = 0; trial < 30; ++trial) {
    const OccupancyGrid grid = map::testing::RandomGrid(rng, 20, 20, 0.25, 1.0);
    const Cell start{0, 0}, goal{19, 19};
    if (grid.IsBlocked(start) || grid.IsBlocked(goal)) continue;
    for (const std::string& name : GlobalPlannerNames()) {
      const auto raw = MakeGridPlanner(name)->Plan(grid, PlanRequest{start, goal, {}});
      if (raw.status != PlanStatus::kSuccess) continue;
      const PathMetrics metrics = MeasurePath(grid, SmoothCells(grid, raw.cells, config), 0.01);
      EXPECT_GE(metrics.min_clearance_m, 0.3 - 1e-9) << name << " " << trial;
    }
  }
}

// A Theta* path whose corner segment grazes a wall corner is re-planned there on the grid; a
// grid path comes back as it was.
TEST(Smoothing, RegridsOnlyUnsafeAnyAngleSegments) {
  const OccupancyGrid grid = map::testing::GridFromRows({"......", "..#...", "......", "......"});
  // From (0, 0) to (4, 2) the straight segment passes the blocked cell (2, 2)'s corner (3, 2)
  // at 1 / sqrt(20) = 0.224 m: closer than 0.3 m, so it becomes grid moves; at a 0.1 m safety
  // distance it stays.
  const std::vector<Cell> corner{{0, 0}, {4, 2}};
  const std::vector<Cell> moves = RegridUnsafeSegments(grid, corner, 0.3);
  EXPECT_GT(moves.size(), 2u);
  EXPECT_EQ(moves.front(), (Cell{0, 0}));
  EXPECT_EQ(moves.back(), (Cell{4, 2}));
  for (std::size_t k = 1; k < moves.size(); ++k) {
    EXPECT_LE(std::abs(moves[k].i - moves[k - 1].i), 1);
    EXPECT_LE(std::abs(moves[k].j - moves[k - 1].j), 1);
  }
  EXPECT_EQ(RegridUnsafeSegments(grid, corner, 0.1), corner);
  const auto astar = MakeGridPlanner("astar")->Plan(grid, PlanRequest{Cell{0, 0}, Cell{5, 3}, {}});
  EXPECT_EQ(RegridUnsafeSegments(grid, astar.cells, 0.3), astar.cells);
}

}  // namespace
}  // namespace navbed::planning
