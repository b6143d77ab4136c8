#include "episode/episode_runner.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "episode/components.hpp"
#include "episode/episode_io.hpp"
#include "scenario/scenario_io.hpp"

namespace navbed::episode {
namespace {

const std::string kScenarios = std::string(NAVBED_SOURCE_DIR) + "/scenarios/";

// The same scenario and seed give the same run: trajectory hash and every non-wall field of
// the JSON result.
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
  // The set-up and the shortest-path metric are timed on their own, inside the episode's wall
  // time.
  EXPECT_GT(a.setup_s, 0.0);
  EXPECT_GT(a.metric_s, 0.0);
  EXPECT_LT(a.setup_s + a.metric_s, a.wall_s);
  // The JSON, field for field, once the wall-time fields are blanked.
  const auto without_wall = [](EpisodeResult r) {
    r.wall_s = r.setup_s = r.metric_s = r.real_time_factor = r.cpu_s = r.control_ms_mean =
        r.control_ms_p99 = 0.0;
    return EpisodeJson(r);
  };
  EXPECT_EQ(without_wall(a), without_wall(b));
  const EpisodeResult other = RunEpisode(loaded, 4);
  EXPECT_NE(other.unknown_cells, a.unknown_cells);  // the seed does change the experiment
}

// robot.max_reverse_speed_mps reaches the local planner's limits as a negative least speed, and
// its default leaves them as they were: +0.0, not -0.0 (the limit enters every cycle's
// arithmetic, so a sign bit would change run hashes).
TEST(RunEpisode, TheReverseSpeedKeyBecomesTheLocalPlannersLeastSpeed) {
  const std::string path = kScenarios + "crowd/square_crossing.yaml";
  const scenario::LoadedScenario plain = scenario::LoadScenario(path);
  const scenario::LoadedScenario reversing =
      scenario::LoadScenario(path, {scenario::Override{"robot.max_reverse_speed_mps=0.3"}});
  const double least = FusionConfigFor(plain.scenario).local.limits.min_speed_mps;
  EXPECT_EQ(least, 0.0);
  EXPECT_FALSE(std::signbit(least));
  EXPECT_EQ(FusionConfigFor(reversing.scenario).local.limits.min_speed_mps, -0.3);
}

// Mapless (planner.prior = none): the world is the same, the robot knows only its pose and the
// goal, so it plans straight through walls it has not seen, senses them, replans and still
// arrives without a collision; the metric's shortest path is the true map's either way.
TEST(RunEpisode, MaplessSensesTheWallsAndArrives) {
  const std::string path = kScenarios + "paper/static_20x20.yaml";
  const scenario::LoadedScenario full = scenario::LoadScenario(path);
  const scenario::LoadedScenario none = scenario::LoadScenario(path, {{"planner.prior=none"}});
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const EpisodeResult known = RunEpisode(full, seed), mapless = RunEpisode(none, seed);
    EXPECT_EQ(mapless.outcome, "arrived") << seed << ": " << mapless.outcome_detail;
    EXPECT_EQ(mapless.collisions, 0);
    EXPECT_GT(mapless.replans, known.replans);
    EXPECT_EQ(mapless.shortest_path_m, known.shortest_path_m);
    EXPECT_NE(mapless.run_hash, known.run_hash);
  }
}

