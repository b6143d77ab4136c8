#pragma once
/// Reading and validating scenario files (YAML, DESIGN.md "Scenario file").
///
/// Every problem is reported as "file:line:col: field.path = value: rule", and all of them
/// are collected into one InputError: unknown keys, wrong types, duplicate keys, missing
/// required keys, non-finite or out-of-range numbers, a map given both inline and as a file,
/// rates that are not multiples of each other, a start or goal outside the map, inside an
/// obstacle or closer to one than the robot's radius, unknown obstacles on blocked cells, and
/// a goal the robot cannot reach on the known map. Relative map files resolve against the
/// scenario file's folder.

#include <string>
#include <vector>

#include "map/yaml_document.hpp"
#include "scenario/scenario.hpp"

namespace navbed::scenario {

/// One `--set key.path=value` override; the value is parsed as YAML ("0.3", "[1, 2]", "dwa").
struct Override {
  std::string text;  ///< "robot.radius_m=0.3", as the user typed it
};

/// Reads, overrides, validates and loads the map of the scenario at `path`.
/// Throws InputError with every problem found.
LoadedScenario LoadScenario(const std::string& path, const std::vector<Override>& overrides = {});

/// The known map of the episode with `seed`: the scenario's map, or a random map (map.random)
/// drawn from Rng::ForStream(seed, "map/<attempt>"), the first of up to kRandomMapAttempts
/// draws on which a robot of the scenario's radius can reach the goal from the start.
/// Throws InputError (naming map.random.blocked) when no draw is connected.
map::OccupancyGrid KnownMapForSeed(const LoadedScenario& loaded, std::uint64_t seed);
inline constexpr int kRandomMapAttempts = 1000;

/// The radius of the disc the robot needs to pass through a gap: its own, or for a footprint
/// the polygon's inscribed radius (turned along the gap). The start, goal and reachability
/// checks, the global planner and the shortest-path metric use it.
double PassageRadiusM(const RobotConfig& robot);

/// The fastest the robot's centre can move: the motors' wheel-speed limit times the wheel
/// radius when motors.max_wheel_speed_radps is set (the motors may be faster than the planner
/// assumes), else robot.max_speed_mps.
double MaxRobotSpeedMps(const Scenario& scenario);
/// Against tunnelling, validation requires the robot and the fastest moving obstacle closing
/// on each other at full speed to cover at most this many robot radii per physics step. A disc
/// of radius r meets any obstacle, however thin and at any angle, over at least 2 r of its
/// travel, so at half a radius per step at least four steps see the contact. Measured
/// (tests/sim/world_test.cpp, a one-cell wall at 36 angles): at one radius per step every
/// contact is seen but Bullet's penetration recovery pushes the robot through the wall in 2 of
/// 36 directions when it keeps driving; at half a radius, never.
inline constexpr double kMaxStepTravelRadii = 0.5;

/// The number of unknown obstacles to place on the path for `seed` (random_on_path, or a draw
/// in [random_on_path, random_on_path_max] from Rng::ForStream(seed, "unknown_obstacles/count")).
int UnknownObstacleCount(const Scenario& scenario, std::uint64_t seed);

/// Same from text already in memory; `path` names it in messages and anchors relative paths.
LoadedScenario ParseScenario(const std::string& text, const std::string& path,
                             const std::vector<Override>& overrides = {});

/// Same from a YAML document already parsed (its root is modified by the overrides).
LoadedScenario ReadScenario(const map::YamlDocument& document,
                            const std::vector<Override>& overrides = {});

}  // namespace navbed::scenario
