#include "planning/planners.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <thread>

#include "core/rng.hpp"
#include "map/map_io.hpp"
#include "map/moving_ai_scen.hpp"
#include "map/test_grids.hpp"
#include "planning/jump_point.hpp"
#include "planning/line_of_sight.hpp"

namespace navbed::planning {
namespace {

using map::OccupancyGrid;
constexpr double kSqrt2 = 1.41421356237309504880;

// An independent optimum: Bellman-Ford relaxation to a fixed point over the 8-connected grid
// without corner cutting, written from the Moving AI rules rather than from GridSearch.
double BruteForceOptimum(const OccupancyGrid& grid, Cell start, Cell goal) {
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> cost(grid.cell_count(), inf);
  cost[grid.Index(start)] = 0.0;
  for (bool changed = true; changed;) {
    changed = false;
    for (int j = 0; j < grid.height(); ++j) {
      for (int i = 0; i < grid.width(); ++i) {
        const Cell c{i, j};
        if (grid.IsBlocked(c) || cost[grid.Index(c)] == inf) continue;
        for (int di = -1; di <= 1; ++di) {
          for (int dj = -1; dj <= 1; ++dj) {
            const Cell n{i + di, j + dj};
            if ((di == 0 && dj == 0) || grid.IsBlocked(n)) continue;
            if (di != 0 && dj != 0 &&
                (grid.IsBlocked(Cell{i + di, j}) || grid.IsBlocked(Cell{i, j + dj}))) {
              continue;
            }
            const double next = cost[grid.Index(c)] + (di != 0 && dj != 0 ? kSqrt2 : 1.0);
            if (next < cost[grid.Index(n)] - 1e-12) {
              cost[grid.Index(n)] = next;
              changed = true;
            }
          }
        }
      }
    }
  }
  return cost[grid.Index(goal)];
}

// Every move of the path is legal: adjacent, onto free cells, no corner cutting; or, for an
// any-angle path, every segment has line of sight and the length is their Euclidean sum.
void ExpectLegalPath(const OccupancyGrid& grid, const PlanResult& result, Cell start, Cell goal) {
  ASSERT_FALSE(result.cells.empty());
  EXPECT_EQ(result.cells.front(), start);
  EXPECT_EQ(result.cells.back(), goal);
  if (result.any_angle) {
    double length = 0.0;
    for (std::size_t k = 1; k < result.cells.size(); ++k) {
      const Cell a = result.cells[k - 1], b = result.cells[k];
      ASSERT_TRUE(LineOfSight(grid, a, b)) << "segment " << k;
      length += std::hypot(b.i - a.i, b.j - a.j);
    }
    EXPECT_NEAR(result.length_cells, length, 1e-9);
    return;
  }
  for (std::size_t k = 0; k < result.cells.size(); ++k) {
    const Cell c = result.cells[k];
    ASSERT_TRUE(grid.InBounds(c));
    ASSERT_TRUE(grid.IsFree(c));
    if (k == 0) continue;
    const Cell p = result.cells[k - 1];
    const int di = c.i - p.i, dj = c.j - p.j;
    ASSERT_TRUE(std::abs(di) <= 1 && std::abs(dj) <= 1 && (di != 0 || dj != 0));
    if (di != 0 && dj != 0) {
      ASSERT_TRUE(grid.IsFree(Cell{p.i + di, p.j}) && grid.IsFree(Cell{p.i, p.j + dj}))
          << "corner cut at step " << k;
    }
  }
  EXPECT_NEAR(result.length_cells, PathLengthCells(result.cells), 1e-12);
}

// Every planner of GlobalPlannerTable() (one line in planning/planners.cpp adds one here too),
// held to the capabilities its entry claims.
class PlannerConformance : public ::testing::TestWithParam<std::string> {
 protected:
  std::unique_ptr<GlobalPlanner> planner_ = MakeGridPlanner(GetParam());
  const PlannerCapabilities capabilities_ = FindGlobalPlanner(GetParam())->capabilities;
};

// On random grids: a path exactly when the brute force finds one, legal, never shorter than
// the optimum; and the same query twice (and on a fresh instance) gives the same cells.
TEST_P(PlannerConformance, RandomGridsGiveLegalPathsNeverBelowOptimum) {
  ASSERT_NE(planner_, nullptr);
  Rng rng(11);
  for (int trial = 0; trial < 300; ++trial) {
    const OccupancyGrid grid = map::testing::RandomGrid(
        rng, static_cast<int>(rng.UniformInt(2, 20)), static_cast<int>(rng.UniformInt(2, 20)),
        rng.Uniform(0.0, 0.35), 1.0);
    const Cell start{static_cast<int>(rng.UniformInt(0, grid.width() - 1)),
                     static_cast<int>(rng.UniformInt(0, grid.height() - 1))};
    const Cell goal{static_cast<int>(rng.UniformInt(0, grid.width() - 1)),
                    static_cast<int>(rng.UniformInt(0, grid.height() - 1))};
    const PlanResult result = planner_->Plan(grid, PlanRequest{start, goal, {}});
    if (grid.IsBlocked(start)) {
      EXPECT_EQ(result.status, PlanStatus::kStartBlocked);
      continue;
    }
    if (grid.IsBlocked(goal)) {
      EXPECT_EQ(result.status, PlanStatus::kGoalBlocked);
      continue;
    }
    const double optimum = BruteForceOptimum(grid, start, goal);
    if (std::isinf(optimum)) {
      EXPECT_EQ(result.status, PlanStatus::kNoPath) << trial;
      EXPECT_TRUE(result.cells.empty());
      continue;
    }
    ASSERT_EQ(result.status, PlanStatus::kSuccess) << trial;
    ExpectLegalPath(grid, result, start, goal);
    EXPECT_EQ(result.any_angle, capabilities_.any_angle);
    if (capabilities_.optimal) {
      EXPECT_NEAR(result.length_cells, optimum, 1e-9) << trial;
    }
    if (result.any_angle) {
      // Any-angle: never longer than the 8-connected optimum, never shorter than the straight
      // line (the tighter lower bound is checked in AnyAngleBounds below).
      EXPECT_LE(result.length_cells, optimum + 1e-9) << trial;
      EXPECT_GE(result.length_cells, std::hypot(goal.i - start.i, goal.j - start.j) - 1e-9);
    } else {
      EXPECT_GE(result.length_cells, optimum - 1e-9) << trial;
    }
    const PlanResult again = planner_->Plan(grid, PlanRequest{start, goal, {}});
    EXPECT_EQ(again.cells, result.cells);
    EXPECT_EQ(MakeGridPlanner(GetParam())->Plan(grid, PlanRequest{start, goal, {}}).cells,
              result.cells);
  }
}

// A search handed the node array another search left on its thread (GridSearch passes it on)
// finds what the same planner finds on a new thread, whose searches start from fresh memory.
TEST_P(PlannerConformance, ANodeArrayHandedOnGivesWhatFreshMemoryGives) {
  Rng rng(29);
  for (int trial = 0; trial < 60; ++trial) {
    const int w = static_cast<int>(rng.UniformInt(4, 30)),
              h = static_cast<int>(rng.UniformInt(4, 30));
    const OccupancyGrid first = map::testing::RandomGrid(rng, w, h, rng.Uniform(0.0, 0.3), 1.0);
    const OccupancyGrid second = map::testing::RandomGrid(rng, w, h, rng.Uniform(0.0, 0.3), 1.0);
    const Cell start{0, 0}, goal{w - 1, h - 1};
    // Searches on the first grid leave their stamps in the array the next planner takes over.
    MakeGridPlanner(GetParam())->Plan(first, PlanRequest{Cell{w - 1, 0}, Cell{0, h - 1}, {}});
    const PlanResult handed_on =
        MakeGridPlanner(GetParam())->Plan(second, PlanRequest{start, goal, {}});
    PlanResult fresh;
    std::thread([&] {
      fresh = MakeGridPlanner(GetParam())->Plan(second, PlanRequest{start, goal, {}});
    }).join();
    EXPECT_EQ(handed_on.status, fresh.status) << trial;
    EXPECT_EQ(handed_on.cells, fresh.cells) << trial;
    EXPECT_EQ(handed_on.length_cells, fresh.length_cells) << trial;
  }
}

// Start == goal, an enclosed goal, blocked and out-of-bounds endpoints, and a budget.
TEST_P(PlannerConformance, EdgeCasesComeBackAsStatusValues) {
  const OccupancyGrid grid = map::testing::GridFromRows({".......",
                                                         "....###",
                                                         "....#..",
                                                         "....###",
                                                         "......."});
  const Cell open{0, 0}, enclosed{5, 2}, wall{4, 2};
  PlanResult same = planner_->Plan(grid, PlanRequest{open, open, {}});
  EXPECT_EQ(same.status, PlanStatus::kSuccess);
  EXPECT_EQ(same.cells, std::vector<Cell>{open});
  EXPECT_EQ(same.length_cells, 0.0);
  EXPECT_EQ(planner_->Plan(grid, PlanRequest{open, enclosed, {}}).status, PlanStatus::kNoPath);
  EXPECT_EQ(planner_->Plan(grid, PlanRequest{wall, open, {}}).status, PlanStatus::kStartBlocked);
  EXPECT_EQ(planner_->Plan(grid, PlanRequest{open, wall, {}}).status, PlanStatus::kGoalBlocked);
  EXPECT_EQ(planner_->Plan(grid, PlanRequest{Cell{-1, 0}, open, {}}).status,
            PlanStatus::kStartBlocked);
  EXPECT_EQ(planner_->Plan(grid, PlanRequest{open, Cell{7, 0}, {}}).status,
            PlanStatus::kGoalBlocked);
  const PlanResult budget = planner_->Plan(grid, PlanRequest{open, Cell{6, 4}, PlanBudget{2, 0}});
  EXPECT_EQ(budget.status, PlanStatus::kBudgetExhausted);
  EXPECT_LE(budget.expanded, 2);
}

// A time budget: 1 ns is over before the first check (every 1024 expansions), so a search
// that needs more than that many expansions stops there. Across maze512's longest problem
// every planner does.
TEST_P(PlannerConformance, TimeBudgetStopsTheSearch) {
  const map::OccupancyGrid grid = map::LoadMovingAiMap(std::string(NAVBED_SOURCE_DIR) +
                                                       "/assets/maps/movingai/maze512-1-0.map");
  const auto problems = map::LoadScen(std::string(NAVBED_SOURCE_DIR) + "/assets/maps/movingai/maze512-1-0.map.scen");
  const auto longest = std::max_element(problems.begin(), problems.end(), [](const auto& a, const auto& b) {
    return a.optimal_length < b.optimal_length;
  });
  const PlanResult r = planner_->Plan(grid, PlanRequest{longest->start(), longest->goal(), PlanBudget{0, 1e-9}});
  EXPECT_EQ(r.status, PlanStatus::kBudgetExhausted);
  EXPECT_TRUE(r.cells.empty());
  EXPECT_LE(r.expanded, 2 * 1024 + 1);  // improved A* may run two passes
}

// A planner claiming the 4-neighbourhood plans there with orthogonal moves only, at the
// 4-connected optimum (Manhattan length in an open room) when it claims optimality; one that
// does not claim it is not made for it.
TEST_P(PlannerConformance, FourConnectedExactlyWhenClaimed) {
  const auto four = MakeGridPlanner(GetParam(), Connectivity::kFour);
  ASSERT_EQ(four != nullptr, capabilities_.four_connected);
  if (!four) return;
  const OccupancyGrid grid(9, 7, 1.0);
  const PlanResult r = four->Plan(grid, PlanRequest{Cell{1, 1}, Cell{7, 5}, {}});
  ASSERT_EQ(r.status, PlanStatus::kSuccess);
  for (std::size_t k = 1; k < r.cells.size(); ++k) {
    EXPECT_EQ(std::abs(r.cells[k].i - r.cells[k - 1].i) + std::abs(r.cells[k].j - r.cells[k - 1].j),
              1);
  }
  if (capabilities_.optimal) {
    EXPECT_NEAR(r.length_cells, 6.0 + 4.0, 1e-12);
  }
}

INSTANTIATE_TEST_SUITE_P(AllGridPlanners, PlannerConformance,
                         ::testing::ValuesIn(GlobalPlannerNames()));

const std::string kMovingAi = std::string(NAVBED_SOURCE_DIR) + "/assets/maps/movingai/";

// Runs `planner` on the .scen lines (every line, or every k-th for a seeded sample of
// `sample` lines) and checks each length against the file's optimum.
void CheckAgainstScen(const std::string& planner_name, const std::string& map_name,
                      std::size_t sample, bool optimal) {
  const std::string scen = kMovingAi + map_name + ".map.scen";
  std::vector<map::ScenProblem> problems = map::LoadScen(scen);
  const OccupancyGrid grid = map::LoadMovingAiMap(kMovingAi + map_name + ".map");
  if (sample > 0 && sample < problems.size()) {
    Rng rng = Rng::ForStream(1, map_name);
    for (std::size_t k = 0; k < sample; ++k) {  // partial Fisher-Yates
      std::swap(problems[k], problems[k + static_cast<std::size_t>(rng.UniformInt(
                                               0, static_cast<std::int64_t>(problems.size() - k - 1)))]);
    }
    problems.resize(sample);
  }
  auto planner = MakeGridPlanner(planner_name);
  for (const map::ScenProblem& problem : problems) {
    const PlanResult result = planner->Plan(grid, PlanRequest{problem.start(), problem.goal(), {}});
    ASSERT_EQ(result.status, PlanStatus::kSuccess) << map_name << ":" << problem.line;
    const double relative = (result.length_cells - problem.optimal_length) / problem.optimal_length;
    if (optimal) {
      ASSERT_LE(std::abs(relative), 1e-5) << planner_name << " " << map_name << ":" << problem.line;
    } else {
      ASSERT_GE(relative, -1e-5) << planner_name << " " << map_name << ":" << problem.line;
    }
  }
}

// A*, Dijkstra and JPS equal the benchmark optimum on every line of the small maps and on 200
// seeded lines of each 512x512 map; BFS and the improved A* are never below it.
TEST(ScenOptima, OptimalPlannersMatchEveryBenchmarkLine) {
  for (const char* planner : {"astar", "dijkstra", "jps"}) {
    for (const char* map_name : {"random-32-32-10", "room-32-32-4", "maze-32-32-2", "arena",
                                 "den312d"}) {
      CheckAgainstScen(planner, map_name, 0, true);
    }
    for (const char* map_name : {"random512-10-0", "maze512-1-0", "8room_000"}) {
      CheckAgainstScen(planner, map_name, 200, true);
    }
  }
}

TEST(ScenOptima, SuboptimalPlannersNeverBeatTheOptimum) {
  for (const char* planner : {"bfs", "improved"}) {
    for (const char* map_name : {"random-32-32-10", "room-32-32-4", "maze-32-32-2", "arena",
                                 "den312d", "lak303d"}) {
      CheckAgainstScen(planner, map_name, 0, false);
    }
  }
}

// A start inside a U whose opening faces away from the goal defeats the five directions
// (no move away from the goal is ever allowed), so the improved A* falls back to eight.
// PlanForDisc hands Theta* the map's field as a hint for the inflated grid's lines of sight:
// the same path, to the bit, as planning on the inflated grid alone (its own field).
TEST(ThetaStar, TheInflationHintGivesTheSamePath) {
  Rng rng(41);
  int found = 0;
  for (int trial = 0; trial < 80; ++trial) {
    const double res = trial % 2 ? 0.05 : 1.0;
    const OccupancyGrid map = map::testing::RandomGrid(rng, 80, 60, rng.Uniform(0.0, 0.03), res);
    const map::DistanceField field(map);
    const double radius_m = res * rng.Uniform(0.3, 3.0);
    const Cell start{static_cast<int>(rng.UniformInt(0, 79)),
                     static_cast<int>(rng.UniformInt(0, 59))};
    const Cell goal{static_cast<int>(rng.UniformInt(0, 79)),
                    static_cast<int>(rng.UniformInt(0, 59))};
    const PlanResult hinted =
        PlanForDisc(*MakeGridPlanner("theta"), map, field, start, goal, radius_m);
    const PlanResult alone = PlanOnInflated(*MakeGridPlanner("theta"), map,
                                            map::Inflate(map, field, radius_m), start, goal);
    EXPECT_EQ(hinted.status, alone.status) << trial;
    EXPECT_EQ(hinted.cells, alone.cells) << trial;
    EXPECT_EQ(hinted.length_cells, alone.length_cells) << trial;
    found += hinted.status == PlanStatus::kSuccess && hinted.cells.size() > 2;
  }
  EXPECT_GT(found, 20);  // paths with corners, where lines of sight were decided
}

TEST(ImprovedAStar, FallsBackToEightDirectionsInAUTrap) {
  const OccupancyGrid grid = map::testing::GridFromRows({".......",
                                                         ".......",
                                                         ".#####.",
                                                         ".#...#.",
                                                         ".#...#.",
                                                         "......."});
  ImprovedAStar planner;
  const PlanResult trapped = planner.Plan(grid, PlanRequest{Cell{3, 1}, Cell{3, 5}, {}});
  ASSERT_EQ(trapped.status, PlanStatus::kSuccess);
  EXPECT_TRUE(trapped.fallback);
  ExpectLegalPath(grid, trapped, Cell{3, 1}, Cell{3, 5});
  const PlanResult open = planner.Plan(grid, PlanRequest{Cell{0, 0}, Cell{6, 5}, {}});
  ASSERT_EQ(open.status, PlanStatus::kSuccess);
  EXPECT_FALSE(open.fallback);
}

// JPS's 64-cells-a-word scans give the same paths and expansions as cell-by-cell scans, on
// random grids (odd widths exercise the padding bits) and on a benchmark map, and the bit
// lines follow the grid when it changes between queries.
TEST(JumpPointSearch, BitScansMatchCellScans) {
  Rng rng(17);
  JumpPointSearch bits(true), cells(false);
  for (int trial = 0; trial < 300; ++trial) {
    const OccupancyGrid grid = map::testing::RandomGrid(
        rng, static_cast<int>(rng.UniformInt(1, 150)), static_cast<int>(rng.UniformInt(1, 150)),
        rng.Uniform(0.0, 0.4), 1.0);
    for (int k = 0; k < 5; ++k) {
      const PlanRequest request{
          Cell{static_cast<int>(rng.UniformInt(0, grid.width() - 1)),
               static_cast<int>(rng.UniformInt(0, grid.height() - 1))},
          Cell{static_cast<int>(rng.UniformInt(0, grid.width() - 1)),
               static_cast<int>(rng.UniformInt(0, grid.height() - 1))},
          {}};
      const PlanResult a = bits.Plan(grid, request), b = cells.Plan(grid, request);
      ASSERT_EQ(a.status, b.status) << trial;
      ASSERT_EQ(a.cells, b.cells) << trial;
      ASSERT_EQ(a.expanded, b.expanded) << trial;
    }
  }
  OccupancyGrid changing = map::LoadMovingAiMap(kMovingAi + "den312d.map");
  const PlanRequest request{Cell{5, 5}, Cell{40, 70}, {}};
  for (int k = 0; k < 3; ++k) {
    ASSERT_EQ(bits.Plan(changing, request).cells, cells.Plan(changing, request).cells);
    for (int n = 0; n < 200; ++n) {  // change the same grid object in place
      const Cell c{static_cast<int>(rng.UniformInt(0, changing.width() - 1)),
                   static_cast<int>(rng.UniformInt(0, changing.height() - 1))};
      if (c != request.start && c != request.goal) changing.SetBlocked(c, !changing.IsBlocked(c));
    }
  }
}

// A wall 3 cells thick with a one-cell gap at row 15, and the band of cells within 4 of it
// (columns 14-24), the ends 10 rows off the gap's row and 8 columns from it: every shortest path
// takes a diagonal at each column there, so through the band; the path that crosses the band
// least instead gets to the gap's row before the band and crosses it along that row, one cell a
// column (4 + 3 + 4), longer.
TEST(PlanAcrossBand, CrossesTheBandStraightThroughTheGap) {
  OccupancyGrid grid(40, 30, 1.0), band(40, 30, 1.0);
  for (int j = 0; j < 30; ++j) {
    for (int i = 18; i <= 20; ++i) grid.SetBlocked(Cell{i, j}, j != 15);
    for (int i = 14; i <= 24; ++i) band.SetBlocked(Cell{i, j}, true);
  }
  const auto off_row = [&](const PlanResult& r) {
    return std::count_if(r.cells.begin(), r.cells.end(),
                         [&](Cell c) { return band.IsBlocked(c) && c.j != 15; });
  };
  const PlanResult straight = PlanAcrossBand(grid, grid, band, Cell{10, 25}, Cell{28, 5}, 10.0);
  ASSERT_EQ(straight.status, PlanStatus::kSuccess);
  EXPECT_EQ(off_row(straight), 0);
  EXPECT_EQ(std::count_if(straight.cells.begin(), straight.cells.end(),
                          [&](Cell c) { return band.IsBlocked(c); }),
            4 + 3 + 4);
  EXPECT_DOUBLE_EQ(straight.length_cells, PathLengthCells(straight.cells));
  const PlanResult shortest = PlanAcrossBand(grid, grid, band, Cell{10, 25}, Cell{28, 5}, 1.0);
  ASSERT_EQ(shortest.status, PlanStatus::kSuccess);
  EXPECT_GT(off_row(shortest), 0);
  EXPECT_LT(shortest.length_cells, straight.length_cells);
}

}  // namespace
}  // namespace navbed::planning