// The Jackal's footprint (0.42 m x 0.33 m) passes a 0.55 m gap in a wall, 11 cm to spare on
// each side, without touching it, mapless and with the map; its circumscribed disc (0.267 m)
// finds no path through it.
TEST(RunEpisode, AFootprintRobotPassesAGapItsDiscCannot) {
  std::string rows;
  for (int j = 59; j >= 0; --j) {
    std::string row(60, '.');
    if (j == 30)
      row = std::string(25, '#') + std::string(11, '.') + std::string(24, '#');  // 0.55 m
    rows += "    " + row + "\n";
  }
  const std::string yaml = "map:\n  resolution_m: 0.05\n  rows: |\n" + rows +
                           "start: {x_m: 1.5, y_m: 0.6, yaw_rad: 1.5707963267948966}\ngoal: {x_m: "
                           "1.5, y_m: 2.6, tolerance_m: 0.2}\n"
                           "lidar: {beams: 360, range_m: 6}\nsim: {time_limit_s: 60}\n";
  const std::string jackal =
      "robot.footprint_m=[[-0.21, -0.165], [0.21, -0.165], [0.21, 0.165], [-0.21, 0.165]]";
  for (const char* prior : {"planner.prior=full", "planner.prior=none"}) {
    const EpisodeResult r =
        RunEpisode(scenario::ParseScenario(yaml, "gap.yaml", {{jackal}, {prior}}), 1);
    EXPECT_EQ(r.outcome, "arrived") << prior << ": " << r.outcome_detail;
    EXPECT_EQ(r.collisions, 0) << prior;
  }
  // The disc fits (0.534 m) but not with the local planner's 5 cm margin: no path keeps it.
  const std::string disc = "robot.radius_m=0.267";
  EXPECT_EQ(
      RunEpisode(scenario::ParseScenario(yaml, "gap.yaml", {{disc}, {"planner.tight_margin_m=0"}}),
                 1)
          .outcome,
      "no_path");
  // A tight passage plans through it (8 mm to spare on each side); whatever the local planner
  // makes of that on 0.05 m cells (docs/limits.md), it touches nothing.
  const EpisodeResult tight = RunEpisode(scenario::ParseScenario(yaml, "gap.yaml", {{disc}}), 1);
  EXPECT_EQ(tight.collisions, 0) << tight.outcome;
}

// BARN, mapless, heading for the key point wherever it is: the Jackal ends up in pockets where
// it can neither turn nor back off along the clearance; it plans a manoeuvre of straight
// drives and turns (a "manoeuvre" event) and drives it. On a panel of runs that did so when
// the panel was chosen (worlds 14, 140, 184 and 276, seed 1; the runs move with every change
// to the planner, so one run alone proved too brittle) at least one manoeuvres and arrives,
// and none collides. (At b9f7df3, without manoeuvres, world 64 seed 1 ended stuck there.)
TEST(RunEpisode, ARectangleThatBackingOffGotNowhereManoeuvresAndArrives) {
  int manoeuvred_and_arrived = 0;
  for (const char* world : {"14", "140", "184", "276"}) {
    const std::string path = kScenarios + "barn/world_" + world + ".yaml";
    const EpisodeResult r =
        RunEpisode(scenario::LoadScenario(path, {{"planner.guide_in_sight=false"}}), 1);
    EXPECT_EQ(r.collisions, 0) << world;
    const bool manoeuvred = std::any_of(r.events.begin(), r.events.end(),
                                        [](const auto& e) { return e.kind == "manoeuvre"; });
    manoeuvred_and_arrived += manoeuvred && r.outcome == "arrived";
  }
  EXPECT_GE(manoeuvred_and_arrived, 1);
}

// BARN world 100, mapless, heading for the key point wherever it is: the Jackal's first way
// north is a gap it fits but cannot turn into; wedged there at two replanning recoveries in a
// row, it gives that stretch of path up (an "avoid" event), takes another way and arrives
// (without the avoidance, commit 4352ab9, seeds 1 and 2 ended stuck). Of seeds 1-20 (the runs
// move with every change to the planner: with the 11 x 21 DWA grid before 2026-12-25 seeds
// 1-4 did, with 7 x 15 seed 12 does) at least one gives a way up and arrives, and none
// collides. With the guide in sight (the default) it is not wedged there at all: all arrive.
TEST(RunEpisode, AWedgedRobotGivesUpTheWayItFailedAtAndArrives) {
  const std::string path = kScenarios + "barn/world_100.yaml";
  const scenario::LoadedScenario loaded =
      scenario::LoadScenario(path, {{"planner.guide_in_sight=false"}});
  int avoided_and_arrived = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const EpisodeResult in_sight = RunEpisode(scenario::LoadScenario(path), seed);
    EXPECT_EQ(in_sight.outcome, "arrived") << seed << ": " << in_sight.outcome_detail;
    const EpisodeResult r = RunEpisode(loaded, seed);
    EXPECT_EQ(r.collisions, 0) << seed;
    const bool avoided = std::any_of(r.events.begin(), r.events.end(),
                                     [](const auto& e) { return e.kind == "avoid"; });
    avoided_and_arrived += avoided && r.outcome == "arrived";
  }
  EXPECT_GE(avoided_and_arrived, 1);
}

