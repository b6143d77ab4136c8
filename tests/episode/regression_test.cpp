// The regression suite (issue "Fusion navigation"): every scenario in scenarios/ over seeds
// 1..20 arrives without a collision, keeps a clearance margin, commands the wheels within
// their limits and, where every obstacle is static, never has a cycle in which it could not
// stop; and the paper family (random 20x20 maps with 3 to 8 unknown obstacles on the path)
// arrives collision-free in at least 99% of 200 seeded episodes, the failures listed.
// Episodes run on two threads (each owns its world and streams, so results do not depend on
// it). NAVBED_REGRESSION_SEEDS=N and NAVBED_PAPER_FAMILY_SEEDS=M shorten both (seeds 1..N,
// 1..M) for the sanitizer build in CI (tools/sanitize); the full suite is the default.

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <ostream>
#include <sstream>
#include <thread>
#include <vector>

#include "episode/episode_runner.hpp"
#include "episode/world_builder.hpp"
#include "scenario/scenario_io.hpp"

namespace navbed::episode {
namespace {

const std::string kScenarios = std::string(NAVBED_SOURCE_DIR) + "/scenarios/";

/// Surface clearance every arrival must keep from everything, m (the robot's footprint margin
/// in the DWA is 0.05 m; this leaves room for moving bodies, which do not avoid the robot).
constexpr double kClearanceMarginM = 0.02;

std::vector<EpisodeResult> RunSeeds(const scenario::LoadedScenario& loaded, std::uint64_t first,
                                    std::uint64_t last) {
  std::vector<EpisodeResult> results(last - first + 1);
  std::atomic<std::size_t> next{0};
  auto work = [&] {
    for (std::size_t k; (k = next++) < results.size();) results[k] = RunEpisode(loaded, first + k);
  };
  std::thread helper(work);
  work();
  helper.join();
  return results;
}

/// The number in environment variable `name`, or `fallback` when it is unset or not a number.
std::uint64_t SeedsFromEnvironment(const char* name, std::uint64_t fallback) {
  const char* text = std::getenv(name);
  if (text == nullptr) return fallback;
  char* end = nullptr;
  const unsigned long long value = std::strtoull(text, &end, 10);
  return end != text && *end == '\0' && value > 0 ? value : fallback;
}

/// A scenario file and the local planner that drives it.
struct Case {
  std::string file;
  std::string local;
};

void PrintTo(const Case& c, std::ostream* out) { *out << c.file << " with " << c.local; }

class EveryScenario : public testing::TestWithParam<Case> {};

TEST_P(EveryScenario, ArrivesSafelyOnSeeds1To20) {
  const scenario::LoadedScenario loaded = scenario::LoadScenario(
      kScenarios + GetParam().file, {scenario::Override{"planner.local=" + GetParam().local}});
  const scenario::Scenario& s = loaded.scenario;
  const sim::RobotSpec robot = RobotSpecFor(s);
  const bool all_static = s.dynamic_obstacles.empty();
  for (const EpisodeResult& r : RunSeeds(loaded, 1, SeedsFromEnvironment("NAVBED_REGRESSION_SEEDS", 20))) {
    SCOPED_TRACE(GetParam().file + " " + GetParam().local + " seed " + std::to_string(r.seed));
    EXPECT_EQ(r.outcome, "arrived");
    EXPECT_EQ(r.collisions, 0);
    // A tight gap's scenario leaves the robot its 2 cm at most: there, clear of the walls.
    const bool tight = GetParam().file.rfind("corridor/tight_gap", 0) == 0;
    EXPECT_GT(r.min_clearance_m, tight ? 0.0 : kClearanceMarginM);
    if (all_static) {
      EXPECT_EQ(r.non_stoppable_cycles, 0);
    }
    for (const TraceRow& row : r.trace) {
      ASSERT_LE(std::abs(row.cmd_v_mps), s.robot.max_speed_mps + 1e-9) << "t = " << row.t_s;
      ASSERT_LE(std::abs(row.cmd_w_radps), s.robot.max_yaw_rate_radps + 1e-9) << "t = " << row.t_s;
      ASSERT_LE(std::abs(row.wheel_left_radps), robot.motors.max_wheel_speed_radps + 1e-9);
      ASSERT_LE(std::abs(row.wheel_right_radps), robot.motors.max_wheel_speed_radps + 1e-9);
    }
  }
}

/// Every shipped scenario but the BARN worlds and the crowds: those are benchmarks (tools/barn
/// and tools/crowd measure success, collisions and more over many seeds; CrowdFamily below
/// holds the circle crossing to its rate), not cases that must each arrive.
std::vector<std::string> ScenarioFiles() {
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(kScenarios)) {
    const std::string file = std::filesystem::relative(entry.path(), kScenarios).string();
    const bool benchmark = file.rfind("barn/", 0) == 0 || file.rfind("crowd/", 0) == 0;
    if (entry.path().extension() == ".yaml" && !benchmark) files.push_back(file);
  }
  std::sort(files.begin(), files.end());
  return files;
}

/// Every scenario with the DWA; with Regulated Pure Pursuit every scenario but those where
/// walkers cross the robot's path: a path tracker does not avoid moving bodies, it only stops
/// for them (crossing_paths: 13 of 20 seeds collide, 1 of them at the robot's fault; in the
/// others the walkers walk into it; yield_alcove: it yields, but does not turn into the alcove
/// before the body reaches it, standing, not at fault, as without yielding; tight_gap_jackal:
/// its pursuit of the path does not bring the rectangle square to the 0.37 m gap).
std::vector<Case> Cases() {
  const std::vector<std::string> rpp_not_expected{
      "corridor/tight_gap_jackal.yaml", "dynamic/crossing_paths.yaml", "dynamic/yield_alcove.yaml"};
  std::vector<Case> cases;
  for (const std::string& file : ScenarioFiles()) cases.push_back({file, "dwa"});
  for (const std::string& file : ScenarioFiles()) {
    if (std::find(rpp_not_expected.begin(), rpp_not_expected.end(), file) ==
        rpp_not_expected.end()) {
      cases.push_back({file, "rpp"});
    }
  }
  return cases;
}

INSTANTIATE_TEST_SUITE_P(Scenarios, EveryScenario, testing::ValuesIn(Cases()),
                         [](const testing::TestParamInfo<Case>& param) {
                           std::string name =
                               param.param.local + "_" +
                               param.param.file.substr(0, param.param.file.size() - 5);
                           std::replace_if(name.begin(), name.end(), [](char c) { return !std::isalnum(static_cast<unsigned char>(c)); }, '_');
                           return name;
                         });

TEST(PaperFamily, AtLeast99PercentCollisionFreeArrivalsOver200Seeds) {
  const scenario::LoadedScenario loaded = scenario::LoadScenario(kScenarios + "paper/random_20x20.yaml");
  const std::uint64_t n = SeedsFromEnvironment("NAVBED_PAPER_FAMILY_SEEDS", 200);
  const std::vector<EpisodeResult> results = RunSeeds(loaded, 1, n);
  int good = 0;
  std::ostringstream failures;
  for (const EpisodeResult& r : results) {
    if (r.outcome == "arrived" && r.collisions == 0) {
      ++good;
    } else {
      failures << " seed " << r.seed << ": " << r.outcome << " (" << r.collisions << " collisions);";
    }
  }
  RecordProperty("arrivals", good);
  std::printf("paper family: %d of %llu collision-free arrivals;%s\n", good,
              static_cast<unsigned long long>(n), failures.str().c_str());
  EXPECT_GE(good, static_cast<int>(n - n / 100)) << "failures:" << failures.str();  // 99 %
}

/// CrowdNav's circle crossing with the invisible robot (the robot alone responsible), ground
/// truth tracks and prediction: at least 90 % of 40 seeds arrive, and the robot drives into a
/// person in at most two (tools/crowd measures 500 seeds; docs/results.md).
TEST(CrowdFamily, CircleCrossingArrivesWithPrediction) {
  const scenario::LoadedScenario loaded =
      scenario::LoadScenario(kScenarios + "crowd/circle_crossing.yaml");
  const std::vector<EpisodeResult> results = RunSeeds(loaded, 1, 40);
  int arrived = 0, at_fault = 0;
  for (const EpisodeResult& r : results) {
    ASSERT_TRUE(r.social.has_value());
    arrived += r.outcome == "arrived";
    at_fault += r.social->person_collisions_at_fault > 0;
  }
  std::printf("circle crossing: %d of 40 arrived, %d at fault\n", arrived, at_fault);
  EXPECT_GE(arrived, 36);
  EXPECT_LE(at_fault, 2);
}

/// The other crowd families, with tracks and prediction, on seeds 1-20: floors a little under
/// their rates over 200 seeds (docs/results.md: corridor 94 %, doorway 68.5 %, paper walkers
/// 97 %), and never a person hit at the robot's fault.
TEST(CrowdFamily, CorridorDoorwayAndPaperWalkersArriveAndNeverHitAtFault) {
  const std::pair<const char*, int> families[] = {{"crowd/corridor_flow.yaml", 17},
                                                  {"crowd/doorway.yaml", 11},
                                                  {"crowd/paper_walkers.yaml", 18}};
  for (const auto& [file, floor] : families) {
    const scenario::LoadedScenario loaded = scenario::LoadScenario(kScenarios + file);
    int arrived = 0;
    for (const EpisodeResult& r : RunSeeds(loaded, 1, 20)) {
      ASSERT_TRUE(r.social.has_value());
      arrived += r.outcome == "arrived";
      EXPECT_EQ(r.social->person_collisions_at_fault, 0) << file << " seed " << r.seed;
    }
    std::printf("%s: %d of 20 arrived\n", file, arrived);
    EXPECT_GE(arrived, floor) << file;
  }
}

/// The reactive DWA's known failures with moving bodies, as regression cases with tracks and
/// prediction: a walker met head-on 0.2 m off the robot's line in a corridor (every seed a
/// collision without prediction), and the walker that pinned the robot against the east wall.
TEST(CrowdFamily, KnownFailuresOfTheReactiveDwaArrive) {
  for (const char* file : {"crowd/corridor_head_on.yaml", "crowd/pinned_walker.yaml"}) {
    const scenario::LoadedScenario loaded = scenario::LoadScenario(kScenarios + file);
    for (const EpisodeResult& r : RunSeeds(loaded, 1, 20)) {
      EXPECT_EQ(r.outcome, "arrived") << file << " seed " << r.seed;
      EXPECT_EQ(r.collisions, 0) << file << " seed " << r.seed;
    }
  }
}

}  // namespace
}  // namespace navbed::episode
