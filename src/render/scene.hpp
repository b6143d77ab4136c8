#pragma once
/// Scene building (no GL): from plain data about one moment of an episode (the world as a
/// snapshot gives it, the planner's internals) the list of things to draw, in world
/// coordinates, each tagged with what it shows. Pure and deterministic, so it is unit-tested
/// without a context; render/renderer.hpp draws it.
///
/// The style is the paper's (Figures 4 and 5): white floor with grid lines, static obstacles
/// black, unknown obstacles grey once sensed and only outlined before, moving bodies coloured
/// with a velocity arrow (pedestrians of a crowd teal), the planner's tracks of moving bodies
/// magenta with their predicted discs outlined over the prediction horizon, fading with time
/// ahead, the global path blue and dashed, key points as stars, the DWA's
/// candidate rollouts thin and coloured by score (green best, red worst), the chosen one thick
/// green, the executed path orange, lidar beams faint and hits red, the rolling window's
/// outline, a start triangle and a goal circle.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/geometry.hpp"
#include "map/rectangles.hpp"

namespace navbed::render {

struct Rgba {
  std::uint8_t r = 0, g = 0, b = 0, a = 255;
  friend bool operator==(const Rgba& x, const Rgba& y) {
    return x.r == y.r && x.g == y.g && x.b == y.b && x.a == y.a;
  }
};

/// The palette, named once: tests look pixels up by these.
namespace colours {
inline constexpr Rgba kFloor{255, 255, 255, 255};
inline constexpr Rgba kGridLine{225, 225, 225, 255};
inline constexpr Rgba kStatic{20, 20, 20, 255};
inline constexpr Rgba kUnknownSensed{150, 150, 150, 255};
inline constexpr Rgba kUnknownHidden{150, 150, 150, 255};  // outline only
inline constexpr Rgba kMoving{40, 110, 230, 255};
inline constexpr Rgba kVelocity{40, 110, 230, 255};
inline constexpr Rgba kGlobalPath{30, 60, 220, 255};
inline constexpr Rgba kKeyPoint{240, 170, 0, 255};
inline constexpr Rgba kChosen{0, 170, 60, 255};
inline constexpr Rgba kExecuted{255, 130, 0, 255};
inline constexpr Rgba kBeam{255, 120, 120, 70};
inline constexpr Rgba kHit{220, 0, 0, 255};
inline constexpr Rgba kWindow{120, 60, 200, 255};
inline constexpr Rgba kStart{0, 150, 0, 255};
inline constexpr Rgba kGoal{220, 0, 120, 255};
inline constexpr Rgba kRobot{255, 200, 0, 255};
inline constexpr Rgba kRobotHeading{60, 40, 0, 255};
inline constexpr Rgba kText{0, 0, 0, 255};
inline constexpr Rgba kBorder{20, 20, 20, 255};
inline constexpr Rgba kStaticChase{95, 98, 110, 255};  ///< black boxes show no shading
inline constexpr Rgba kAgent{0, 150, 150, 255};        ///< a pedestrian of the crowd
inline constexpr Rgba kTrack{210, 0, 210, 255};        ///< a track, where the planner has it
inline constexpr Rgba kPredicted{210, 0, 210, 255};    ///< its predicted discs (alpha fades)
}  // namespace colours

/// What an item shows (scene-building tests count these).
enum class Kind {
  kGridLine,
  kStatic,
  kUnknownSensed,
  kUnknownHidden,
  kMoving,
  kVelocity,
  kGlobalPath,
  kKeyPoint,
  kCandidate,
  kChosen,
  kExecuted,
  kBeam,
  kHit,
  kWindow,
  kStart,
  kGoal,
  kRobot,
  kRobotHeading,
  kBorder,
  kAgent,
  kTrack,
  kPredicted,
};

/// A box: a rectangle of the ground, rotated by yaw about its centre, `height_m` tall in the
/// chase view (0: flat on the ground).
struct Box {
  Kind kind;
  Vec2 centre_m;
  Vec2 half_extents_m;
  double yaw_rad = 0.0;
  double height_m = 0.0;
  Rgba colour;
  bool outline = false;  ///< only the edges
};

struct Disc {
  Kind kind;
  Vec2 centre_m;
  double radius_m;
  double height_m = 0.0;
  Rgba colour;
  bool outline = false;
};

struct Line {
  Kind kind;
  std::vector<Vec2> points_m;  ///< a polyline
  Rgba colour;
  double width_px = 1.0;
  bool dashed = false;
};

/// A filled convex-or-star polygon as a triangle fan around `centre_m` (stars, triangles,
/// arrow heads).
struct Fan {
  Kind kind;
  Vec2 centre_m;
  std::vector<Vec2> rim_m;  ///< closed
  Rgba colour;
};

struct Scene {
  Vec2 world_lo_m = Vec2::Zero();  ///< the map's extent
  Vec2 world_hi_m = Vec2::Zero();
  Pose2 robot;                     ///< for the chase camera
  std::vector<Box> boxes;
  std::vector<Disc> discs;
  std::vector<Line> lines;
  std::vector<Fan> fans;
  std::vector<std::string> overlay;  ///< text lines, top-left