// A body that does not avoid comes down a 1 m corridor: the robot yields into the alcove,
// waits, and arrives; told not to yield it stops in the corridor and is walked into.
TEST(RunEpisode, ABodyComingDownACorridorIsYieldedToInTheAlcove) {
  const std::string path = kScenarios + "dynamic/yield_alcove.yaml";
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const EpisodeResult yielding = RunEpisode(scenario::LoadScenario(path), seed);
    EXPECT_EQ(yielding.outcome, "arrived") << seed;
    EXPECT_EQ(yielding.collisions, 0) << seed;
    EXPECT_GE(yielding.yields, 1) << seed;
    const EpisodeResult staying =
        RunEpisode(scenario::LoadScenario(path, {{"planner.yield=false"}}), seed);
    EXPECT_EQ(staying.outcome, "collision") << seed;
    EXPECT_EQ(staying.yields, 0) << seed;
  }
}

// The paper family's only failures before the guide in sight (seeds 1-500): in each the robot,
// stopped in a pocket, faced a key point behind a corner; heading for it turned the robot
// against the corner while the path critic held it to the path, and at rest it stayed (stuck
// after six recoveries). Heading for the path's last point in sight, it arrives. (With the
// 7 x 15 DWA grid of 2026-12-25 heading for the key point leaves 336 stuck and no longer 181
// or 362: the runs move with every change to the planner, so at least one must be stuck.)
TEST(RunEpisode, AKeyPointBehindACornerDoesNotHoldTheRobotAtRest) {
  const std::string path = kScenarios + "paper/random_20x20.yaml";
  int stuck_heading_for_the_key_point = 0;
  for (const std::uint64_t seed : {181, 336, 362}) {
    const EpisodeResult r = RunEpisode(scenario::LoadScenario(path), seed);
    EXPECT_EQ(r.outcome, "arrived") << seed << ": " << r.outcome_detail;
    EXPECT_EQ(r.collisions, 0) << seed;
    const EpisodeResult key_point =
        RunEpisode(scenario::LoadScenario(path, {{"planner.guide_in_sight=false"}}), seed);
    stuck_heading_for_the_key_point += key_point.outcome == "stuck";
  }
  EXPECT_GE(stuck_heading_for_the_key_point, 1);
}

TEST(RunEpisode, AGapWithTwoCentimetresToSpareOnEachSideIsPassed) {
  // Each wall's gap is the robot's width plus 4 cm (a disc of 0.2 m: 0.44 m; the Jackal's
  // 0.33 m side: 0.37 m), on 0.01 m cells, so no path keeps the footprint's 5 cm margin.
  for (const char* file : {"corridor/tight_gap.yaml", "corridor/tight_gap_jackal.yaml"}) {
    const std::string path = kScenarios + file;
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      const EpisodeResult r = RunEpisode(scenario::LoadScenario(path), seed);
      EXPECT_EQ(r.outcome, "arrived") << file << " " << seed;
      EXPECT_EQ(r.collisions, 0) << file << " " << seed;
      // Through the gap the footprint cannot keep more than the 2 cm there are.
      EXPECT_LE(r.min_clearance_m, 0.02 + 1e-6) << file << " " << seed;
    }
    // Come at from 0.5 m off its line, heading away from it: the path crosses the margin's band
    // straight through the gap (planning::PlanAcrossBand), not along a jamb.
    if (std::string(file) == "corridor/tight_gap.yaml") {
      const EpisodeResult offset =
          RunEpisode(scenario::LoadScenario(
                         path, {{"start.y_m=1.0"}, {"start.yaw_rad=0.5"}, {"goal.y_m=2.0"}}),
                     1);
      EXPECT_EQ(offset.outcome, "arrived");
      EXPECT_EQ(offset.collisions, 0);
    }
    // Without tight passages the planner finds no path at all.
    EXPECT_EQ(RunEpisode(scenario::LoadScenario(path, {{"planner.tight_margin_m=0"}}), 1).outcome,
              "no_path")
        << file;
  }
}

