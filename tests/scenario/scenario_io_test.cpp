#include "scenario/scenario_io.hpp"

#include <gtest/gtest.h>

namespace navbed::scenario {
namespace {

// A valid 6x4 scenario; tests replace one line to break one rule at a known place.
const char* const kBase = R"(map:
  resolution_m: 1.0
  rows: |
    ......
    ..#...
    ......
    ......
start: {x_m: 0.5, y_m: 0.5}
goal: {x_m: 5.5, y_m: 3.5}
)";

std::string ErrorOf(const std::string& text, const std::vector<Override>& overrides = {}) {
  try {
    ParseScenario(text, "t.yaml", overrides);
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

// The base scenario is valid and every default is as documented in scenario.hpp.
TEST(ParseScenario, BaseIsValidWithDocumentedDefaults) {
  const LoadedScenario loaded = ParseScenario(kBase, "dir/t.yaml");
  const Scenario& s = loaded.scenario;
  EXPECT_EQ(s.name, "t");
  EXPECT_EQ(loaded.grid.width(), 6);
  EXPECT_EQ(loaded.grid.height(), 4);
  EXPECT_TRUE(loaded.grid.IsBlocked(Cell{2, 2}));
  EXPECT_DOUBLE_EQ(s.planner.dwa.heading, 0.3);
  EXPECT_DOUBLE_EQ(s.planner.dwa.velocity, 0.2);
  EXPECT_DOUBLE_EQ(s.planner.dwa.path, 0.3);
  EXPECT_DOUBLE_EQ(s.planner.dwa.clearance, 0.2);
  EXPECT_EQ(s.planner.global, "improved");
  EXPECT_DOUBLE_EQ(s.sim.physics_hz, 240.0);
  EXPECT_DOUBLE_EQ(s.goal.tolerance_m, 0.3);
}

struct RuleCase {
  const char* rule;         // what the case breaks
  std::string text;         // the whole scenario
  std::vector<Override> overrides;
  const char* expected;     // the exact message
};

std::string With(const std::string& extra) { return std::string(kBase) + extra; }

/// kBase (or `text`) with the first occurrence of `from` replaced by `to` (checked).
std::string Replace(const std::string& from, const std::string& to, std::string text = kBase) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

// One rejection per validation rule, each message naming file, line, column, field and rule.
TEST(ParseScenario, EachRuleRejectsWithALocatedMessage) {
  const RuleCase cases[] = {
      {"unknown key",
       With("robot: {radius_m: 0.2, colour: red}\n"),
       {},
       "t.yaml:10:24: robot.colour: unknown key (known here: radius_m, footprint_m, max_speed_mps, "
       "max_yaw_rate_radps, max_accel_mps2, max_yaw_accel_radps2, wheel_radius_m, wheel_base_m, "
       "max_reverse_speed_mps)"},
      {"unknown top-level key",
       With("colour: red\n"),
       {},
       "t.yaml:10:1: colour: unknown key (known here: name, seed, map, start, goal, robot, "
       "motors, lidar, planner, unknown_obstacles, dynamic_obstacles, crowd, tracker, sim, "
       "benchmark, debug)"},
      {"number expected",
       With("robot: {max_speed_mps: fast}\n"),
       {},
       "t.yaml:10:24: robot.max_speed_mps = fast: must be a number"},
      {"mapping expected",
       With("robot: 3\n"),
       {},
       "t.yaml:10:8: robot = 3: must be a mapping of keys to values"},
      {"list expected",
       With("dynamic_obstacles: {shape: box}\n"),
       {},
       "t.yaml:10:20: dynamic_obstacles = a mapping: must be a list"},
      {"NaN",
       With("robot: {radius_m: .nan}\n"),
       {},
       "t.yaml:10:19: robot.radius_m = .nan: must be a finite number"},
      {"inf",
       With("sim: {time_limit_s: .inf}\n"),
       {},
       "t.yaml:10:21: sim.time_limit_s = .inf: must be a finite number"},
      {"positive",
       With("robot: {max_accel_mps2: 0}\n"),
       {},
       "t.yaml:10:25: robot.max_accel_mps2 = 0: must be > 0"},
      {"non-negative",
       With("lidar: {noise_std_m: -0.1}\n"),
       {},
       "t.yaml:10:22: lidar.noise_std_m = -0.1: must be >= 0"},
      {"integer",
       With("lidar: {beams: 3.5}\n"),
       {},
       "t.yaml:10:16: lidar.beams = 3.5: must be an integer"},
      {"integer range",
       With("lidar: {beams: 0}\n"),
       {},
       "t.yaml:10:16: lidar.beams = 0: must be in [1, 100000]"},
      {"seed", With("seed: -1\n"), {}, "t.yaml:10:7: seed = -1: must be an integer >= 0"},
      {"boolean",
       Replace("map:\n", "map:\n  unknown_is_blocked: maybe\n"),
       {},
       "t.yaml:2:23: map.unknown_is_blocked = maybe: must be true or false"},
      {"choice",
       With("planner: {global: rrt}\n"),
       {},
       "t.yaml:10:19: planner.global = rrt: must be one of: dijkstra bfs astar improved jps theta "
       "none"},
      {"required",
       "map: {rows: '..'}\nstart: {x_m: 0.5, y_m: 0.5}\n",
       {},
       "t.yaml:1:1: goal: is required"},
      {"required nested",
       "map: {rows: '..'}\nstart: {x_m: 0.5}\ngoal: {x_m: 1.5, y_m: 0.5}\n",
       {},
       "t.yaml:2:8: start.y_m: is required"},
      {"duplicate key", With("seed: 1\nseed: 2\n"), {}, "t.yaml:11:1: seed: duplicate key"},
      {"rows and file",
       Replace("map:\n", "map:\n  file: x.map\n"),
       {},
       "t.yaml:2:3: map: give exactly one of rows (inline), file (.map or ROS .yaml), random and "
       "extent"},
      {"rows and random",
       Replace("map:\n", "map:\n  random: {width: 6, height: 4}\n"),
       {},
       "t.yaml:2:3: map: give exactly one of rows (inline), file (.map or ROS .yaml), random and "
       "extent"},
      {"extent of zero width",
       "map:\n  extent: {origin_m: [0, 0], size_m: [0, 4]}\nstart: {x_m: 0.5, y_m: 0.5}\ngoal: "
       "{x_m: 5.5, y_m: 3.5}\n",
       {},
       "t.yaml:2:38: map.extent.size_m = 0, 4: both must be > 0"},
      {"shapes on a random map",
       "map:\n  random: {width: 6, height: 4}\n  shapes: {cylinders: [{radius_m: 0.2, centers_m: "
       "[[2, 2]]}]}\n"
       "start: {x_m: 0.5, y_m: 0.5}\ngoal: {x_m: 5.5, y_m: 3.5}\n",
       {},
       "t.yaml:3:11: map.shapes: cannot be used with map.random"},
      {"box of no depth",
       Replace("map:\n", "map:\n  shapes: {boxes: [{center_m: [2, 2], size_m: [1, 0]}]}\n"),
       {},
       "t.yaml:2:47: map.shapes.boxes[0].size_m = 1, 0: both must be > 0"},
      {"cylinder without radius",
       Replace("map:\n", "map:\n  shapes: {cylinders: [{centers_m: [[2, 2]]}]}\n"),
       {},
       "t.yaml:2:24: map.shapes.cylinders[0].radius_m: is required"},
      {"footprint not convex",
       Replace("map:\n",
               "robot: {footprint_m: [[-1, -1], [1, -1], [0, 0.5], [1, 1], [-1, 1]]}\nmap:\n"),
       {},
       "t.yaml:1:22: robot.footprint_m: must be convex, with no repeated or collinear vertex"},
      {"footprint and radius",
       Replace("map:\n",
               "robot: {radius_m: 0.3, footprint_m: [[-0.2, -0.1], [0.2, -0.1], [0.2, 0.1], [-0.2, "
               "0.1]]}\nmap:\n"),
       {},
       "t.yaml:1:19: robot.radius_m = 0.3: give radius_m or footprint_m, not both (with a "
       "footprint it is its circumscribed radius)"},
      {"unknown prior",
       Replace("map:\n", "planner: {prior: partial}\nmap:\n"),
       {},
       "t.yaml:1:18: planner.prior = partial: must be one of: full none"},
      {"random without height",
       "map:\n  random: {width: 6}\nstart: {x_m: 0.5, y_m: 0.5}\ngoal: {x_m: 5.5, y_m: 3.5}\n",
       {},
       "t.yaml:2:11: map.random: needs both width and height"},
      {"random too dense",
       "map:\n  random: {width: 20, height: 20, blocked: 0.9}\nstart: {x_m: 0.5, y_m: 0.5}\n"
       "goal: {x_m: 19.5, y_m: 19.5}\n",
       {},
       "t.yaml:2:44: map.random.blocked = 0.9: no connected map from start to goal in 1000 draws "
       "for seed 0; lower it"},
      {"obstacle count range",
       With("unknown_obstacles: {random_on_path: 3, random_on_path_max: 2}\n"),
       {},
       "t.yaml:10:60: unknown_obstacles.random_on_path_max = 2: must be at least random_on_path "
       "(3)"},
      {"unequal rows",
       Replace("..#...", "....."),
       {},
       "t.yaml:5:5: map.rows = '.....': row 2 has 5 cells, the first row has 6"},
      {"bad cell",
       Replace("..#...", "..#x.."),
       {},
       "t.yaml:5:8: map.rows = 'x': a cell must be '.' (free), '#' or '@' (blocked)"},
      {"rate multiple",
       With("sim: {control_hz: 7}\n"),
       {},
       "t.yaml:10:19: sim.control_hz = 7: sim.physics_hz (240) must be an integer multiple of it"},
      // 2 m/s at 10 Hz is 0.2 m a step; the limit is half the 0.2 m radius.
      {"physics step too coarse",
       With("robot: {max_speed_mps: 2}\nsim: {physics_hz: 10}\n"),
       {},
       "t.yaml:11:19: sim.physics_hz = 10: too coarse: at full speed the robot and the fastest "
       "obstacle close 0.2 m per step, more than 0.5 robot radii (0.1 m; contacts could be "
       "missed)"},
      {"lidar rate multiple",
       With("lidar: {rate_hz: 50}\nsim: {physics_hz: 240}\n"),
       {},
       "t.yaml:10:18: lidar.rate_hz = 50: sim.physics_hz (240) must be an integer multiple of it"},
      {"weights",
       With("planner: {dwa: {heading: 0, velocity: 0, path: 0, clearance: 0}}\n"),
       {},
       "t.yaml:10:16: planner.dwa: the weights must not all be 0"},
      {"start outside",
       Replace("{x_m: 0.5", "{x_m: 9.5"),
       {},
       "t.yaml:8:14: start = (9.5, 0.5): is outside the map"},
      {"start in obstacle",
       Replace("{x_m: 0.5, y_m: 0.5}", "{x_m: 2.5, y_m: 2.5}"),
       {},
       "t.yaml:8:14: start = (2.5, 2.5): is inside an obstacle (cell 2, 2)"},
      {"start too close",
       Replace("{x_m: 0.5", "{x_m: 0.1"),
       {},
       "t.yaml:8:14: start = (0.1, 0.5): a robot of radius 0.2 m there would overlap an "
       "obstacle (clearance 0.1 m)"},
      {"goal unreachable",
       Replace("..#...\n    ......", "..#...\n    ######"),
       {},
       "t.yaml:9:13: goal = (5.5, 3.5): is unreachable from the start on the known map for a "
       "robot of radius 0.2 m"},
      {"unknown cell blocked",
       With("unknown_obstacles: {cells: [[2, 2]]}\n"),
       {},
       "t.yaml:10:28: unknown_obstacles.cells[0] = [2, 2]: is already blocked on the known map"},
      {"unknown cell outside",
       With("unknown_obstacles: {cells: [[6, 0]]}\n"),
       {},
       "t.yaml:10:28: unknown_obstacles.cells[0] = [6, 0]: is outside the map"},
      {"unknown cell at start",
       With("unknown_obstacles: {cells: [[0, 0]]}\n"),
       {},
       "t.yaml:10:28: unknown_obstacles.cells[0] = [0, 0]: must not be the start's or the "
       "goal's cell"},
      {"waypoints count",
       With("dynamic_obstacles:\n  - motion: {points_m: [[1.5, 1.5]]}\n"),
       {},
       "t.yaml:11:24: dynamic_obstacles[0].motion.points_m = 1 points: waypoints need at least 2 "
       "points"},
      {"waypoint outside",
       With("dynamic_obstacles:\n  - motion: {points_m: [[1.5, 1.5], [1.5, 9.0]]}\n"),
       {},
       "t.yaml:11:24: dynamic_obstacles[0].motion.points_m = (1.5, 9): is outside the map"},
      {"motion type",
       With("dynamic_obstacles:\n  - motion: {type: teleport}\n"),
       {},
       "t.yaml:11:20: dynamic_obstacles[0].motion.type = teleport: must be one of: waypoints "
       "linear random_walk appear"},
      {"position for linear",
       With("dynamic_obstacles:\n  - motion: {type: linear, velocity_mps: [0.5, 0]}\n"),
       {},
       "t.yaml:11:20: dynamic_obstacles[0].motion.position_m: is required for linear"},
      {"random walk area",
       With("dynamic_obstacles:\n  - motion: {type: random_walk, position_m: [1.5, 1.5], "
            "area_m: [[3, 3], [1, 1]]}\n"),
       {},
       "t.yaml:11:65: dynamic_obstacles[0].motion.area_m: must be [[x0, y0], [x1, y1]] with x0 < "
       "x1 and y0 < y1"},
      {"appear trigger",
       With("dynamic_obstacles:\n  - motion: {type: appear, position_m: [1.5, 1.5]}\n"),
       {},
       "t.yaml:11:20: dynamic_obstacles[0].motion: appear needs exactly one of at_s and within_m"},
      {"motor limit",
       With("motors: {max_wheel_speed_radps: 0}\n"),
       {},
       "t.yaml:10:33: motors.max_wheel_speed_radps = 0: must be > 0"},
      {"lidar backend",
       With("lidar: {backend: laser}\n"),
       {},
       "t.yaml:10:18: lidar.backend = laser: must be one of: grid bullet"},
      {"map file missing",
       "map: {file: nowhere.map}\nstart: {x_m: 0.5, y_m: 0.5}\n"
       "goal: {x_m: 1.5, y_m: 0.5}\n",
       {},
       "t.yaml:1:13: map.file = nowhere.map: nowhere.map: cannot open: no such file"},
      {"resolution with ROS map",
       "map: {file: m.yaml, resolution_m: 0.1}\nstart: {x_m: 0.5, y_m: 0.5}\n"
       "goal: {x_m: 1.5, y_m: 0.5}\n",
       {},
       "t.yaml:1:35: map.resolution_m = 0.1: must not be set for a ROS map, whose .yaml gives its "
       "resolution\nt.yaml:1:13: map.file = m.yaml: m.yaml: cannot open: no such file"},
      {"override out of range",
       kBase,
       {{"robot.radius_m=-1"}},
       "--set robot.radius_m=-1: robot.radius_m = -1: must be in (0, 10]"},
      {"override unknown key",
       kBase,
       {{"robot.colour=red"}},
       "--set robot.colour=red: robot.colour: unknown key (known here: radius_m, footprint_m, "
       "max_speed_mps, "
       "max_yaw_rate_radps, max_accel_mps2, max_yaw_accel_radps2, wheel_radius_m, wheel_base_m, "
       "max_reverse_speed_mps)"},
      {"override malformed",
       kBase,
       {{"robot.radius_m"}},
       "--set robot.radius_m: must be key.path=value"},
      {"override through a scalar",
       kBase,
       {{"start.x_m.deep=1"}},
       "--set start.x_m.deep=1: start.x_m.deep: x_m is not a mapping"},
      {"crowd flow area of one point",
       With("crowd: {flows: [{count: 1, from_m: [[1, 1]], to_m: [[4, 1], [5, 3]]}]}\n"),
       {},
       "t.yaml:10:36: crowd.flows[0].from_m = 1 points: needs two points, opposite corners of a "
       "rectangle"},
      {"crowd flow off the map",
       With("crowd: {flows: [{count: 1, from_m: [[0, 0], [1, 1]], to_m: [[4, 1], [9, 3]],\n"
            "  via_m: [[3, 7]]}]}\n"),
       {},
       "t.yaml:10:60: crowd.flows[0].to_m = (4, 1) to (9, 3): the agents' area must lie on the "
       "map\nt.yaml:11:10: crowd.flows[0].via_m = (3, 7): is outside the map"},
      {"crowd flow speeds",
       With("crowd: {flows: [{count: 1, from_m: [[0, 0], [1, 1]], to_m: [[4, 1], [5, 3]],\n"
            "  min_speed_mps: 0.8, max_speed_mps: 0.5}]}\n"),
       {},
       "t.yaml:11:38: crowd.flows[0].max_speed_mps = 0.5: must be at least min_speed_mps (0.8)"},
      {"YAML syntax",
       "map: [1, 2\n",
       {},
       "t.yaml:2:1: YAML syntax error: end of sequence flow not found"},
      {"top level",
       "- 1\n- 2\n",
       {},
       "t.yaml:1:1: the top level must be a mapping of keys to values"},
  };
  for (const RuleCase& c : cases) {
    EXPECT_EQ(ErrorOf(c.text, c.overrides), c.expected) << c.rule << "\n" << c.text;
  }
}

// A random map is drawn from the episode seed: the same seed gives the same map, another seed
// another map; start and goal are free and joined for the robot (checked with an independent
// breadth-first search over cells whose centre keeps the robot's radius from every blocked
// cell).
TEST(KnownMapForSeed, DrawsAConnectedMapPerSeed) {
  const LoadedScenario loaded = ParseScenario(
      "map:\n  random: {width: 20, height: 20, blocked: 0.35}\nstart: {x_m: 1.5, y_m: 1.5}\n"
      "goal: {x_m: 18.5, y_m: 18.5}\nseed: 4\n",
      "t.yaml");
  EXPECT_EQ(KnownMapForSeed(loaded, 4), loaded.grid);
  EXPECT_EQ(KnownMapForSeed(loaded, 9), KnownMapForSeed(loaded, 9));
  int distinct = 0;
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    const map::OccupancyGrid grid = KnownMapForSeed(loaded, seed);
    distinct += !(grid == loaded.grid);
    const Cell start{1, 1}, goal{18, 18};
    ASSERT_TRUE(grid.IsFree(start) && grid.IsFree(goal)) << seed;
    const auto fits = [&](Cell c) {
      if (!grid.InBounds(c) || grid.IsBlocked(c)) return false;
      for (int j = 0; j < 20; ++j) {
        for (int i = 0; i < 20; ++i) {
          if (!grid.IsBlocked(Cell{i, j})) continue;
          const Vec2 centre = grid.CellCenter(c);
          const Vec2 q = centre.cwiseMax(Vec2(i, j)).cwiseMin(Vec2(i + 1, j + 1));
          if ((centre - q).norm() < 0.2) return false;
        }
      }
      return true;
    };
    std::vector<bool> seen(400, false);
    std::vector<Cell> queue{start};
    seen[grid.Index(start)] = true;
    for (std::size_t k = 0; k < queue.size(); ++k) {
      for (const Cell d : {Cell{1, 0}, Cell{-1, 0}, Cell{0, 1}, Cell{0, -1}}) {
        const Cell n{queue[k].i + d.i, queue[k].j + d.j};
        if (grid.InBounds(n) && !seen[grid.Index(n)] && (n == goal || fits(n))) {
          seen[grid.Index(n)] = true;
          queue.push_back(n);
        }
      }
    }
    EXPECT_TRUE(seen[grid.Index(goal)]) << seed;
  }
  EXPECT_GE(distinct, 29);
}

// Several problems are all reported, one line each, in one error.
TEST(ParseScenario, CollectsEveryProblemAtOnce) {
  const std::string error =
      ErrorOf(With("robot: {radius_m: -1, max_speed_mps: 0}\nsim: {control_hz: 7}\n"));
  EXPECT_EQ(std::count(error.begin(), error.end(), '\n'), 2) << error;
}

// An override replaces the file's value and reaches the structs under the same name.
TEST(ParseScenario, OverridesUseTheSameKeys) {
  const LoadedScenario loaded =
      ParseScenario(kBase, "t.yaml", {{"robot.radius_m=0.3"}, {"planner.dwa.path=0.5"},
                                      {"planner.global=astar"}, {"seed=11"}});
  EXPECT_DOUBLE_EQ(loaded.scenario.robot.radius_m, 0.3);
  EXPECT_DOUBLE_EQ(loaded.scenario.planner.dwa.path, 0.5);
  EXPECT_EQ(loaded.scenario.planner.global, "astar");
  EXPECT_EQ(loaded.scenario.seed, 11u);
}

// An override's key[index] reaches into an element of an existing list; a list is not grown,
// and a key that is not a list, or a malformed index, is a located problem.
TEST(ParseScenario, OverridesReachIntoListElements) {
  const std::string text = With(
      "crowd: {flows: [{count: 1, from_m: [[0, 0], [1, 1]], to_m: [[4, 1], [5, 3]]},\n"
      "                {count: 2, from_m: [[0, 2], [1, 3]], to_m: [[4, 0], [5, 1]]}]}\n");
  const LoadedScenario loaded = ParseScenario(
      text, "t.yaml", {{"crowd.flows[1].group_size=3"}, {"crowd.flows[0].to_m=[[3, 0], [4, 1]]"}});
  ASSERT_EQ(loaded.scenario.crowd.flows.size(), 2u);
  EXPECT_EQ(loaded.scenario.crowd.flows[0].group_size, 1);
  EXPECT_EQ(loaded.scenario.crowd.flows[1].group_size, 3);
  EXPECT_EQ(loaded.scenario.crowd.flows[0].to_m[0], Vec2(3, 0));
  EXPECT_EQ(ErrorOf(text, {{"crowd.flows[2].count=1"}}),
            "--set crowd.flows[2].count=1: crowd.flows[2].count: flows has 2 elements (index "
            "from 0)");
  EXPECT_EQ(ErrorOf(text, {{"crowd.radius_m[0]=1"}}),
            "--set crowd.radius_m[0]=1: crowd.radius_m[0]: radius_m is not a list");
  EXPECT_EQ(ErrorOf(text, {{"crowd.flows[-1].count=1"}}),
            "--set crowd.flows[-1].count=1: crowd.flows[-1].count: 'flows[-1]' is not a key or "
            "key[index]");
}

// Relative map files resolve against the scenario file's folder.
TEST(LoadScenario, ResolvesMapFilesAgainstTheScenarioFolder) {
  const std::string root = NAVBED_SOURCE_DIR;
  const LoadedScenario loaded = LoadScenario(root + "/scenarios/maps/arena_diagonal.yaml");
  EXPECT_EQ(loaded.map_path, root + "/assets/maps/movingai/arena.map");
  EXPECT_EQ(loaded.grid.width(), 49);
}

}  // namespace
}  // namespace navbed::scenario
