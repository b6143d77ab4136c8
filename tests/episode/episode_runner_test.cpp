#include "episode/episode_runner.hpp"

#include <gtest/gtest.h>

#include "scenario/scenario_io.hpp"

namespace navbed::episode {
namespace {

const std::string kScenarios = std::string(NAVBED_SOURCE_DIR) + "/scenarios/";

// The same scenario and seed give the same run: trajectory hash and every non-wall field.
TEST(RunEpisode, SameSeedSameRun) {
  const scenario::LoadedScenario loaded =
      scenario::LoadScenario(kScenarios + "paper/fusion_unknown_obstacles.yaml");
  const EpisodeResult a = RunEpisode(loaded, 3), b = RunEpisode(loaded, 3);
  EXPECT_EQ(a.run_hash, b.run_hash);
  EXPECT_EQ(a.outcome, b.outcome);
  EXPECT_EQ(a.time_s, b.time_s);
  EXPECT_EQ(a.path_length_m, b.path_length_m);
  EXPECT_EQ(a.min_clearance_m, b.min_clearance_m);
  EXPECT_EQ(a.replans, b.replans);
  EXPECT_EQ(a.unknown_cells, b.unknown_cells);
  EXPECT_EQ(a.trace.size(), b.trace.size());
  const EpisodeResult other = RunEpisode(loaded, 4);
  EXPECT_NE(other.unknown_cells, a.unknown_cells);  // the seed does change the experiment
}

struct Case {
  const char* scenario;
  std::uint64_t seed;
};

// Collision-free arrival on the scenarios and seeds this first runner was checked on. (The
// issue's full regression, 20 seeds per scenario and 200 paper-family episodes, is to come.)
TEST(RunEpisode, ArrivesWithoutCollisionOnCheckedSeeds) {
  const Case cases[] = {{"paper/fusion_unknown_obstacles.yaml", 1},
                        {"paper/fusion_unknown_obstacles.yaml", 2},
                        {"paper/fusion_unknown_obstacles.yaml", 3},
                        {"paper/fusion_unknown_obstacles.yaml", 4},
                        {"paper/fusion_unknown_obstacles.yaml", 5},
                        {"paper/static_20x20.yaml", 1},
                        {"dynamic/moving_and_appearing.yaml", 1},
                        {"maps/arena_diagonal.yaml", 1}};
  for (const Case& c : cases) {
    const EpisodeResult r = RunEpisode(scenario::LoadScenario(kScenarios + c.scenario), c.seed);
    EXPECT_EQ(r.outcome, "arrived") << c.scenario << " seed " << c.seed;
    EXPECT_EQ(r.collisions, 0) << c.scenario << " seed " << c.seed;
    EXPECT_GT(r.min_clearance_m, 0.05) << c.scenario << " seed " << c.seed;
    EXPECT_EQ(r.non_stoppable_cycles, 0) << c.scenario << " seed " << c.seed;
    for (const TraceRow& row : r.trace) {
      ASSERT_LE(std::abs(row.cmd_v_mps), 1.0 + 1e-9);
      ASSERT_LE(std::abs(row.wheel_left_radps), 20.0 + 1e-9);
      ASSERT_LE(std::abs(row.wheel_right_radps), 20.0 + 1e-9);
    }
  }
}

}  // namespace
}  // namespace navbed::episode