// A NaN in a scan, a command or the robot's state ends the episode sim_invalid at the moment
// it appears, naming where, and never becomes another outcome; the same run without the
// NaN arrives.
TEST(RunEpisode, ANonFiniteValueAnywhereEndsTheRunSimInvalid) {
  const std::string path = kScenarios + "paper/static_20x20.yaml";
  ASSERT_EQ(RunEpisode(scenario::LoadScenario(path), 1).outcome, "arrived");
  const std::pair<const char*, const char*> cases[] = {
      {"scan", "non-finite range nan in scan beam 0"},
      {"command", "non-finite command (v nan m/s"},
      {"state", "non-finite robot state (x = nan)"}};
  for (const auto& [into, detail] : cases) {
    const scenario::LoadedScenario loaded = scenario::LoadScenario(
        path, {{std::string("debug.inject_nan_into=") + into}, {"debug.inject_nan_at_s=2"}});
    const EpisodeResult r = RunEpisode(loaded, 1);
    EXPECT_EQ(r.outcome, "sim_invalid") << into;
    EXPECT_NE(r.outcome_detail.find(detail), std::string::npos) << into << ": " << r.outcome_detail;
    EXPECT_GE(r.time_s, 2.0) << into;
    EXPECT_LT(r.time_s, 2.0 + 0.11) << into;  // within a scan or control period of 2 s
    EXPECT_EQ(r.events.back().kind, "sim_invalid");
    EXPECT_TRUE(std::isfinite(r.path_length_m) && std::isfinite(r.min_clearance_m)) << into;
  }
}

// A planning budget too small for the start's search fails the plan: no_path, saying why;
// the same scenario without it arrives (checked above).
TEST(RunEpisode, AnExhaustedPlanningBudgetIsNoPathAndSaysSo) {
  const scenario::LoadedScenario loaded = scenario::LoadScenario(
      kScenarios + "paper/static_20x20.yaml", {{"planner.max_expansions=5"}});
  const EpisodeResult r = RunEpisode(loaded, 1);
  EXPECT_EQ(r.outcome, "no_path");
  EXPECT_NE(r.outcome_detail.find("planning budget ran out"), std::string::npos) << r.outcome_detail;
}

// Control cycles slower than their period are counted. At 100 kHz the period is 10 us, a
// hundredth of what one DWA cycle takes on any machine this runs on, so (nearly) every cycle
// overruns; the count can never exceed the number of cycles.
TEST(RunEpisode, CountsControlCyclesThatOverranTheirPeriod) {
  const scenario::LoadedScenario loaded = scenario::LoadScenario(
      kScenarios + "paper/static_20x20.yaml",
      {{"sim.physics_hz=100000"}, {"sim.control_hz=100000"}, {"sim.time_limit_s=0.01"}});
  const EpisodeResult r = RunEpisode(loaded, 1);
  EXPECT_GT(r.control_overruns, 500);
  EXPECT_LE(r.control_overruns, 1001);
}

}  // namespace
}  // namespace navbed::episode

namespace navbed::episode {
namespace {

// The local planner's rejections are tallied under their reasons: for the DWA "wheels",
// "admissible" and every critic of its list by name, each at most the window's samples a
// cycle; an RPP run under its own reason only. The total at least counts the clearance
// critic's vetoes the paper map's walls must cause.
TEST(RunEpisode, LocalRejectionsAreKeyedByReason) {
  const std::string file = std::string(NAVBED_SOURCE_DIR) + "/scenarios/paper/static_20x20.yaml";
  const EpisodeResult dwa = RunEpisode(scenario::LoadScenario(file), 1);
  std::vector<std::string> expected{"wheels", "admissible"};  // and the scenario's critics
  for (const control::CriticEntry& critic : control::PaperCritics())
    expected.push_back(critic.name);
  std::sort(expected.begin(), expected.end());
  std::vector<std::string> keys;
  long total = 0;
  for (const auto& [reason, count] : dwa.local_rejections) {
    keys.push_back(reason);
    total += count;
  }
  EXPECT_EQ(keys, expected);
  const long samples = 11 * 21;  // DynamicWindowConfig's default grid
  EXPECT_LE(total, samples * static_cast<long>(dwa.trace.size()));
  EXPECT_GT(dwa.local_rejections.at("clearance"), 0);
  const EpisodeResult rpp =
      RunEpisode(scenario::LoadScenario(file, {scenario::Override{"planner.local=rpp"}}), 1);
  for (const auto& [reason, count] : rpp.local_rejections) EXPECT_EQ(reason, "collision") << count;
}

}  // namespace
}  // namespace navbed::episode