  /// Items of one kind, over every list.
  std::size_t Count(Kind kind) const;
};

/// A moving body as the world reports it.
struct BodyView {
  Vec2 position_m;
  Vec2 velocity_mps;
  double radius_m = 0.3;  ///< radius, or half the side of a box
  bool box = false;
  int id = 0;  ///< the body's index among the world's moving bodies (stable over time)
  bool agent = false;  ///< a pedestrian of the crowd, not a scripted body
};

/// A moving obstacle as the local planner was given it (core/tracked_obstacle.hpp) and where
/// the planner predicts it: discs at a few times ahead (control/prediction.hpp).
struct TrackView {
  struct Ahead {
    double t_s;
    Vec2 centre_m;
    double radius_m;
  };
  Vec2 position_m;
  Vec2 velocity_mps;
  double radius_m = 0.3;
  std::vector<Ahead> predicted;  ///< ascending t_s
};

/// One DWA candidate as the planner scored it.
struct CandidateView {
  std::vector<Vec2> points_m;
  double total = 0.0;  ///< normalised weighted cost; +inf: dropped (not drawn)
};

/// Everything about one moment that a frame shows. Plain data: the episode fills it from the
/// world's snapshot and the fusion planner.
struct SceneInput {
  // The map.
  Vec2 origin_m = Vec2::Zero();
  double resolution_m = 1.0;
  int width = 0, height = 0;                          ///< cells
  const std::vector<map::CellRect>* static_rects = nullptr;  ///< merged blocked cells
  std::vector<Cell> unknown_cells;                    ///< truth: not on the known map
  std::vector<bool> unknown_sensed;                   ///< per unknown cell: seen yet?
  // The world now.
  double time_s = 0.0;
  Pose2 robot;
  double robot_radius_m = 0.2;
  std::vector<Vec2> robot_footprint_m;  ///< a convex footprint (robot frame), else the disc
  double speed_mps = 0.0;
  std::vector<BodyView> bodies;
  std::vector<TrackView> tracks;  ///< the local planner's, this cycle
  Pose2 scan_pose;
  std::vector<double> beam_angles_rad, beam_ranges_m;
  double max_range_m = 0.0;
  // The planner.
  Vec2 start_m = Vec2::Zero(), goal_m = Vec2::Zero();
  std::vector<Vec2> global_path_m;
  std::vector<Vec2> key_points_m;
  std::vector<CandidateView> candidates;
  int chosen = -1;
  Vec2 window_lo_m = Vec2::Zero(), window_hi_m = Vec2::Zero();  ///< empty: not drawn
  std::vector<Vec2> executed_m;
  std::string outcome;  ///< shown when not empty
};

/// What to draw, and how much of it: grid lines, beams and candidates can be left out. Grid
/// lines are drawn at every cell on maps of up to kMaxGridLines cells a side; on larger maps
/// every metre when that makes at most kMaxGridLines lines a side, else not at all (a 0.05 m
/// grid is noise).
struct SceneOptions {
  static constexpr int kMaxGridLines = 100;
  bool grid_lines = true;
  bool beams = true;
  bool candidates = true;
};

Scene BuildScene(const SceneInput& input, const SceneOptions& options = {});

/// A five-pointed star of outer radius r (inner 0.4 r), first point up.
std::vector<Vec2> StarRim(const Vec2& centre_m, double r);

}  // namespace navbed::render
