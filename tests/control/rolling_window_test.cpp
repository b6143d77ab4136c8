#include "control/rolling_window.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/angles.hpp"
#include "core/rng.hpp"
#include "map/distance_field.hpp"

namespace navbed::control {
namespace {

// A scan that sees an obstacle missing from the known map: its cells are reported unknown,
// the window holds both it and the known walls, and the clearance is measured to it.
TEST(RollingWindow, FusesTheKnownMapWithTheScan) {
  map::OccupancyGrid known(20, 20, 1.0);
  for (int j = 0; j < 20; ++j) known.SetBlocked(Cell{8, j}, true);  // a known wall, x in [8, 9]
  // The robot at (10.5, 10.5) facing +x; one beam ahead hits something at x = 12.25 (unknown).
  const std::vector<double> angles{0.0, kPi};
  const std::vector<double> ranges{1.75, 1.5};  // ahead: unknown box; behind: the known wall
  RollingWindow window(known, RollingWindowConfig{6.0, 0.1, 2.0});
  window.Update(ScanView{Pose2{Vec2(10.5, 10.5), 0.0}, &angles, &ranges, 6.0});
  ASSERT_EQ(window.unknown_cells().size(), 1u);
  EXPECT_EQ(window.unknown_cells()[0], (Cell{12, 10}));
  // The window spans x, y in [7.5, 13.5]: the hit and the known wall are both in it.
  const auto hit = window.grid().CellContaining(Vec2(12.25, 10.5));
  const auto wall = window.grid().CellContaining(Vec2(8.5, 10.5));
  ASSERT_TRUE(hit && wall);
  EXPECT_TRUE(window.grid().IsBlocked(*hit));
  EXPECT_TRUE(window.grid().IsBlocked(*wall));
  // Clearance from the robot's centre: 1.5 m to the known wall (the hit's window cell is 1.7 m
  // away), as a lower bound within one window cell diagonal (the point lies off the window's
  // cell centres); nearer the hit, the hit.
  EXPECT_LE(window.Clearance(Vec2(10.5, 10.5)), 1.5 + 1e-9);
  EXPECT_GE(window.Clearance(Vec2(10.5, 10.5)), 1.5 - 0.1 * std::sqrt(2.0) - 1e-9);
  EXPECT_NEAR(window.Clearance(Vec2(11.85, 10.55)), 0.35, 1e-9);  // a cell centre, to x = 12.2
  // Outside the window only the known map counts: at the fine cell centre (0.45, 0.45) the
  // nearest obstacle is the closed border, 0.45 m away; far from everything, the cap.
  EXPECT_NEAR(window.Clearance(Vec2(0.45, 0.45)), 0.45, 1e-12);
  EXPECT_DOUBLE_EQ(window.Clearance(Vec2(4.05, 10.05)), 2.0);
  EXPECT_DOUBLE_EQ(window.Clearance(Vec2(-1.0, 3.0)), 0.0);  // outside the map: blocked
}

// Returns on a cell edge belong to the cell beyond it along the beam, even for a beam that
// grazes the face: the obstacle is where the beam was going.
TEST(CellBeyond, EdgesBelongToTheCellAhead) {
  const map::OccupancyGrid grid(10, 10, 1.0);
  const Vec2 up_and_right = Vec2(1.0, 0.01).normalized();  // grazing a horizontal face
  EXPECT_EQ(*CellBeyond(grid, Vec2(3.4, 7.0), up_and_right), (Cell{3, 7}));
  EXPECT_EQ(*CellBeyond(grid, Vec2(3.4, 7.0), Vec2(1.0, -0.01).normalized()), (Cell{3, 6}));
  EXPECT_EQ(*CellBeyond(grid, Vec2(5.0, 2.5), Vec2(-1.0, 0.0)), (Cell{4, 2}));
  EXPECT_EQ(*CellBeyond(grid, Vec2(5.0, 2.5), Vec2(1.0, 0.0)), (Cell{5, 2}));
  EXPECT_EQ(*CellBeyond(grid, Vec2(5.5, 2.5), Vec2(-1.0, 0.0)), (Cell{5, 2}));  // inside a cell
  EXPECT_FALSE(CellBeyond(grid, Vec2(10.0, 2.5), Vec2(1.0, 0.0)));
}

// The edge rule as the header states it, written with std::round: within 1 % of a cell of the
// nearest grid line on an axis the beam moves along, the cell beyond that line; else the cell
// holding the point. CellBeyond must give the same cell and edge flag at random points and at
// points a few ulps either side of the tolerance and of the lines themselves.
TEST(CellBeyond, IsTheNearestLineRuleEverywhere) {
  // (1 m cells at the origin: the points' cell coordinates are the coordinates drawn, to the bit.)
  const map::OccupancyGrid grid(40, 30, 1.0);
  const auto rule = [&](const Vec2& p, const Vec2& d, bool& edge) {
    const Vec2 local = (p - grid.origin_m()) / grid.resolution_m();
    edge = false;
    const auto axis = [&](double x, double dx) {
      if (std::abs(x - std::round(x)) < 0.01 && dx != 0.0) {
        edge = true;
        return static_cast<int>(std::round(x)) - (dx < 0.0 ? 1 : 0);
      }
      return static_cast<int>(std::floor(x));
    };
    return Cell{axis(local.x(), d.x()), axis(local.y(), d.y())};
  };
  Rng rng(7);
  int checked = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    // Cell coordinates: random, or a line plus or minus (the tolerance) plus a few ulps.
    const auto coordinate = [&](int cells) {
      const double line = std::floor(rng.Uniform(0.0, cells - 1.0));
      switch (trial % 4) {
        case 0:
          return rng.Uniform(0.0, double(cells));
        case 1:
          return line;
        default: {
          const double off = (trial % 4 == 2 ? 0.01 : 0.0) * (rng.Uniform(0.0, 1.0) < 0.5 ? -1 : 1);
          double x = line + off;
          for (int k = static_cast<int>(rng.Uniform(-4.0, 4.0)); k != 0; k += k > 0 ? -1 : 1)
            x = std::nextafter(x, k > 0 ? 1e9 : -1e9);
          return x;
        }
      }
    };
    const Vec2 local(coordinate(grid.width()), coordinate(grid.height()));
    const Vec2 p = grid.origin_m() + grid.resolution_m() * local;
    const double a = rng.Uniform(-kPi, kPi);
    const Vec2 d =
        trial % 7 == 0 ? Vec2(trial % 2 ? 1.0 : -1.0, 0.0) : Vec2(std::cos(a), std::sin(a));
    bool expected_edge = false, edge = true;
    const Cell expected = rule(p, d, expected_edge);
    const auto got = CellBeyond(grid, p, d, &edge);
    ASSERT_EQ(got.has_value(), grid.InBounds(expected)) << trial;
    if (!got) continue;
    ASSERT_EQ(*got, expected) << trial << " at " << local.transpose();
    ASSERT_EQ(edge, expected_edge) << trial;
    ++checked;
  }
  EXPECT_GT(checked, 15000);
}

// A lone return on a cell's edge does not make the cell an unknown obstacle; two do.
TEST(RollingWindow, EdgeReturnsNeedASecond) {
  const map::OccupancyGrid known(20, 20, 1.0);
  RollingWindow window(known);
  const std::vector<double> one_angle{0.0}, one_range{1.5};  // from x = 10.5: x = 12.0, an edge
  window.Update(ScanView{Pose2{Vec2(10.5, 10.5), 0.0}, &one_angle, &one_range, 6.0});
  EXPECT_TRUE(window.unknown_cells().empty());
  const double a = std::atan2(0.2, 1.5);  // a second return on the same face, at y = 10.7
  const std::vector<double> two_angles{0.0, a}, two_ranges{1.5, std::hypot(1.5, 0.2)};
  window.Update(ScanView{Pose2{Vec2(10.5, 10.5), 0.0}, &two_angles, &two_ranges, 6.0});
  ASSERT_EQ(window.unknown_cells().size(), 1u);
  EXPECT_EQ(window.unknown_cells()[0], (Cell{12, 10}));
}

// A beam that returns nothing marks nothing; the known map alone remains.
TEST(RollingWindow, MaxRangeBeamsMarkNothing) {
  const map::OccupancyGrid known(20, 20, 1.0);
  const std::vector<double> angles{0.0};
  const std::vector<double> ranges{6.0};
  RollingWindow window(known);
  window.Update(ScanView{Pose2{Vec2(10.0, 10.0), 0.0}, &angles, &ranges, 6.0});
  EXPECT_TRUE(window.unknown_cells().empty());
  EXPECT_EQ(window.grid().BlockedCount(), 0u);
}

// A return 3 cm short of a cell's face (noise) marks the free cell in front; looked up 6 cm
// behind the return, the cell itself; and never more than a quarter cell behind (a 0.9 m
// step would carry a return 0.2 m inside cell 5 into cell 6).
TEST(RollingWindow, BehindReturnLooksPastNoise) {
  const map::OccupancyGrid known(20, 20, 1.0);
  const std::vector<double> angles{0.0};
  const std::vector<double> short_of_face{5.0 - 0.03 - 2.5}, inside{5.2 - 2.5};
  const Pose2 pose{Vec2(2.5, 10.5), 0.0};
  const auto marked = [&](double behind_m, const std::vector<double>& ranges) {
    RollingWindowConfig config;
    config.behind_return_m = behind_m;
    RollingWindow window(known, config);
    window.Update(ScanView{pose, &angles, &ranges, 6.0});
    return window.unknown_cells();
  };
  EXPECT_EQ(marked(0.0, short_of_face), std::vector<Cell>{Cell(4, 10)});
  EXPECT_EQ(marked(0.06, short_of_face), std::vector<Cell>{Cell(5, 10)});
  EXPECT_EQ(marked(0.9, inside), std::vector<Cell>{Cell(5, 10)});  // 5.45 m, not 6.1 m
}

// Brute force: on random known maps and random scans, the clearance at every window cell
// centre equals min(reach, the distance to the nearest known blocked square, the map's border
// and the fine square of each hit that the known map does not explain inside the window).
// The body of the two tests below: `max_fine_cells` decides whether the known map's fine
// field covers the whole map or a tile around the robot.
void CheckClearanceAgainstBruteForce(std::size_t max_fine_cells, bool expect_tiled, int width, int height) {
  Rng rng(42);
  for (int trial = 0; trial < 20; ++trial) {
    map::OccupancyGrid known(width, height, 0.5, Vec2(-1.0, 2.0));
    for (int k = 0; k < 25 * width * height / 120; ++k) {
      known.SetBlocked(Cell{static_cast<int>(rng.UniformInt(0, width - 1)), static_cast<int>(rng.UniformInt(0, height - 1))}, true);
    }
    const double res = 0.1, reach = 0.8, size = 2.0;
    RollingWindowConfig config{size, res, reach};
    config.max_fine_cells = max_fine_cells;
    RollingWindow window(known, config);
    ASSERT_DOUBLE_EQ(window.resolution_m(), 0.1);
    ASSERT_EQ(window.tiled(), expect_tiled);
    const Pose2 pose{Vec2(rng.Uniform(0.0, 0.5 * width - 1.0), rng.Uniform(3.0, 0.5 * height + 1.5)), rng.Uniform(-kPi, kPi)};
    std::vector<double> angles, ranges;
    std::vector<Vec2> hits;  // the centres of the fine cells the returns end in
    for (int b = 0; b < 12; ++b) {
      // A return that ends well inside a fine cell: aim at a fine cell centre.
      const Vec2 target(-1.0 + res * (std::floor(rng.Uniform(0.0, 5.0 * width)) + 0.5),
                        2.0 + res * (std::floor(rng.Uniform(0.0, 5.0 * height)) + 0.5));
      const Vec2 d = target - pose.p_m;
      if (d.norm() < 0.2) continue;
      // The window spans pose +- size / 2 snapped to the fine lattice: within one cell of its
      // edge a hit may fall either side, so such beams are left out.
      const double dx = std::abs(d.x()), dy = std::abs(d.y()), half = 0.5 * size;
      const bool inside = dx < half - res && dy < half - res;
      const bool outside = dx > half + res || dy > half + res;
      const auto known_cell = known.CellContaining(target);
      const bool unexplained = known_cell && known.IsFree(*known_cell);
      if (unexplained && !inside && !outside) continue;
      angles.push_back(std::atan2(d.y(), d.x()) - pose.yaw_rad);
      ranges.push_back(d.norm() - 0.25 * res);  // the window nudges the hit by res / 4
      if (unexplained && inside) hits.push_back(target);
    }
    window.Update(ScanView{pose, &angles, &ranges, 10.0});  // every return is nearer
    const auto box = [](const Vec2& p, const Vec2& lo, double side) {
      const Vec2 q = p.cwiseMax(lo).cwiseMin(lo + Vec2(side, side));
      return (p - q).norm();
    };
    const map::OccupancyGrid& g = window.grid();
    for (int j = 0; j < g.height(); ++j) {
      for (int i = 0; i < g.width(); ++i) {
        const Vec2 p = g.CellCenter(Cell{i, j});
        const Vec2 lo = known.origin_m(), hi = lo + 0.5 * Vec2(width, height);
        double expected = reach;
        const bool in_map = (p.array() > lo.array()).all() && (p.array() < hi.array()).all();
        expected = in_map ? std::min({expected, p.x() - lo.x(), hi.x() - p.x(), p.y() - lo.y(), hi.y() - p.y()}) : 0.0;
        for (std::size_t c = 0; c < known.cell_count(); ++c) {
          const Cell cell = known.CellAt(c);
          if (known.IsBlocked(cell)) expected = std::min(expected, box(p, known.CellCenter(cell) - Vec2(0.25, 0.25), 0.5));
        }
        for (const Vec2& h : hits) expected = std::min(expected, box(p, h - Vec2(0.05, 0.05), 0.1));
        EXPECT_NEAR(window.Clearance(p), expected, 1e-9) << "trial " << trial << " at " << p.transpose();
      }
    }
  }
}

// Off the cell centres the clearance is a lower bound of the true distance: at random points
// of random maps never above the brute force, and on average less than 0.4 times as far
// below it as the bound of one centre alone, d(c) - |p - c| (measured: 0.0095 against 0.031 m
// on 0.1 m cells; the worst cases, on ridges between two obstacles, 0.11 against 0.13 m).
TEST(RollingWindow, ClearanceOffCentresIsATightLowerBound) {
  Rng rng(21);
  const double res = 0.1, half_diagonal = 0.5 * res * std::sqrt(2.0);  // one cell's
  double worst = 0.0, worst_one_centre = 0.0, sum = 0.0, sum_one_centre = 0.0;
  int n = 0;
  for (int trial = 0; trial < 20; ++trial) {
    map::OccupancyGrid known(16, 16, 0.5);
    for (std::size_t c = 0; c < known.cell_count(); ++c) {
      if (rng.Bernoulli(0.15)) known.SetBlocked(known.CellAt(c), true);
    }
    RollingWindow window(known, RollingWindowConfig{6.0, res, 3.0});
    const std::vector<double> none;
    window.Update(ScanView{Pose2{Vec2(4.0, 4.0), 0.0}, &none, &none, 10.0});
    for (int k = 0; k < 400; ++k) {
      const Vec2 p(rng.Uniform(0.01, 7.99), rng.Uniform(0.01, 7.99));
      const double truth = map::PointClearance(known, p, 3.0);
      if (truth >= 2.5) continue;  // the cap
      const double bound = window.Clearance(p);
      ASSERT_LE(bound, truth + 1e-12) << p.transpose();
      const Vec2 centre = res * ((p / res).array().floor() + 0.5).matrix();
      const double one_centre = std::max(0.0, window.Clearance(centre) - (p - centre).norm());
      worst = std::max(worst, truth - bound);
      worst_one_centre = std::max(worst_one_centre, truth - one_centre);
      sum += truth - bound, sum_one_centre += truth - one_centre, ++n;
    }
  }
  EXPECT_LT(sum, 0.4 * sum_one_centre);
  EXPECT_LE(worst, worst_one_centre);
  EXPECT_LE(worst, 2.0 * half_diagonal);
  std::printf(
      "clearance lower bound, shortfall mean %.4f worst %.4f m (one centre: %.4f, %.4f m), cell "
      "%.2f m\n",
      sum / n, worst, sum_one_centre / n, worst_one_centre, res);
}

TEST(RollingWindow, ClearanceEqualsBruteForceOverTheFusedWindow) {
  CheckClearanceAgainstBruteForce(kMaxFineCells, false, 12, 10);
}

// A map too large for one fine field gets a tile around the robot, past the map's border
// where the robot is near it: the same clearances, to the bit. Once on the small map (a cap
// of 1000 fine cells for its 3000), once on a 40 x 30 m map that the 27.6 m tile does not
// cover.
TEST(RollingWindow, TiledFineFieldGivesTheSameClearances) {
  CheckClearanceAgainstBruteForce(1000, true, 12, 10);
  CheckClearanceAgainstBruteForce(1000, true, 80, 60);
}

// Mapless (a known map without a blocked cell), the window answers for the open middle of the
// map without reading the known map's field: the same clearances to the bit as a window that
// reads it everywhere (the same map with one blocked cell in a far corner, which changes no
// field value more than 2 m from it), at random points on and off the map, near its border
// and near the scan's returns.
TEST(RollingWindow, MaplessClearancesAreTheFieldsToTheBit) {
  Rng rng(9);
  int near_border = 0;
  for (int trial = 0; trial < 10; ++trial) {
    const map::OccupancyGrid known(24, 20, 0.5, Vec2(-1.0, 2.0));  // 12 m x 10 m, nothing known
    map::OccupancyGrid cornered = known;
    cornered.SetBlocked(Cell{0, 0}, true);
    const RollingWindowConfig config{4.0, 0.1, 0.8};
    RollingWindow a(known, config), b(cornered, config);
    const Pose2 pose{Vec2(rng.Uniform(2.0, 10.0), rng.Uniform(5.0, 11.0)), rng.Uniform(-kPi, kPi)};
    std::vector<double> angles, ranges;
    for (int k = 0; k < 40; ++k) {
      angles.push_back(rng.Uniform(-kPi, kPi));
      ranges.push_back(rng.Uniform(0.3, 1.9));
    }
    const ScanView scan{pose, &angles, &ranges, 10.0};
    a.Update(scan);
    b.Update(scan);
    const Vec2 corner = known.CellCenter(Cell{0, 0});
    for (int k = 0; k < 4000; ++k) {
      const Vec2 p = k % 2 ? pose.p_m + Vec2(rng.Uniform(-2.5, 2.5), rng.Uniform(-2.5, 2.5))
                           : Vec2(rng.Uniform(-2.0, 12.0), rng.Uniform(1.0, 13.0));
      if ((p - corner).norm() < 2.0) continue;
      ASSERT_EQ(a.Clearance(p), b.Clearance(p)) << trial << ": " << p.transpose();
      near_border += a.Clearance(p) < 0.8 && a.KnownClearance(p) < 1.0;
    }
  }
  EXPECT_GT(near_border, 1000);  // where the known map's field decides
}

}  // namespace
}  // namespace navbed::control
