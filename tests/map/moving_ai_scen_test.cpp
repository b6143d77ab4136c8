#include "map/moving_ai_scen.hpp"

#include <gtest/gtest.h>

#include "map/map_io.hpp"

namespace navbed::map {
namespace {

const std::string kMovingAi = std::string(NAVBED_SOURCE_DIR) + "/assets/maps/movingai/";

// Every line of every .scen file in assets/ names its map's size, and its start and goal are
// free cells of that map (the files' own claim, checked against the maps as navbed reads them).
TEST(LoadScen, EveryAssetLineHasFreeEndpointsOnItsMap) {
  const struct {
    const char* name;
    std::size_t lines;
  } files[] = {{"random-32-32-10", 461}, {"room-32-32-4", 341}, {"maze-32-32-2", 333},
               {"arena", 160},           {"den312d", 320},      {"lak303d", 1060},
               {"Berlin_0_256", 930},    {"random512-10-0", 1670}, {"maze512-1-0", 11960},
               {"8room_000", 1940}};
  for (const auto& file : files) {
    const std::string scen = kMovingAi + file.name + ".map.scen";
    const std::vector<ScenProblem> problems = LoadScen(scen);
    EXPECT_EQ(problems.size(), file.lines) << file.name;
    const std::string map_path = ResolveScenMap(scen, problems);
    EXPECT_EQ(map_path, kMovingAi + file.name + ".map");
    const OccupancyGrid grid = LoadMovingAiMap(map_path);
    EXPECT_NO_THROW(CheckScenAgainstMap(problems, grid, scen)) << file.name;
    for (const ScenProblem& p : problems) {
      ASSERT_TRUE(grid.IsFree(p.start())) << file.name << ":" << p.line;
      ASSERT_TRUE(grid.IsFree(p.goal())) << file.name << ":" << p.line;
      ASSERT_EQ(p.bucket, static_cast<int>(p.optimal_length / 4)) << file.name << ":" << p.line;
    }
  }
}

// Malformed lines and endpoints on blocked cells are located by line.
TEST(ParseScen, RejectsMalformedLinesAndBadEndpoints) {
  auto error = [](const std::string& text) {
    try {
      ParseScen(text, "s.scen");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(error("version 2\n"),
            "s.scen:1:1: header = 'version 2': a Moving AI scenario file must start with 'version 1'");
  EXPECT_EQ(error("version 1\n0\tm.map\t2\t2\t0\t0\t1\n"),
            "s.scen:2:1: line = 7 fields: must have 9 fields: bucket map width height start_x "
            "start_y goal_x goal_y optimal_length");
  EXPECT_EQ(error("version 1\n0\tm.map\t2\t2\t0\tx\t1\t1\t1.4\n"),
            "s.scen:2:1: start_y = 'x': must be an integer in 0..16384");
  EXPECT_EQ(error("version 1.0\n\n0\tm.map\t2\t2\t0\t0\t1\t1\t1.41421\n\n"), "");
  const OccupancyGrid grid = ParseMovingAiMap("type octile\nheight 2\nwidth 2\nmap\n.@\n..\n", "m.map");
  const auto problems = ParseScen("version 1\n0\tm.map\t2\t2\t0\t1\t1\t0\t1.4\n", "s.scen");
  try {
    CheckScenAgainstMap(problems, grid, "s.scen");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "s.scen:2:1: goal = (1, 0): is on a blocked cell");
  }
}

}  // namespace
}  // namespace navbed::map
