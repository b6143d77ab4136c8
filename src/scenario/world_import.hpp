#pragma once
/// Scenarios from Gazebo worlds (`navbed import sdf|barn`): the world's static shapes become
/// `map.shapes` on a free `map.extent`, written as a scenario YAML that navbed loads like any
/// other (the shapes are rasterised at load time, so `map.resolution_m` can be changed later).
///
/// The BARN rules (../shared/data/barn/SOURCES.md, the challenge's run.py): the Jackal starts
/// at (-2, 3) facing +y, the goal is (-2, 13) with a 1 m tolerance, 100 s; a 270-degree,
/// 720-beam, 30 m lidar; no prior map unless asked; the score's reference path is the polyline
/// start -> the path file's cells -> goal, a cell (x, y) at (0.15 x - 4.575, 0.15 y + 5.075).

#include <string>
#include <vector>

#include "core/geometry.hpp"
#include "map/npy.hpp"
#include "map/sdf_world.hpp"

namespace navbed::scenario {

struct ImportSettings {
  std::string name;            ///< the scenario's name
  std::string source;          ///< the world file, for the header comment
  double resolution_m = 0.05;  ///< the map's cells
  double margin_m = 1.0;       ///< free space kept around the shapes, the start and the goal
  Pose2 start;
  Vec2 goal_m = Vec2::Zero();
  double goal_tolerance_m = 0.3;
  /// Further top-level YAML (robot, lidar, planner, sim, benchmark), appended as written.
  std::string extra_yaml;
};

/// The lower-left corner and size of the free map around every shape, the start and the goal
/// (goal tolerance included), grown by the margin, the corners on multiples of the resolution.
std::pair<Vec2, Vec2> ExtentAround(const map::SdfWorld& world, const ImportSettings& settings);

/// The scenario YAML of `world` under `settings`.
std::string ImportedScenarioYaml(const map::SdfWorld& world, const ImportSettings& settings);

/// A number as YAML text that reads back as the same double (shortest round trip).
std::string ExactNumber(double value);

namespace barn {
inline const Pose2 kStart{Vec2(-2.0, 3.0), 1.5707963267948966};
inline const Vec2 kGoalM(-2.0, 13.0);
inline constexpr double kGoalToleranceM = 1.0;
inline constexpr double kTimeLimitS = 100.0;
inline constexpr double kReferenceSpeedMps = 2.0;  ///< the Jackal's top speed, the score's OT

/// A reference path cell in the world frame.
Vec2 PathCellToWorld(std::int64_t x, std::int64_t y);
/// The reference length: start -> each cell of `path` (n x 2) in order -> goal, m.
double ReferenceLengthM(const map::Int64Matrix& path);

/// The settings and the challenge's robot, lidar, limits and score for a BARN world; `prior`
/// full or none.
ImportSettings Settings(const std::string& name, const std::string& source, double resolution_m,
                        const std::string& prior, double reference_length_m);
}  // namespace barn

}  // namespace navbed::scenario
